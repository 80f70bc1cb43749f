// `traitbench select`: which method to trust for a trait, decided from the
// per-sample results of methods run on the same samples (issue 14, point 2;
// design.md, contract). The decision is made from result rows only, so it is
// tested on constructed rows (tests/harness/select_test.cpp); the command
// (harness/commands/select.cpp) runs the methods and writes the files.
//
// Definitions (every one stated again in select.md):
//   loss        the absolute error |estimate - truth| of a sample (SI);
//   scored      a sample whose truth of the trait is known and on which at
//               least one compared method produced a value;
//   failure     a scored sample on which a method produced no value (it
//               declined, threw, or its sample could not be read);
//   clusters    samples that are not independent (leaves of one plant) carry
//               the same cluster label; resampling and tests act on
//               clusters (harness/paired_stats.hpp);
//   pair        a vs b on the scored samples both measured: d = loss_a -
//               loss_b; delta its mean; a cluster-bootstrap 95 % percentile
//               interval with one ResamplePlan per trait (common random
//               numbers: every pair is resampled with the same indices);
//               p the two-sided Wilcoxon signed-rank test on the cluster
//               means of d, Holm-adjusted over all pairs of the trait;
//   accuracy    equivalent when the interval lies within +-ROPE; a_better
//               when it lies below 0 and the adjusted p < alpha; b_better
//               mirrored; undecided otherwise (also with < 2 clusters);
//   failures    per cluster, which of the two failed on more of its samples;
//               McNemar's exact test (sign test) on the clusters where they
//               differ, Holm-adjusted over the pairs. When that adjusted p <
//               alpha, the method failing less is better whatever its
//               accuracy. Otherwise, when the two failed on different numbers
//               of samples, the method failing more cannot be better or
//               equivalent: its advantage may come from the samples it
//               skipped, so such a verdict becomes undecided;
//   ranking     by the mean loss over the scored samples with each failure
//               charged the largest loss any compared method made on that
//               sample (failing never costs less than the worst answer), ties
//               by fewer failures, then id; then reordered so that no method
//               ranks above one the verdicts call better;
//   groups      in rank order, a method joins the current group when its
//               verdict against the group's first method is not *_better,
//               else it starts the next group (group 1: the methods the data
//               does not separate from the first);
//   decided     methods equivalent to rank 1 are interchangeable with it;
//               the runner-up is the best-ranked method that is not, and the
//               trait is decided when rank 1's verdict against it is not
//               undecided (or every method is equivalent to rank 1, or there
//               is only one);
//   sample size when undecided, from the observed mean and sd of the
//               cluster-mean differences of rank 1 and the runner-up, at
//               80 % power: to tell them
//               apart, clusters_to_detect at alpha / (number of pairs)
//               (Holm's first step), and at least the n at which an exact
//               Wilcoxon test can reach that level (2 / 2^n < alpha); to
//               show them equivalent, clusters_for_equivalence at
//               (1 - level) / 2 (the interval's tails); the smaller, minus
//               the clusters there are, at least 1.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/traits.hpp"
#include "harness/result_rows.hpp"

