// Registration of the mvs-ornamentals stem removal (DoN), overlap removal, region growing stages.
#include "methods/stage.hpp"

namespace tb {

void register_mvs_stages(StageRegistry& /*registry*/) {}

}  // namespace tb
