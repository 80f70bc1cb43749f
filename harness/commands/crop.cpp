// `traitbench crop show NAME|FILE`: a preset's crop file (or a user's, read
// and checked) printed with a one-line comment on every key
// (synthetic/crop_file.hpp).
#include <fmt/format.h>

#include "harness/commands/commands.hpp"
#include "synthetic/crop_file.hpp"

namespace tb {

int crop_show_command(const CropArgs& a) {
  fmt::print("{}", crop_file_text(resolve_crop(a.name)));
  return 0;
}

}  // namespace tb
