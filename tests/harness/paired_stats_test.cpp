// The paired statistics module (harness/paired_stats.hpp) against values
// computed once with SciPy 1.10.1 (Debian python3-scipy), an independent
// implementation: tests/harness/oracles/paired_stats_oracle.py wrote
// tests/harness/oracles/paired_stats_oracle.txt, whose inputs and outputs are
// copied here. Then constructed cases whose answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/random.hpp"
#include "harness/paired_stats.hpp"

using namespace tb;

namespace {
const std::vector<double> kExact = {2.403807, -0.005758, -0.063008, 1.121751, 1.174709, -1.62288, 0.821305, 1.852724, 0.230055, 1.800886, 1.289043, 3.055173};
const std::vector<double> kTies = {0.5, 0.5, 2.0, -0.5, 0.5, -1.5, -0.5, 1.5, 0.0, 0.0, 0.5, -1.5, 2.0, 2.5, 0.0, -0.5, -0.5, 1.0, 0.5, 3.5, 0.0, 0.5, -1.0, -2.0, 0.5, -0.0, -0.5, -0.5, 1.5, 0.5, 0.5, 0.0, -0.5, 0.5, -1.5, 2.0, -1.0, 2.5, 0.5, 0.5};
const std::vector<double> kLarge = {-0.266666, 1.026442, 0.505763, -0.644509, 0.635898, -0.955951, -0.174148, -0.80064, 0.275829, 0.101364, 1.450545, -0.569332, 1.947155, 1.829519, 0.421648, 0.048521, -0.262517, -2.198548, 0.434587, -2.47435, -0.819176, 0.193142, -0.223919, -0.699513, -1.234321, -1.246198, 1.004347, 1.228642, 0.129669, -0.301939, 0.444408, 1.756729, 0.764634, 1.194183, -0.931728, -0.732958, 0.83551, 1.490696, -0.016356, -0.853017, 0.097407, -0.334933, -0.341259, -0.220384, 0.171379, 0.542241, -0.597194, -0.040828, -0.832874, -0.466085, 0.351505, -1.32331, -0.605784, -1.68951, 1.246663, -0.678705, 0.294769, -0.87348, -0.31871, -0.342664, 1.514076, 1.551448, 0.058206, -0.277764, 1.161716, -0.759509, -1.658475, 0.407045, -0.231816, -0.590829, -2.684437, -0.225113, 0.177103, 1.677409, -2.430374, -0.970663, -0.966383, -0.438814, -0.75699, -1.094219};
}  // namespace

TEST(PairedStats, WilcoxonExactMatchesScipy) {
  const auto r = wilcoxon_signed_rank(kExact);
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.n, 12u);
  EXPECT_DOUBLE_EQ(r.statistic, 11.0);
  EXPECT_NEAR(r.p, 0.02685546875, 1e-15);
}

TEST(PairedStats, WilcoxonWithTiesAndZerosMatchesScipysNormalApproximation) {
  const auto r = wilcoxon_signed_rank(kTies);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.n, 34u);  // 6 zeros dropped (one of them -0.0)
  EXPECT_DOUBLE_EQ(r.statistic, 216.5);
  EXPECT_NEAR(r.p, 0.1569115039811262, 1e-12);
}

TEST(PairedStats, WilcoxonLargeSampleMatchesScipy) {
  const auto r = wilcoxon_signed_rank(kLarge);
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.statistic, 1369.0);
  EXPECT_NEAR(r.p, 0.22864056887084017, 1e-12);
}

TEST(PairedStats, WilcoxonOfNothingDecidesNothing) {
  const std::vector<double> zeros(10, 0.0);
  EXPECT_EQ(wilcoxon_signed_rank(zeros).p, 1.0);
  EXPECT_EQ(wilcoxon_signed_rank(std::vector<double>{}).p, 1.0);
  // Every difference positive: the smallest exact p for n = 5 is 2 / 32.
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank(std::vector<double>{1, 2, 3, 4, 5}).p, 0.0625);
}

TEST(PairedStats, HolmMatchesTheStepDownDefinition) {
  const std::vector<double> p = {0.01, 0.04, 0.03, 0.005, 0.2, 0.04};
  const std::vector<double> expected = {0.05, 0.12, 0.12, 0.03, 0.2, 0.12};
  const auto adj = holm_adjust(p);
  ASSERT_EQ(adj.size(), expected.size());
  for (std::size_t i = 0; i < adj.size(); ++i) EXPECT_NEAR(adj[i], expected[i], 1e-15) << i;
}

