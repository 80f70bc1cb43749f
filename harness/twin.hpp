// `traitbench twin`: does a synthetic twin of a real dataset predict which
// method to trust on the real one? (issue 14, point 4: the sim-to-real
// check.) The command runs `select` on the real dataset and on a crop file
// that imitates it; this module compares the two decisions, from the
// selections and the per-sample rows only, so it is tested on constructed
// selections (tests/harness/twin_test.cpp).
//
// Definitions (stated again in twin.md):
//   common methods  ranked on both sides (a method that measured nothing on
//                   one side is listed, not compared);
//   rank agreement  Kendall's tau-b between the two sides' rank positions of
//                   the common methods, with its exact two-sided p-value
//                   under independence (harness/paired_stats.hpp; NaN with
//                   fewer than 2 common methods or more than 10);
//   best            whether the real rank 1 is the synthetic rank 1, and
//                   whether it is in the synthetic group 1 (the methods the
//                   synthetic data does not separate from its best);
//   error gap       per method, real minus synthetic: MAE and MAPE over each
//                   side's measured samples (SI; %), and the signed bias
//                   (mean estimate - truth) and mean signed relative error
//                   (%), so that a twin that errs the other way is visible;
//   pair verdicts   per pair of common methods, each side's verdict oriented
//                   the same way (a is the method ranked higher on the real
//                   data): agree (the same decided verdict: a_better,
//                   b_better or equivalent on both), both_undecided (no
//                   evidence either way: agreeing on nothing), contradict
//                   (one side a_better, the other b_better), or differ (any
//                   other mismatch, e.g. decided on one side only).
#pragma once

#include <string>
#include <vector>

#include "core/traits.hpp"
#include "harness/result_rows.hpp"
#include "harness/select.hpp"

namespace tb {

struct TwinMethod {
  std::string method;
  int rank_real = 0, rank_synthetic = 0;    // 0: not ranked on that side
  int group_real = 0, group_synthetic = 0;
  std::size_t n_real = 0, n_synthetic = 0;  // measured scored samples
  std::size_t failed_real = 0, failed_synthetic = 0;
  double mae_real = 0.0, mae_synthetic = 0.0;    // SI
  double mape_real = 0.0, mape_synthetic = 0.0;  // %
  double bias_real = 0.0, bias_synthetic = 0.0;  // SI, mean(estimate - truth); NaN when none
  double signed_real = 0.0, signed_synthetic = 0.0;  // %, mean 100 (estimate - truth) / |truth|
};

struct TwinPair {
  std::string a, b;  // a ranks above b on the real data
  std::string verdict_real, verdict_synthetic;  // oriented a vs b
  std::string agreement;  // agree | both_undecided | contradict | differ
};

struct TwinTrait {
  Trait trait = Trait::LeafLength;
  std::vector<TwinMethod> methods;  // common methods in real rank order, then the one-sided ones
  std::size_t common = 0;
  double tau = 0.0, tau_p = 0.0;    // Kendall tau-b of the common methods' ranks; exact p
  bool same_best = false;           // real rank 1 == synthetic rank 1
  bool best_in_synthetic_group1 = false;
  std::size_t scored_real = 0, scored_synthetic = 0;
  std::size_t clusters_real = 0, clusters_synthetic = 0;
  bool decided_real = false, decided_synthetic = false;
  std::vector<TwinPair> pairs;
  std::size_t agree = 0, both_undecided = 0, contradict = 0, differ = 0;
};

// The comparison for every trait selected on both sides (a trait on one side
// only throws tb::Error (Usage) naming it). Rows give the signed errors.
[[nodiscard]] std::vector<TwinTrait> compare_twin(const std::vector<TraitSelection>& real,
                                                  const std::vector<ResultRow>& real_rows,
                                                  const std::vector<TraitSelection>& synthetic,
                                                  const std::vector<ResultRow>& synthetic_rows);

// twin.md: the definitions, then per trait the agreement, the methods side
// by side and the pair verdicts. `context` lines go first.
[[nodiscard]] std::string twin_markdown(const std::vector<TwinTrait>& traits, const std::vector<std::string>& context);
// twin.json: one array, one object per trait, SI values (MAPE in %).
[[nodiscard]] std::string twin_json(const std::vector<TwinTrait>& traits);
// The terminal's lines: per trait tau, best and the pair agreement.
[[nodiscard]] std::string twin_text(const std::vector<TwinTrait>& traits);

}  // namespace tb
