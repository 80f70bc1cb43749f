// Joining the outputs of sharded runs (`run --shard i/N`) into one run, so
// that summaries, intervals and the report are computed over all samples:
// the merge step that lets Slurm job arrays or GNU parallel run traitbench.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "datasets/manifest.hpp"
#include "harness/result_rows.hpp"
#include "harness/results_file.hpp"

namespace tb {

// The run the shards make together: rows of every `shards[i]/results.csv` in
// the order given; seed, dataset name and methods from their summary.json.
// The shards must be exactly the N shards of one run (same seed, dataset
// and methods, every index 0..N-1 once) and must not share a sample;
// otherwise tb::Error (Input) says which. With a dataset, samples get their
// group and species back (results.csv does not carry them), the rows are
// put in manifest order, and every sample of a level the methods ran on
// must be present.
[[nodiscard]] RunResult merge_runs(const std::vector<std::filesystem::path>& shards,
                                   const Dataset* dataset = nullptr);

}  // namespace tb