TEST(PairedStats, McNemarIsTheExactBinomialOnDiscordantPairs) {
  std::vector<bool> a(20, false), b(20, false);
  for (int i = 0; i < 3; ++i) a[static_cast<std::size_t>(i)] = true;       // only a failed: 3
  for (int i = 3; i < 14; ++i) b[static_cast<std::size_t>(i)] = true;      // only b failed: 11
  a[15] = b[15] = true;                                                    // both: not counted
  const auto r = mcnemar_exact(a, b);
  EXPECT_EQ(r.only_a_failed, 3u);
  EXPECT_EQ(r.only_b_failed, 11u);
  EXPECT_NEAR(r.p, 0.057373046875, 1e-15);
  std::vector<bool> none(6, false), all(6, true);
  EXPECT_NEAR(mcnemar_exact(none, all).p, 0.03125, 1e-15);
  EXPECT_EQ(mcnemar_exact(none, none).p, 1.0);
}

TEST(PairedStats, SamplesToDecideFollowTheNormalPowerFormula) {
  EXPECT_NEAR(clusters_to_detect(0.5, 2.0), 125.58207574958541, 1e-9);
  EXPECT_NEAR(clusters_to_detect(-0.5, 2.0), 125.58207574958541, 1e-9);
  EXPECT_NEAR(clusters_for_equivalence(0.2, 1.0, 0.5), 68.69508035577519, 1e-9);
  EXPECT_TRUE(std::isinf(clusters_to_detect(0.0, 1.0)));
  EXPECT_TRUE(std::isinf(clusters_for_equivalence(0.6, 1.0, 0.5)));
}

TEST(PairedStats, KendallTauBMatchesScipy) {
  const std::vector<double> x = {1, 2, 3, 4, 5, 6, 7, 8}, y = {2, 1, 4, 3, 6, 6, 8, 7};
  EXPECT_NEAR(kendall_tau_b(x, y), 0.7637626158259733, 1e-12);
  EXPECT_DOUBLE_EQ(kendall_tau_b(x, x), 1.0);
  const std::vector<double> rev = {8, 7, 6, 5, 4, 3, 2, 1};
  EXPECT_DOUBLE_EQ(kendall_tau_b(x, rev), -1.0);
}

// tests/harness/oracles/paired_stats_oracle.txt: kendall5, kendall7 (SciPy's exact distribution).
TEST(PairedStats, KendallExactPValueMatchesScipy) {
  const std::vector<double> x5 = {1, 2, 3, 4, 5}, y5 = {2, 1, 3, 5, 4};
  EXPECT_NEAR(kendall_tau_b(x5, y5), 0.6, 1e-12);
  EXPECT_NEAR(kendall_tau_exact_p(x5, y5), 0.23333333333333334, 1e-12);
  const std::vector<double> x7 = {1, 2, 3, 4, 5, 6, 7}, y7 = {3, 1, 2, 7, 5, 4, 6};
  EXPECT_NEAR(kendall_tau_b(x7, y7), 0.4285714285714286, 1e-12);
  EXPECT_NEAR(kendall_tau_exact_p(x7, y7), 0.2388888888888889, 1e-12);
  // Perfect agreement of 5: 2 of 120 orderings are as extreme (itself and its reverse).
  EXPECT_NEAR(kendall_tau_exact_p(x5, x5), 2.0 / 120.0, 1e-15);
  // Two methods: every ordering is as extreme as any other.
  const std::vector<double> two = {1, 2};
  EXPECT_DOUBLE_EQ(kendall_tau_exact_p(two, two), 1.0);
  // Too many to enumerate, or a constant list: NaN, not a made-up number.
  const std::vector<double> eleven = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  EXPECT_TRUE(std::isnan(kendall_tau_exact_p(eleven, eleven)));
  const std::vector<double> flat = {1, 1, 1};
  const std::vector<double> three = {1, 2, 3};
  EXPECT_TRUE(std::isnan(kendall_tau_exact_p(three, flat)));
}

