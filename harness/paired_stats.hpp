// Paired statistics, written once for the two decisions traitbench makes
// from per-sample losses: whether a change regressed a method (`compare`,
// baseline against current on the same samples) and which method to trust
// (`select`, method against method on the same samples). Every function
// here works on paired differences d_i = loss_b,i - loss_a,i of units that
// may be nested in clusters (leaves of one plant, the manifest's `group`):
// resampling and tests then act on clusters, not on leaves.
//
// Definitions (each tested against an independent implementation,
// tests/harness/paired_stats_test.cpp; the oracle script and its output sit
// beside the test):
//   - Cluster bootstrap of the mean difference: B resamples, each drawing
//     as many clusters as there are, with replacement (unbiased bounded
//     draws from std::mt19937_64, core/random.hpp); a resample's statistic is
//     the mean of d over every unit of its clusters (the ratio estimator:
//     big plants weigh more, as in the point estimate). Percentile interval.
//     The draws depend only on (seed, number of clusters, B), never on the
//     values or on which methods are compared: every pair of methods is
//     resampled with the same indices (common random numbers), so identical
//     methods get identical intervals.
//   - Wilcoxon signed-rank test, two-sided, on the cluster means of d
//     (units of one cluster are not independent): zero differences dropped
//     (Wilcoxon's convention), tied |d| given their average rank; the exact
//     null distribution when at most 50 differences remain and none tie,
//     otherwise the normal approximation with the tie correction of the
//     variance and no continuity correction (scipy.stats.wilcoxon's
//     defaults, zero_method="wilcox", correction=False, method="auto").
//   - Holm's step-down adjustment of a family of p-values (monotone,
//     capped at 1).
//   - McNemar's exact test on paired failures: of the units where exactly
//     one of two methods failed, the two-sided binomial test of "a failed"
//     against "b failed" at p = 1/2.
//   - Samples to decide: the number of clusters at which a paired z-test at
//     level alpha (two-sided) has the given power against the observed mean
//     difference m with the observed sd s of the cluster means:
//     n = ((z_{1-alpha/2} + z_power) s / |m|)^2; for equivalence within
//     +-rope (two one-sided tests), n = ((z_{1-alpha} + z_power) s /
//     (rope - |m|))^2 when |m| < rope.
//   - Kendall's tau-b between two rankings (ties allowed).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace tb {

// Cluster ids 0..k-1 from labels (first appearance order); an empty label
// is a cluster of its own (an ungrouped sample). One label shared by every
// one of several samples (a preset's single grouping, eggplant-kinect's
// "leaf") says nothing about nesting: then each sample is its own cluster,
// since one cluster would leave no interval and decide nothing.
[[nodiscard]] std::vector<int> cluster_ids(std::span<const std::string> labels);

// The resampling indices shared by every comparison of one decision: B
// resamples of the k clusters.
class ResamplePlan {
 public:
  ResamplePlan(std::size_t clusters, int resamples, std::uint64_t seed);
  [[nodiscard]] std::size_t clusters() const noexcept { return clusters_; }
  [[nodiscard]] int resamples() const noexcept { return resamples_; }
  // Cluster drawn at position j of resample b.
  [[nodiscard]] std::uint32_t draw(int b, std::size_t j) const { return draws_[static_cast<std::size_t>(b) * clusters_ + j]; }

 private:
  std::size_t clusters_ = 0;
  int resamples_ = 0;
  std::vector<std::uint32_t> draws_;
};

struct PairedInterval {
  std::size_t n = 0;         // units
  std::size_t clusters = 0;  // independent clusters
  double mean = 0.0;         // mean of d over the units (NaN when n = 0)
  double low = 0.0, high = 0.0;  // percentile interval (NaN when fewer than 2 clusters)
};

// Mean of `d` with its cluster-bootstrap interval at `level` (two-sided).
// `cluster` holds each unit's id in [0, plan.clusters()); units of a
// cluster missing from `d` (a pair where one method failed) are simply
// absent: a resample that draws only empty clusters is skipped.
[[nodiscard]] PairedInterval paired_bootstrap(std::span<const double> d, std::span<const int> cluster,
                                              const ResamplePlan& plan, double level = 0.95);

// The mean of d per cluster (clusters without units left out), in cluster id order.
[[nodiscard]] std::vector<double> cluster_means(std::span<const double> d, std::span<const int> cluster);

struct WilcoxonResult {
  std::size_t n = 0;      // non-zero differences
  double w_plus = 0.0;    // sum of the ranks of the positive differences
  double statistic = 0.0; // min(W+, W-), scipy's statistic
  double p = 1.0;         // two-sided; 1 when n = 0
  bool exact = false;     // exact null distribution used
};
[[nodiscard]] WilcoxonResult wilcoxon_signed_rank(std::span<const double> d);

// Holm-adjusted p-values, in the input order.
[[nodiscard]] std::vector<double> holm_adjust(std::span<const double> p);

struct McNemarResult {
  std::size_t only_a_failed = 0, only_b_failed = 0;
  double p = 1.0;  // exact two-sided binomial
};
[[nodiscard]] McNemarResult mcnemar_exact(const std::vector<bool>& a_failed, const std::vector<bool>& b_failed);

// Clusters needed to tell the mean difference from 0 (see above); infinity
// when m = 0 or s is not finite; 0 when s = 0 and m != 0.
[[nodiscard]] double clusters_to_detect(double mean, double sd, double alpha = 0.05, double power = 0.8);
// Clusters needed to show equivalence within +-rope; infinity when |m| >= rope.
[[nodiscard]] double clusters_for_equivalence(double mean, double sd, double rope, double alpha = 0.05,
                                              double power = 0.8);

// Kendall's tau-b of two equally long score lists (NaN when either is constant).
[[nodiscard]] double kendall_tau_b(std::span<const double> x, std::span<const double> y);
// Its exact two-sided p-value under independence: the fraction of the n!
// orderings of y (x fixed) whose |tau-b| is at least the observed one (ties
// kept as ties; a 1e-12 margin counts equal values as equal). NaN when tau
// is, or n > 10 (enumeration would take too long; use more methods with a
// normal approximation elsewhere).
[[nodiscard]] double kendall_tau_exact_p(std::span<const double> x, std::span<const double> y);

// Sample mean and sd (n - 1); NaN where undefined.
[[nodiscard]] double mean_of(std::span<const double> x);
[[nodiscard]] double sd_of(std::span<const double> x);

}  // namespace tb
