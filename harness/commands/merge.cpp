// `traitbench merge --out OUT [--dataset DIR] [--force] SHARD_OUT...`: the
// shards of one run (harness/merge.hpp) summarised and reported as one run.
// OUT follows `run`'s folder rule (harness/journal.hpp): a folder holding
// another run's outputs is refused unless --force; OUT/journal.jsonl holds
// the merge's fingerprint (and no units), so the same merge again, a
// retried merge job, is allowed.
#include <fmt/format.h>
#include <optional>

#include "core/error.hpp"
#include "harness/build_info.hpp"
#include "harness/commands/commands.hpp"
#include "harness/journal.hpp"
#include "harness/merge.hpp"
#include "harness/outputs.hpp"
#include "harness/provenance.hpp"

namespace tb {
namespace {

// What makes a merge this merge: the run the shards make (dataset, seed,
// methods, shard count) and the commit that merged it.
nlohmann::json merge_fingerprint(const RunResult& merged, std::size_t shards) {
  return {{"merge", true},
          {"commit", commit_of(build_source_dir()).commit},
          {"dataset", merged.dataset},
          {"seed", merged.seed},
          {"methods", merged.methods},
          {"shards", shards}};
}

}  // namespace

int merge_command(const MergeArgs& a) {
  std::vector<std::filesystem::path> dirs(a.shards.begin(), a.shards.end());
  std::optional<Dataset> ds;
  if (!a.dataset.empty()) ds = read_dataset(a.dataset);
  const auto result = merge_runs(dirs, ds ? &*ds : nullptr);
  // After the shards were read (a bad set is refused before OUT is touched).
  const auto fingerprint = merge_fingerprint(result, dirs.size());
  prepare_out_folder(a.out, fingerprint, false, a.force);
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec) fail_input(fmt::format("cannot create output folder {}: {}", a.out, ec.message()));
  (void)Journal::start(std::filesystem::path(a.out) / "journal.jsonl", fingerprint);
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
