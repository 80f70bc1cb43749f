#include "harness/embedded_files.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace tb {

const EmbeddedFile& embedded_file(std::string_view path) {
  for (const auto& f : embedded_files())
    if (f.path == path) return f;
  fail_usage(fmt::format("{}: not a file built into traitbench", path));
}

}  // namespace tb
