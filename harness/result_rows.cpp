#include "harness/result_rows.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/parse.hpp"

namespace tb {

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  int i = -1, n = -1;
  if (slash == std::string::npos || !parse_int(std::string_view(text).substr(0, slash), i) ||
      !parse_int(std::string_view(text).substr(slash + 1), n) || n < 1 || i < 0 || i >= n)
    fail_usage(fmt::format("--shard expects i/N with 0 <= i < N, got '{}'", text));
  return {i, n};
}

}  // namespace tb
