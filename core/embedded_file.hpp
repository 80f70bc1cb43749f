// A file built into the binary by cmake/embed_files.cmake: its path in the
// repository and its bytes. The harness (harness/embedded_files.hpp) and
// synthetic/ (synthetic/crop_file.hpp) each embed their own list.
#pragma once

#include <string_view>

namespace tb {

struct EmbeddedFile {
  std::string_view path;  // relative to the repository, e.g. "harness/pipelines/corn-tof.yaml"
  std::string_view text;
};

}  // namespace tb
