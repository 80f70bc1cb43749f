// Registration of the corn-tof slice / ellipse stem and leaf cutting stages.
#include "methods/stage.hpp"

namespace tb {

void register_corn_stages(StageRegistry& /*registry*/) {}

}  // namespace tb
