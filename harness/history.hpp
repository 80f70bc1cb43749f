// `traitbench history [--trait T] [--out DIR]`: how the standard suite's
// committed baselines (results/baselines/<job>/results.csv) moved over the
// commits that changed them, read from git history (`git log` and `git show`
// run with an argument vector, harness/provenance.hpp). Per job, method and
// trait: the key metric at each such commit (MAPE in %, over the samples ok
// with a truth; MAE in SI beside it), and the paired verdict against the
// previous such commit (harness/run_comparison.hpp: `worse` and `better`
// are beyond noise; `truth_changed` means the job's data changed there). A
// lab sees when and where its method moved.
//   OUT/history.csv   job,commit,date,subject,method,trait,n,mape,mae,verdict
//   OUT/history.md    the same as tables, one per job and trait
//   OUT/plots/history_<job>_<trait>.png  MAPE over the commits, a line per
//                     method, the commits judged beyond noise marked
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/traits.hpp"

namespace tb {

struct HistoryPoint {
  std::string job, commit, date, subject;
  std::string method;
  Trait trait = Trait::LeafLength;
  std::size_t n = 0;
  double mape = 0.0;    // %
  double mae = 0.0;     // SI
  std::string verdict;  // against the job's previous commit; "first" at the first
};

struct HistoryOptions {
  std::filesystem::path repository;            // a git checkout
  std::string baselines = "results/baselines";  // relative to the repository
  std::optional<Trait> trait;                  // only this trait
};

// Oldest commit first. Throws tb::Error (Input) when the folder is not a git
// checkout or git is missing.
[[nodiscard]] std::vector<HistoryPoint> baseline_history(const HistoryOptions& options);

// Writes history.csv, history.md and the plots into `out`; returns the
// markdown.
std::string write_history(const std::filesystem::path& out, const std::vector<HistoryPoint>& points);

}  // namespace tb
