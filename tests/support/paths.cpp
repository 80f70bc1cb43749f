#include "support/paths.hpp"

namespace tb::test {

const char* traitbench_binary() noexcept { return TRAITBENCH_BINARY; }
const char* source_dir() noexcept { return TRAITBENCH_SOURCE_DIR; }

}  // namespace tb::test
