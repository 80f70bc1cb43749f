// Why rows failed, as a reader wants it first: the failed rows of a run
// grouped by method and reason, counted in samples (one failed method call
// fails every trait row of that sample), largest group first. Messages that
// differ only in their numbers ("got 2 points", "leaf_07.ply") are one
// reason. The terminal summary, report.md and report.html all use it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "harness/result_rows.hpp"

namespace tb {

struct FailureGroup {
  std::string method;                // empty: the sample could not be read (no method ran)
  std::string reason;                // the message, or its pattern with "#" for numbers when they differ
  bool varies = false;               // the messages differ by sample in their numbers
  std::vector<std::string> samples;  // distinct, in run order
  std::size_t rows = 0;
};

// `message` with each run of digits (and decimal points inside numbers) as "#".
[[nodiscard]] std::string reason_pattern(std::string_view message);

[[nodiscard]] std::vector<FailureGroup> failure_groups(const RunResult& run);

// Methods of the run that produced no row (no sample of their level).
[[nodiscard]] std::vector<std::string> methods_without_rows(const RunResult& run);

}  // namespace tb
