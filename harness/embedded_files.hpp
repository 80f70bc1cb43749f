// Configuration files built into the binary (harness/CMakeLists.txt lists
// them; cmake/embed_files.cmake writes their bytes into a generated source):
// the built-in pipelines and the audit's paper knowledge. The binary needs no
// path at run time to find them.
#pragma once

#include <span>
#include <string_view>

#include "core/embedded_file.hpp"

namespace tb {

// In the order harness/CMakeLists.txt lists them.
[[nodiscard]] std::span<const EmbeddedFile> embedded_files() noexcept;

// The file at `path`; throws tb::Error naming it when the build did not embed it.
[[nodiscard]] const EmbeddedFile& embedded_file(std::string_view path);

}  // namespace tb
