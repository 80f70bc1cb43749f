// Argument helpers shared by the commands (harness/commands/commands.hpp).
#include <cstdlib>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/parse.hpp"
#include "harness/commands/commands.hpp"

namespace tb {

std::uint64_t parse_seed(const std::string& text, const char* option) {
  std::uint64_t v = 0;
  if (!parse_uint64(text, v)) fail_usage(fmt::format("{} expects an integer in [0, 2^64), got '{}'", option, text));
  return v;
}

std::filesystem::path default_paper_tables() {
  if (const char* env = std::getenv("TRAITBENCH_PAPER_TABLES")) return env;
  if (const char* env = std::getenv("TRAITBENCH_SHARED")) return std::filesystem::path(env) / "paper-tables";
  return "../shared/paper-tables";
}

}  // namespace tb
