// Registration of the multi-view registration: turntable, ICP stages.
#include "methods/stage.hpp"

namespace tb {

void register_registration_stages(StageRegistry& /*registry*/) {}

}  // namespace tb
