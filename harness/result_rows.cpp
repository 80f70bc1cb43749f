#include "harness/result_rows.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/parse.hpp"

namespace tb {

const char* failure_name(Failure failure) {
  switch (failure) {
    case Failure::Error: return "error";
    case Failure::Crashed: return "crashed";
    case Failure::Timeout: return "timeout";
    case Failure::Memory: return "memory";
    case Failure::NotFound: return "not_found";
  }
  return "error";
}

std::optional<Failure> find_failure(std::string_view name) {
  for (Failure f : {Failure::Error, Failure::Crashed, Failure::Timeout, Failure::Memory, Failure::NotFound})
    if (name == failure_name(f)) return f;
  return std::nullopt;
}

const char* row_status(const ResultRow& row) { return row.ok ? "ok" : failure_name(row.failure); }

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  int i = -1, n = -1;
  if (slash == std::string::npos || !parse_int(std::string_view(text).substr(0, slash), i) ||
      !parse_int(std::string_view(text).substr(slash + 1), n) || n < 1 || i < 0 || i >= n)
    fail_usage(fmt::format("--shard expects i/N with 0 <= i < N, got '{}'", text));
  return {i, n};
}

}  // namespace tb
