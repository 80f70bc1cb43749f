// Running methods over a dataset: every sample x method x trait becomes one
// result row, failed or not. A sample that cannot be loaded, or a method that
// throws (tb::Error or anything else), turns into failed rows with the
// message; the rest of the run goes on. Each sample x method is one work
// unit of the executor (harness/executor.hpp), whose seed is derived from
// the run seed, the sample id and the method id, so results do not depend
// on scheduling or --jobs.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "datasets/manifest.hpp"
#include "harness/executor.hpp"
#include "harness/journal.hpp"
#include "harness/progress.hpp"
#include "harness/result_rows.hpp"
#include "methods/method.hpp"

namespace tb {

struct RunOptions {
  std::uint64_t seed = 1;
  int jobs = 0;                                // 0: all cores (clamp_jobs)
  std::map<std::string, Settings> settings;    // per method id
  Shard shard;
  ExecutionPolicy execution;                   // worker processes, --timeout, --memory-limit
  Journal* journal = nullptr;                  // records finished units; a resumed one's are not run again
  Progress* progress = nullptr;                // the progress line
};

// The units of a run: the shard's samples in manifest order, each with the
// methods of its level in run order (harness/executor.hpp).
[[nodiscard]] std::vector<MethodUnit> plan_method_units(const Dataset& dataset,
                                                        const std::vector<const Method*>& methods,
                                                        const RunOptions& options);

// Methods run on samples of their own level only. When interrupted
// (SIGINT/SIGTERM), the rows of the units that finished, units_missing
// saying how many did not.
[[nodiscard]] RunResult run_methods(const Dataset& dataset, const std::vector<const Method*>& methods,
                                    const RunOptions& options);

}  // namespace tb
