// Running methods over a dataset: every sample x method x trait becomes one
// result row, failed or not. A sample that cannot be loaded, or a method that
// throws (tb::Error or anything else), turns into failed rows with the
// message; the rest of the run goes on. Samples run in parallel (TBB), and
// each method call gets a seed derived from the run seed, the sample id and
// the method id, so results do not depend on scheduling or --jobs.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "datasets/manifest.hpp"
#include "harness/result_rows.hpp"
#include "methods/method.hpp"

namespace tb {

struct RunOptions {
  std::uint64_t seed = 1;
  int jobs = 0;                                // 0: all cores; capped at 4x cores and the sample count
  std::map<std::string, Settings> settings;    // per method id
  Shard shard;
};

// Methods run on samples of their own level only.
[[nodiscard]] RunResult run_methods(const Dataset& dataset, const std::vector<const Method*>& methods,
                                    const RunOptions& options);

// One method on one sample, timed, errors caught: the unit of work of
// run_methods and of `traitbench measure`.
struct MethodOutcome {
  bool ok = false;
  Measurement measurement;
  std::string error;
  double seconds = 0.0;
};
[[nodiscard]] MethodOutcome run_one(const Method& method, const Sample& sample, const MethodCall& call);

}  // namespace tb