namespace tb {

struct SelectOptions {
  std::vector<Trait> traits;
  std::map<Trait, double> rope;  // SI; a trait missing here takes trait_info(t).negligible
  int resamples = 2000;          // bootstrap resamples
  std::uint64_t seed = 1;        // the ResamplePlan's seed derives from it and the trait id
  double level = 0.95;           // of the intervals
  double alpha = 0.05;           // of the tests (after Holm)
  double power = 0.8;            // of the sample-size estimate
};

struct SelectRank {
  std::string method;
  int rank = 0;                 // 1 = best
  int group = 0;                // 1 = not separated from the best (see above)
  std::size_t n = 0;            // scored samples it measured
  std::size_t n_failed = 0;     // scored samples it did not
  double mae = 0.0;             // mean loss over its n samples, SI
  double mape = 0.0;            // mean of 100 loss / |truth| over them (truth != 0), %
  double seconds_median = 0.0;  // median seconds per call over its scored samples' rows, loaded or not
  double charged_loss = 0.0;    // the ranking's key: mean loss, failures charged the sample's worst, SI
};

struct SelectPair {
  std::string a, b;             // a ranks above b
  std::size_t n = 0;            // scored samples both measured
  std::size_t clusters = 0;     // their clusters
  double delta = 0.0;           // mean of loss_a - loss_b, SI (negative: a closer to the truth)
  double ci_low = 0.0, ci_high = 0.0;  // cluster-bootstrap interval of delta (NaN with < 2 clusters)
  double p = 1.0, p_adjusted = 1.0;    // Wilcoxon on cluster means; Holm over the trait's pairs
  std::string accuracy;         // the verdict from the losses alone
  std::size_t failed_a = 0, failed_b = 0;               // scored samples each failed on
  std::size_t clusters_a_failed_more = 0, clusters_b_failed_more = 0;
  double p_failures = 1.0, p_failures_adjusted = 1.0;   // McNemar exact on those clusters; Holm
  std::string verdict;          // a_better | b_better | equivalent | undecided (failures included)
  std::string reason;           // one line: why that verdict
};

struct TraitSelection {
  Trait trait = Trait::LeafLength;
  double rope = 0.0;            // SI
  std::string rope_basis;       // "--rope" or the trait's negligible_basis
  std::size_t scored = 0;       // scored samples
  std::size_t clusters = 0;     // their clusters
  std::size_t failed_by_all = 0;  // samples with truth that no method measured (not scored)
  std::vector<SelectRank> ranking;  // rank order
  std::vector<SelectPair> pairs;    // every pair once, in rank order of a then b
  bool decided = false;
  std::string advice;
  std::vector<std::string> equivalent_to_best;  // methods whose verdict against rank 1 is equivalent
  std::string runner_up;                        // the best-ranked method that is not (empty: none)
  // Rank 1 and the runner-up undecided: clusters needed in all (detect, equivalence) and the
  // estimate of how many more; NaN otherwise (infinity: no finite estimate).
  double clusters_to_detect = 0.0, clusters_for_equivalence = 0.0, more_clusters = 0.0;
  // CD-diagram bars: maximal runs of consecutive ranks (0-based, first and
  // last) with no *_better verdict inside, of two or more methods.
  std::vector<std::pair<std::size_t, std::size_t>> bars;
};

// The decision for every trait of `options` over `rows` (rows of other
// traits are ignored; a method is compared on a trait when it has rows of
// it). `cluster_of` maps sample ids to cluster labels (missing or empty: the
// sample alone). Throws tb::Error (Usage) when a trait has no rows.
[[nodiscard]] std::vector<TraitSelection> select_methods(const std::vector<ResultRow>& rows,
                                                         const std::map<std::string, std::string>& cluster_of,
                                                         const SelectOptions& options);

// The pair of `selection` for methods x and y (either order), oriented as stored; nullptr when absent.
[[nodiscard]] const SelectPair* find_pair(const TraitSelection& selection, const std::string& x, const std::string& y);

// Parses a ROPE as typed: "1mm", "0.5cm2", "1 deg" (a number and a unit
// word of core/units.hpp's table), optionally prefixed "TRAIT=" to aim it at
// one trait. Returns the SI value for every trait of `traits` it fits (one
// trait with the prefix; without it, every trait whose quantity the unit
// measures). Throws tb::Error (Usage) naming the text and what was expected
// when the number is not >= 0, the unit is unknown or missing, or it fits
// none of the traits.
[[nodiscard]] std::map<Trait, double> parse_rope(const std::string& text, const std::vector<Trait>& traits);

// `--json`: one array, one object per trait with exactly the contract's
// fields (design.md), values in SI (mape in %).
[[nodiscard]] std::string selection_json(const std::vector<TraitSelection>& selections);
// What the terminal shows: per trait the ranking in display units and the advice.
[[nodiscard]] std::string selection_text(const std::vector<TraitSelection>& selections);
// select.md: every definition, then per trait the ranking, the pairs, the
// failures, the advice and the diagram (`plot_files[i]`, relative to the
// report; empty: none). `context` lines (command, data, clusters) go first.
[[nodiscard]] std::string selection_markdown(const std::vector<TraitSelection>& selections,
                                             const std::vector<std::string>& context,
                                             const std::vector<std::string>& plot_files, const SelectOptions& options);
// The critical-difference style diagram of one trait: PNG bytes.
[[nodiscard]] std::string selection_png(const TraitSelection& selection);

}  // namespace tb
