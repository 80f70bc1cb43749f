// `traitbench register`: a views directory merged into one registered cloud
// (harness/register_cli.hpp).
#include <fmt/format.h>

#include "harness/commands/commands.hpp"

namespace tb {

int register_command(const RegisterArgs& a) {
  RegisterOptions o = a.options;
  for (const auto& s : a.sets) add_register_setting(o, s);
  fmt::print("{}", register_views(o).text);
  return 0;
}

}  // namespace tb
