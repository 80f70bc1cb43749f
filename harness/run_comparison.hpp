// `traitbench compare BASELINE CURRENT` (design.md, contract): did a change
// make a method worse, judged per sample rather than by summary numbers.
//
// Both arguments are run folders. Their per-sample results.csv rows are
// paired by (sample_id, method, trait), and for each method x trait:
//   truth_changed  a paired sample's truth differs between the runs: the
//                  runs did not score the same thing, so nothing is judged
//                  as the method's doing (the samples are listed);
//   worse          a sample that was ok now fails (listed by id), or the
//                  interval of the paired difference lies entirely above
//                  zero and is not within the tolerance;
//   unchanged      every estimate bit-identical, the same samples ok;
//   equivalent     the interval lies within +- the tolerance;
//   better         entirely below zero and not within the tolerance;
//   undecided      otherwise (too few samples or too much spread).
// The paired difference is d_i = |current_i - truth_i| - |baseline_i -
// truth_i| (metric "abs_error", in SI) and the same in percent of the truth
// (metric "ape", percentage points, its tolerance the trait's tolerance in
// percent of the median truth), on the samples ok in both runs; the
// interval is the seeded cluster bootstrap of its mean
// (harness/paired_stats.hpp), clusters being the samples' groups when the
// runs say them (run.json) and there is more than one, else each sample
// alone (one group for every sample says nothing of nesting). Tolerances are per
// trait in SI (core/traits.hpp `negligible`, justified there), overridable
// by a YAML file `{trait_id: value}`.
// With `runtime`: per method the ratio of the median seconds per sample
// (current / baseline), with a Wilcoxon signed-rank test of the per-sample
// log ratios; it gates only when a runtime gate ratio is given (worse when
// the ratio exceeds it and p < 0.05): machines are noisy.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/traits.hpp"
#include "harness/run.hpp"

namespace tb {

struct RunComparisonOptions {
  std::map<Trait, double> tolerance;  // SI, overrides of the trait defaults
  int resamples = 2000;
  std::uint64_t seed = 1;
  double level = 0.95;
  bool runtime = false;
  std::optional<double> runtime_gate;  // current / baseline median seconds
  std::size_t moved_samples = 3;       // sample ids that moved most, per row
};

struct ComparisonRow {
  std::string method, trait, metric;  // metric: abs_error | ape | seconds
  std::string unit;                   // SI unit, "%" or "s"
  double tolerance = 0.0;             // in the metric's unit (NaN for seconds)
  double baseline = 0.0;              // mean over the paired samples (seconds: median)
  double current = 0.0;
  double delta = 0.0;                 // mean paired difference (seconds: ratio current / baseline)
  double ci_low = 0.0, ci_high = 0.0; // bootstrap interval of delta (seconds: NaN)
  double p = 1.0;                     // Wilcoxon signed-rank, on cluster means (seconds: on log ratios)
  std::size_t n = 0;                  // paired samples ok in both
  std::size_t clusters = 0;
  std::string verdict;                // see above
  std::vector<std::string> newly_failing;   // ok in the baseline, failed now
  std::vector<std::string> newly_ok;        // failed in the baseline, ok now
  std::vector<std::string> truth_changed;   // samples whose truth differs
  std::vector<std::pair<std::string, double>> moved;  // largest |d|, in the metric's unit
  std::size_t only_baseline = 0, only_current = 0;    // unpaired rows
};

struct RunComparison {
  std::vector<ComparisonRow> rows;  // method, trait, metric order
  std::vector<std::string> notes;   // provenance differences (dataset, seed, commit)
  [[nodiscard]] bool any_worse() const;
  [[nodiscard]] bool any_truth_changed() const;
};

// The comparison of two sets of result rows; `groups` maps sample ids to
// clusters (may be empty).
[[nodiscard]] RunComparison compare_rows(const std::vector<ResultRow>& baseline, const std::vector<ResultRow>& current,
                                         const std::map<std::string, std::string>& groups,
                                         const RunComparisonOptions& options);

// Reads both run folders (results.csv, and run.json when present for the
// groups and provenance) and compares them. Throws tb::Error (Input) naming
// the file when a run cannot be read.
[[nodiscard]] RunComparison compare_runs(const std::filesystem::path& baseline, const std::filesystem::path& current,
                                         const RunComparisonOptions& options);

// A tolerance file: YAML mapping of trait ids to SI values. Throws tb::Error
// (Usage) naming the file, the line and the key on an unknown trait or a
// value that is not a positive number.
[[nodiscard]] std::map<Trait, double> read_tolerance_file(const std::filesystem::path& path);

// What a person reads: only what changed, worst first, improvements too, in
// display units, and a count line at the end.
[[nodiscard]] std::string comparison_text(const RunComparison& comparison);
// One JSON array, one object per row (method, trait, metric, baseline,
// current, delta, ci_low, ci_high, verdict, ...), values in SI.
[[nodiscard]] std::string comparison_json(const RunComparison& comparison);

}  // namespace tb
