// Registration of lettuce-kinect's segmentation stages (2.3 HSI plant /
// non-plant models, 2.5 pot cone fit with soil and in-pot segmentation):
// filled in as they are written.
#include "methods/stage.hpp"

namespace tb {

void register_lettuce_stages(StageRegistry&) {}

}  // namespace tb
