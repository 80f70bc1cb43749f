// Registration of the plant height methods (lettuce-kinect 2.6.1, corn-kinect,
// corn-tof 2.4.1): filled in as they are written.
#include "methods/method.hpp"

namespace tb {

void register_height_methods(Registry&) {}

}  // namespace tb
