// Argument helpers shared by the commands (harness/commands/commands.hpp).
#include <cstdlib>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/parse.hpp"
#include "harness/commands/commands.hpp"
#include "harness/worker_pool.hpp"

namespace tb {

std::uint64_t parse_seed(const std::string& text, const char* option) {
  std::uint64_t v = 0;
  if (!parse_uint64(text, v)) fail_usage(fmt::format("{} expects an integer in [0, 2^64), got '{}'", option, text));
  return v;
}

ExecutionPolicy execution_policy(const ExecutionArgs& a) {
  ExecutionPolicy p;
  p.isolate = !a.in_process;
  p.timeout_seconds = a.timeout;
  if (!a.memory_limit.empty()) p.memory_limit_bytes = parse_memory_size(a.memory_limit, "--memory-limit");
  if (a.in_process && (a.timeout > 0 || p.memory_limit_bytes > 0))
    fail_usage("--timeout and --memory-limit need worker processes: leave out --in-process");
  return p;
}

ProgressMode progress_mode(const ExecutionArgs& a) {
  if (a.quiet && a.progress) fail_usage("--quiet and --progress: choose one");
  return a.quiet ? ProgressMode::Off : a.progress ? ProgressMode::On : ProgressMode::Auto;
}

std::filesystem::path default_paper_tables() {
  if (const char* env = std::getenv("TRAITBENCH_PAPER_TABLES")) return env;
  if (const char* env = std::getenv("TRAITBENCH_SHARED")) return std::filesystem::path(env) / "paper-tables";
  return "../shared/paper-tables";
}

}  // namespace tb
