// `traitbench merge --out OUT [--dataset DIR] SHARD_OUT...`: the shards of
// one run (harness/merge.hpp) summarised and reported as one run.
#include <fmt/format.h>
#include <optional>

#include "harness/commands/commands.hpp"
#include "harness/merge.hpp"
#include "harness/outputs.hpp"

namespace tb {

int merge_command(const MergeArgs& a) {
  std::vector<std::filesystem::path> dirs(a.shards.begin(), a.shards.end());
  std::optional<Dataset> ds;
  if (!a.dataset.empty()) ds = read_dataset(a.dataset);
  const auto result = merge_runs(dirs, ds ? &*ds : nullptr);
  ReportContext ctx;
  ctx.title = fmt::format("traitbench run: {} (merged from {} shards)", result.dataset, dirs.size());
  ctx.command_line = a.command_line;
  ctx.bootstrap.resamples = a.bootstrap;
  ctx.bootstrap.seed = result.seed;  // the shards' run seed: the intervals of an unsharded run
  ctx.provenance.dataset_root = a.dataset;
  fmt::print("{}", summary_table(write_run_outputs(a.out, result, ctx)));
  fmt::print("\nwrote {0}/results.csv, {0}/summary.csv, {0}/summary.json, {0}/report.md\n", a.out);
  return 0;
}

}  // namespace tb
