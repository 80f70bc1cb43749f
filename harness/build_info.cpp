#include "harness/build_info.hpp"

namespace tb {

const char* build_source_dir() noexcept { return TRAITBENCH_SOURCE_DIR; }

}  // namespace tb