TEST(PairedStats, IdenticalLossesGiveAZeroIntervalAndAConstantShiftItself) {
  const std::vector<double> zero(30, 0.0), shift(30, 0.003);
  std::vector<int> cl(30);
  for (int i = 0; i < 30; ++i) cl[static_cast<std::size_t>(i)] = i;
  const ResamplePlan plan(30, 1000, 7);
  const auto z = paired_bootstrap(zero, cl, plan);
  EXPECT_EQ(z.mean, 0.0);
  EXPECT_EQ(z.low, 0.0);
  EXPECT_EQ(z.high, 0.0);
  const auto s = paired_bootstrap(shift, cl, plan);
  EXPECT_NEAR(s.low, 0.003, 1e-15);
  EXPECT_NEAR(s.high, 0.003, 1e-15);
}

TEST(PairedStats, CommonRandomNumbersGiveIdenticalIntervalsForIdenticalDifferences) {
  // The plan depends only on (clusters, resamples, seed): the same
  // differences give the same interval whichever pair they belong to.
  const ResamplePlan p1(80, 500, 42), p2(80, 500, 42);
  std::vector<int> cl(80);
  for (int i = 0; i < 80; ++i) cl[static_cast<std::size_t>(i)] = i;
  const auto a = paired_bootstrap(kLarge, cl, p1), b = paired_bootstrap(kLarge, cl, p2);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
}

TEST(PairedStats, BootstrapIntervalApproachesTheNormalIntervalOnALargeSample) {
  // Slow oracle: 2000 normal differences, mean 0.1, sd 1: the percentile
  // interval is close to mean +- 1.96 sd / sqrt(n).
  std::vector<double> d;
  Rng rng(3);
  for (int i = 0; i < 2000; ++i) d.push_back(rng.normal(0.1, 1.0));
  std::vector<int> cl(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) cl[i] = static_cast<int>(i);
  const auto r = paired_bootstrap(d, cl, ResamplePlan(d.size(), 4000, 11));
  const double half = 1.959964 * sd_of(d) / std::sqrt(2000.0);
  EXPECT_NEAR(r.low, r.mean - half, 0.1 * half);
  EXPECT_NEAR(r.high, r.mean + half, 0.1 * half);
}

TEST(PairedStats, ClustersAreResampledNotTheirMembers) {
  // 4 plants of 6 leaves: leaves of a plant share their plant's offset. A
  // bootstrap of leaves would give a narrow interval; resampling plants
  // keeps the 4-plant spread. With equal cluster sizes the cluster bootstrap
  // of the leaves equals the plain bootstrap of the plant means.
  const std::vector<double> offset = {-1.0, 0.5, 1.5, 3.0};
  std::vector<double> d;
  std::vector<std::string> plant;
  for (int p = 0; p < 4; ++p)
    for (int l = 0; l < 6; ++l) {
      d.push_back(offset[static_cast<std::size_t>(p)] + 0.01 * l);
      plant.push_back("plant" + std::to_string(p));
    }
  const auto cl = cluster_ids(plant);
  const ResamplePlan plan(4, 2000, 5);
  const auto leaves = paired_bootstrap(d, cl, plan);
  EXPECT_EQ(leaves.clusters, 4u);
  const auto means = cluster_means(d, cl);
  const std::vector<int> one_each = {0, 1, 2, 3};
  const auto plants = paired_bootstrap(means, one_each, plan);
  EXPECT_NEAR(leaves.low, plants.low, 1e-12);
  EXPECT_NEAR(leaves.high, plants.high, 1e-12);
  EXPECT_LT(leaves.low, 0.0);  // four plants cannot exclude zero here
  // A missing unit (one method failed on it) leaves the others in place.
  std::vector<double> fewer(d.begin() + 1, d.end());
  std::vector<int> fewer_cl(cl.begin() + 1, cl.end());
  EXPECT_EQ(paired_bootstrap(fewer, fewer_cl, plan).n, 23u);
}

TEST(PairedStats, ClusterIdsFollowFirstAppearanceAndUngroupedStandAlone) {
  const std::vector<std::string> labels = {"b", "a", "b", "", "", "a"};
  const std::vector<int> expected = {0, 1, 0, 2, 3, 1};
  EXPECT_EQ(cluster_ids(labels), expected);
  // One label for every sample is no nesting: each sample alone.
  const std::vector<std::string> one = {"leaf", "leaf", "leaf"};
  EXPECT_EQ(cluster_ids(one), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(cluster_ids(std::vector<std::string>{"leaf"}), std::vector<int>{0});
}
