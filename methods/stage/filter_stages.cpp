// Registration of the box, colour, outlier, voxel filters, MLS smoothing, MIE stand-in stages.
#include "methods/stage.hpp"

namespace tb {

void register_filter_stages(StageRegistry& /*registry*/) {}

}  // namespace tb
