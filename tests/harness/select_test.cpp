// `select`'s decision (harness/select.hpp) on constructed result rows whose
// answer is known: identical methods are equivalent and never ranked apart
// (common random numbers), a clearly worse method ranks below in a group of
// its own, too few samples leave the top pair undecided with a sample-size
// estimate, a method failing on a fifth of the samples does not rank first by
// skipping them, leaves of four plants are resampled by plant; the ROPE
// parser; the JSON fields. The statistics themselves are paired_stats', tested
// against SciPy in paired_stats_test.cpp; here they are checked to be the ones
// select uses, and one whole decision (intervals, tests, Holm, failures,
// sample size) is checked against tests/harness/oracles/select_oracle.py.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "core/error.hpp"
#include "core/random.hpp"
#include "harness/paired_stats.hpp"
#include "harness/plots.hpp"
#include "harness/select.hpp"

namespace tb {
namespace {

ResultRow row(const std::string& sample, const std::string& method, double truth, std::optional<double> estimate,
              Trait trait = Trait::LeafLength) {
  ResultRow r;
  r.sample_id = sample;
  r.method = method;
  r.trait = trait;
  r.truth = truth;
  r.estimate = estimate;
  r.ok = estimate.has_value();
  if (!r.ok) r.error = method + ": declined";
  r.seconds = 0.001;
  return r;
}

std::string sample_name(int i) { return "s" + std::to_string(100 + i); }

// Leaves about 0.1 m long; `errors[method]` gives each sample's signed error.
std::vector<ResultRow> rows_of(int n, const std::map<std::string, std::function<std::optional<double>(int)>>& errors) {
  std::vector<ResultRow> rows;
  for (int i = 0; i < n; ++i) {
    const double truth = 0.08 + 0.002 * i;
    for (const auto& [m, e] : errors) {
      const auto err = e(i);
      rows.push_back(row(sample_name(i), m, truth, err ? std::optional<double>(truth + *err) : std::nullopt));
    }
  }
  return rows;
}

SelectOptions options_for(Trait t = Trait::LeafLength) {
  SelectOptions o;
  o.traits = {t};
  o.seed = 7;
  return o;
}

const SelectRank& ranked(const TraitSelection& s, const std::string& method) {
  for (const auto& r : s.ranking)
    if (r.method == method) return r;
  throw std::runtime_error("not ranked: " + method);
}

// Seeded noise of about `sd` metres for sample i of a stream.
double noise(std::uint64_t stream, int i, double sd) {
  Rng rng(derive_seed(stream, std::to_string(i)));
  return rng.normal(0.0, sd);
}

TEST(Select, IdenticalMethodsAreEquivalentAndNeverRankedApart) {
  // Two methods with the same estimates (as lw.geodesic_dijkstra and
  // lw.geodesic_astar) and a third that differs from both.
  const auto same = [](int i) -> std::optional<double> { return 0.004 + noise(1, i, 0.003); };
  const auto rows = rows_of(20, {{"lw.same_a", same},
                                 {"lw.same_b", same},
                                 {"lw.other", [](int i) -> std::optional<double> { return 0.004 + noise(2, i, 0.003); }}});
  const auto s = select_methods(rows, {}, options_for()).front();
  const auto* p = find_pair(s, "lw.same_a", "lw.same_b");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->verdict, "equivalent");
  EXPECT_EQ(p->delta, 0.0);
  EXPECT_EQ(p->ci_low, 0.0);
  EXPECT_EQ(p->ci_high, 0.0);
  EXPECT_EQ(ranked(s, "lw.same_a").group, ranked(s, "lw.same_b").group);
  EXPECT_EQ(std::abs(ranked(s, "lw.same_a").rank - ranked(s, "lw.same_b").rank), 1);
  // Common random numbers: both are compared with the third on the same
  // resampling indices, so their intervals against it are identical.
  const auto* pa = find_pair(s, "lw.same_a", "lw.other");
  const auto* pb = find_pair(s, "lw.same_b", "lw.other");
  ASSERT_TRUE(pa && pb);
  const double sign_a = pa->a == "lw.other" ? -1 : 1, sign_b = pb->a == "lw.other" ? -1 : 1;
  EXPECT_EQ(sign_a * pa->delta, sign_b * pb->delta);
  EXPECT_EQ(std::min(sign_a * pa->ci_low, sign_a * pa->ci_high), std::min(sign_b * pb->ci_low, sign_b * pb->ci_high));
  EXPECT_EQ(std::max(sign_a * pa->ci_low, sign_a * pa->ci_high), std::max(sign_b * pb->ci_low, sign_b * pb->ci_high));
  EXPECT_EQ(pa->verdict == "a_better" || pa->verdict == "b_better", pb->verdict == "a_better" || pb->verdict == "b_better");
}

TEST(Select, MethodsEquivalentToTheBestAreSetAsideAndTheRestDecides) {
  // Twins at the top say nothing about the rest: the decision is rank 1
  // against the best method that is not equivalent to it.
  const auto twin = [](int i) -> std::optional<double> { return noise(10, i, 0.001); };
  const auto rows = rows_of(20, {{"lw.twin_a", twin},
                                 {"lw.twin_b", twin},
                                 {"lw.worse", [](int i) -> std::optional<double> { return 0.01 + noise(11, i, 0.001); }}});
  const auto s = select_methods(rows, {}, options_for()).front();
  ASSERT_EQ(s.equivalent_to_best.size(), 1u);
  EXPECT_EQ(s.runner_up, "lw.worse");
  EXPECT_TRUE(s.decided);
  EXPECT_NE(s.advice.find("lw.twin_a"), std::string::npos) << s.advice;
  EXPECT_NE(s.advice.find("lw.twin_b"), std::string::npos) << s.advice;
  EXPECT_NE(s.advice.find("better than lw.worse"), std::string::npos) << s.advice;
  // All equivalent: decided, nothing left to tell apart.
  const auto same = select_methods(rows_of(6, {{"lw.x", twin}, {"lw.y", twin}}), {}, options_for()).front();
  EXPECT_TRUE(same.decided);
  EXPECT_TRUE(same.runner_up.empty());
  EXPECT_TRUE(std::isnan(same.more_clusters));
}

TEST(Select, AClearlyWorseMethodRanksBelowInAGroupOfItsOwn) {
  const auto good = [](std::uint64_t stream) {
    return [stream](int i) -> std::optional<double> { return noise(stream, i, 0.001); };
  };
  const auto rows = rows_of(20, {{"lw.good_1", good(3)},
                                 {"lw.good_2", good(4)},
                                 {"lw.worse", [](int i) -> std::optional<double> { return 0.010 + noise(5, i, 0.001); }}});
  const auto s = select_methods(rows, {}, options_for()).front();
  ASSERT_EQ(s.ranking.size(), 3u);
  EXPECT_EQ(s.ranking[2].method, "lw.worse");
  for (const char* m : {"lw.good_1", "lw.good_2"}) {
    const auto* p = find_pair(s, m, "lw.worse");
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->a, m);  // a ranks above b
    EXPECT_EQ(p->verdict, "a_better") << p->reason;
    EXPECT_LT(p->ci_high, 0.0);
    EXPECT_LT(p->p_adjusted, 0.05);
  }
  EXPECT_EQ(s.ranking[0].group, s.ranking[1].group);
  EXPECT_NE(s.ranking[2].group, s.ranking[1].group);
  // Holm over all three pairs of the trait.
  std::vector<double> raw;
  for (const auto& p : s.pairs) raw.push_back(p.p);
  const auto holm = holm_adjust(raw);
  for (std::size_t i = 0; i < s.pairs.size(); ++i) EXPECT_EQ(s.pairs[i].p_adjusted, holm[i]);
  // The bars of the diagram join ranks 1 and 2 and leave the worse one alone.
  ASSERT_EQ(s.bars.size(), 1u);
  EXPECT_EQ(s.bars[0], std::make_pair(std::size_t{0}, std::size_t{1}));
}

TEST(Select, TooFewSamplesAreUndecidedWithASampleSizeEstimate) {
  // Four samples, a 1.5 mm mean difference with 1 mm of scatter: no test on
  // four samples can tell, and the estimate says how many it would take.
  const auto rows = rows_of(4, {{"lw.a", [](int i) -> std::optional<double> { return 0.001 * (i % 2); }},
                                {"lw.b", [](int i) -> std::optional<double> { return 0.0015 + 0.001 * (i % 2) + noise(6, i, 0.001); }}});
  const auto s = select_methods(rows, {}, options_for()).front();
  EXPECT_FALSE(s.decided);
  ASSERT_EQ(s.pairs.size(), 1u);
  EXPECT_EQ(s.pairs[0].verdict, "undecided");
  // The estimate from the observed differences (one pair: Holm's alpha is
  // 0.05; an exact Wilcoxon test needs at least 6 clusters for p < 0.05).
  std::vector<double> d;
  const auto& p = s.pairs[0];
  for (int i = 0; i < 4; ++i) {
    const double truth = 0.08 + 0.002 * i;
    double la = 0, lb = 0;
    for (const auto& r : rows)
      if (r.sample_id == sample_name(i)) (r.method == p.a ? la : lb) = std::abs(*r.estimate - truth);
    d.push_back(la - lb);
  }
  const double expected = std::max(clusters_to_detect(mean_of(d), sd_of(d), 0.05, 0.8), 6.0);
  EXPECT_DOUBLE_EQ(s.clusters_to_detect, expected);
  EXPECT_DOUBLE_EQ(s.clusters_for_equivalence, clusters_for_equivalence(mean_of(d), sd_of(d), 1e-3, 0.025, 0.8));
  ASSERT_TRUE(std::isfinite(s.more_clusters));
  EXPECT_EQ(s.more_clusters, std::max(1.0, std::ceil(std::min(expected, s.clusters_for_equivalence)) - 4.0));
  EXPECT_NE(s.advice.find("more cluster"), std::string::npos) << s.advice;
}

TEST(Select, AMethodFailingOnAFifthOfTheSamplesDoesNotRankFirstBySkippingThem) {
  // On the 16 easy samples both methods are equally good; on the 4 hard
  // ones the steady method errs by 30 mm and the skipping one declines.
  // By the mean error of what each measured, the skipper would lead 1 mm to
  // 6.8 mm.
  const auto hard = [](int i) { return i % 5 == 0; };
  const auto rows = rows_of(20, {{"lw.steady", [&](int i) -> std::optional<double> { return hard(i) ? 0.030 : 0.001; }},
                                 {"lw.skipper", [&](int i) -> std::optional<double> {
                                    return hard(i) ? std::nullopt : std::optional<double>(0.001);
                                  }}});
  const auto s = select_methods(rows, {}, options_for()).front();
  EXPECT_EQ(ranked(s, "lw.skipper").n_failed, 4u);
  EXPECT_LT(ranked(s, "lw.skipper").mae, ranked(s, "lw.steady").mae);
  EXPECT_EQ(s.ranking[0].method, "lw.steady");
  ASSERT_EQ(s.pairs.size(), 1u);
  // Equal on what both measured, but the skipper failed more: never equivalent.
  EXPECT_EQ(s.pairs[0].accuracy, "equivalent");
  EXPECT_EQ(s.pairs[0].verdict, "undecided") << s.pairs[0].reason;
  EXPECT_NE(s.pairs[0].reason.find("skipped"), std::string::npos);
  EXPECT_EQ(s.pairs[0].clusters_b_failed_more, 4u);
  EXPECT_DOUBLE_EQ(s.pairs[0].p_failures, 0.125);  // two-sided binomial, 4 of 4 at 1/2

  // Failing on twice as many: McNemar decides for the steady method even
  // though the skipper is closer wherever it answers.
  const auto hard2 = [](int i) { return i % 5 == 0 || i % 5 == 1; };
  const auto rows2 = rows_of(20, {{"lw.steady", [&](int i) -> std::optional<double> { return hard2(i) ? 0.030 : 0.003; }},
                                  {"lw.skipper", [&](int i) -> std::optional<double> {
                                     return hard2(i) ? std::nullopt : std::optional<double>(0.001);
                                   }}});
  const auto s2 = select_methods(rows2, {}, options_for()).front();
  EXPECT_EQ(s2.ranking[0].method, "lw.steady");
  EXPECT_EQ(s2.pairs[0].a, "lw.steady");
  EXPECT_EQ(s2.pairs[0].accuracy, "b_better");
  EXPECT_EQ(s2.pairs[0].verdict, "a_better") << s2.pairs[0].reason;
  EXPECT_TRUE(s2.decided);
}

TEST(Select, LeavesOfFourPlantsAreResampledByPlantNotByLeaf) {
  // 24 leaves of 4 plants. Method b is 1 mm worse on every leaf of plants 1
  // to 3 and 1 mm better on plant 4: by leaves (24 independent) that would be
  // a clear difference; by plants, 4 cluster means cannot decide.
  std::map<std::string, std::string> plant_of;
  std::vector<ResultRow> rows;
  for (int p = 0; p < 4; ++p)
    for (int k = 0; k < 6; ++k) {
      const std::string id = "p" + std::to_string(p) + "_leaf_" + std::to_string(k);
      plant_of[id] = "plant_" + std::to_string(p);
      const double truth = 0.1 + 0.003 * k, small = 0.0002 * k;
      rows.push_back(row(id, "lw.a", truth, truth + 0.002 + small));
      rows.push_back(row(id, "lw.b", truth, truth + 0.002 + small + (p < 3 ? 0.001 : -0.001) + 0.0001 * k));
    }
  const auto o = options_for();
  const auto by_plant = select_methods(rows, plant_of, o).front();
  const auto by_leaf = select_methods(rows, {}, o).front();
  EXPECT_EQ(by_plant.clusters, 4u);
  EXPECT_EQ(by_leaf.clusters, 24u);
  const auto& pp = by_plant.pairs.at(0);
  const auto& pl = by_leaf.pairs.at(0);
  EXPECT_EQ(pp.clusters, 4u);
  EXPECT_EQ(pp.n, 24u);
  EXPECT_EQ(pl.verdict, "a_better") << pl.reason;
  EXPECT_EQ(pp.verdict, "undecided") << pp.reason;
  EXPECT_GE(pp.p, 0.125);  // the smallest two-sided exact p on 4 clusters
  // The very statistics of paired_stats on plants: the Wilcoxon test of the
  // 4 plant means and the bootstrap with the trait's plan over 4 clusters.
  std::vector<double> d;
  std::vector<std::string> labels;
  for (int p = 0; p < 4; ++p)
    for (int k = 0; k < 6; ++k) {
      d.push_back(-(p < 3 ? 0.001 : -0.001) - 0.0001 * k);
      labels.push_back("plant_" + std::to_string(p));
    }
  const auto cl = cluster_ids(labels);
  EXPECT_NEAR(pp.p, wilcoxon_signed_rank(cluster_means(d, cl)).p, 1e-12);
  const ResamplePlan plan(4, o.resamples, derive_seed(o.seed, "select", "leaf_length"));
  const auto ci = paired_bootstrap(d, cl, plan, 0.95);
  EXPECT_NEAR(pp.ci_low, ci.low, 1e-15);
  EXPECT_NEAR(pp.ci_high, ci.high, 1e-15);
  EXPECT_GT(pp.ci_high - pp.ci_low, pl.ci_high - pl.ci_low);
}

TEST(Select, ScoresOnlySamplesWithTruthAndSaysWhichNobodyMeasured) {
  auto rows = rows_of(6, {{"lw.a", [](int) -> std::optional<double> { return 0.001; }},
                          {"lw.b", [](int i) -> std::optional<double> { return i == 0 ? std::nullopt : std::optional<double>(0.002); }}});
  rows.push_back(row("unknown_truth", "lw.a", 0.1, 0.1));
  rows.back().truth.reset();
  rows.push_back(row("nobody", "lw.a", 0.1, std::nullopt));
  rows.push_back(row("nobody", "lw.b", 0.1, std::nullopt));
  const auto s = select_methods(rows, {}, options_for()).front();
  EXPECT_EQ(s.scored, 6u);
  EXPECT_EQ(s.failed_by_all, 1u);
  EXPECT_EQ(ranked(s, "lw.b").n_failed, 1u);
  EXPECT_EQ(ranked(s, "lw.b").n, 5u);
  EXPECT_EQ(s.pairs.at(0).n, 5u);
  EXPECT_THROW((void)select_methods(rows, {}, options_for(Trait::LeafArea)), Error);
}

TEST(Select, RopesAreParsedWithTheUnitTableAndMustFitTheTrait) {
  const std::vector<Trait> traits{Trait::LeafLength, Trait::LeafArea, Trait::LeafAngle};
  EXPECT_DOUBLE_EQ(parse_rope("1mm", traits).at(Trait::LeafLength), 1e-3);
  EXPECT_EQ(parse_rope("1mm", traits).size(), 1u);
  EXPECT_DOUBLE_EQ(parse_rope("0.5cm2", traits).at(Trait::LeafArea), 5e-5);
  EXPECT_DOUBLE_EQ(parse_rope("1deg", traits).at(Trait::LeafAngle), 1.0);
  EXPECT_DOUBLE_EQ(parse_rope("2 mm", traits).at(Trait::LeafLength), 2e-3);
  EXPECT_DOUBLE_EQ(parse_rope("leaf_area=20mm2", traits).at(Trait::LeafArea), 2e-5);
  for (const char* bad : {"1", "1cm3", "-1mm", "1pct", "1 furlong", "mm", "leaf_area=1mm", "leaf_width=1mm", "nan mm"})
    EXPECT_THROW((void)parse_rope(bad, traits), Error) << bad;
  try {
    (void)parse_rope("1cm2", {Trait::LeafLength});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Usage);
    EXPECT_NE(std::string(e.what()).find("leaf_length in m"), std::string::npos) << e.what();
  }
}

TEST(Select, TheDefaultRopeIsTheTraitsNegligibleAndRopeOverridesIt) {
  const auto rows = rows_of(6, {{"lw.a", [](int) -> std::optional<double> { return 0.001; }},
                                {"lw.b", [](int) -> std::optional<double> { return 0.0015; }}});
  auto o = options_for();
  const auto s = select_methods(rows, {}, o).front();
  EXPECT_EQ(s.rope, trait_info(Trait::LeafLength).negligible);
  EXPECT_EQ(s.rope_basis, trait_info(Trait::LeafLength).negligible_basis);
  EXPECT_EQ(s.pairs.at(0).verdict, "equivalent");  // 0.5 mm everywhere, inside ±1 mm
  o.rope[Trait::LeafLength] = 1e-4;
  const auto t = select_methods(rows, {}, o).front();
  EXPECT_EQ(t.rope, 1e-4);
  EXPECT_NE(t.pairs.at(0).verdict, "equivalent");
}

TEST(Select, JsonHasExactlyTheContractsFields) {
  const auto rows = rows_of(8, {{"lw.a", [](int i) -> std::optional<double> { return noise(8, i, 0.001); }},
                                {"lw.b", [](int i) -> std::optional<double> { return noise(9, i, 0.001); }}});
  const auto j = nlohmann::json::parse(selection_json(select_methods(rows, {}, options_for())));
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 1u);
  const auto keys = [](const nlohmann::json& o) {
    std::set<std::string> k;
    for (const auto& [key, v] : o.items()) k.insert(key);
    return k;
  };
  EXPECT_EQ(keys(j[0]), (std::set<std::string>{"trait", "unit", "rope", "ranking", "pairs", "decided", "advice"}));
  EXPECT_EQ(keys(j[0]["ranking"][0]),
            (std::set<std::string>{"method", "rank", "group", "n", "n_failed", "mae", "mape", "seconds_median"}));
  EXPECT_EQ(keys(j[0]["pairs"][0]),
            (std::set<std::string>{"a", "b", "n", "delta", "ci_low", "ci_high", "p", "p_adjusted", "verdict"}));
  EXPECT_EQ(j[0]["unit"], "m");
  EXPECT_DOUBLE_EQ(j[0]["rope"].get<double>(), 1e-3);
}

TEST(Select, TheDiagramIsAPng) {
  const auto rows = rows_of(8, {{"lw.a", [](int i) -> std::optional<double> { return noise(8, i, 0.001); }},
                                {"lw.b", [](int i) -> std::optional<double> { return 0.01 + noise(9, i, 0.001); }}});
  const auto png = selection_png(select_methods(rows, {}, options_for()).front());
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}


// One decision against tests/harness/oracles/select_oracle.py (SciPy 1.10.1
// for the tests and quantiles, the cluster bootstrap written out in Python
// with its own MT19937-64 drawing the same seeded clusters), whose output
// select_oracle.txt is copied here: 24 leaves of 6 plants, three methods,
// method c failing on one leaf.
namespace oracle {

const std::vector<double> k_truth = {0.099662, 0.103156, 0.081611, 0.113198, 0.098612, 0.088195, 0.094743, 0.115247, 0.104504, 0.110718, 0.114063, 0.099389, 0.115985, 0.115529, 0.11838, 0.098597, 0.08758, 0.091043, 0.085449, 0.106733, 0.119415, 0.095601, 0.091906, 0.111375};
const std::vector<double> k_est_a = {0.100351, 0.102822, 0.08322, 0.113174, 0.098526, 0.088752, 0.095025, 0.114088, 0.105311, 0.110944, 0.11321, 0.098846, 0.116686, 0.114652, 0.118138, 0.098058, 0.086333, 0.090702, 0.085696, 0.108036, 0.120872, 0.096424, 0.092743, 0.111677};
const std::vector<double> k_est_b = {0.101446, 0.105572, 0.084483, 0.115629, 0.100848, 0.089585, 0.096491, 0.116653, 0.105864, 0.112439, 0.114846, 0.10103, 0.119476, 0.118368, 0.120858, 0.10176, 0.08881, 0.092925, 0.087226, 0.107984, 0.123111, 0.09981, 0.09602, 0.115066};
const std::vector<double> k_est_c = {0.100719, 0.104125, 0.082147, 0.113927, 0.09781, 0.088294, 0.095019, 0.11629, 0.104876, 0.112278, 0.114732, 0.100857, 0.116759, 0.115678, 0.11851, 0.10074, 0.087777, 0.091028, 0.085779, 0.106602, 0.120863, 0.09578, 0.091953, 0.112608};
constexpr std::size_t kFailedC = 17;
struct Pair { const char *x, *y; std::size_t n; double delta, ci_low, ci_high, p, p_adjusted, p_failures, detect, equivalence; };
const Pair kPairs[] = {
    {"lw.a", "lw.b", 24, -0.0016468333333333317, -0.002347249999999999, -0.000984374999999998, 0.03125, 0.09375, 1.0, 7, std::numeric_limits<double>::infinity()},
    {"lw.a", "lw.c", 23, -2.595652173913045e-05, -0.00023012500000000173, 0.0002624164285714311, 0.6875, 0.6875, 1.0, 68373.68301066656, 1.2091733625224594},
    {"lw.b", "lw.c", 23, 0.0016254782608695634, 0.0009251249999999959, 0.0024143913043478253, 0.03125, 0.09375, 1.0, 7, std::numeric_limits<double>::infinity()},
};
}  // namespace oracle

TEST(SelectOracle, OneDecisionMatchesTheIndependentImplementation) {
  using namespace oracle;
  std::vector<ResultRow> rows;
  std::map<std::string, std::string> plant_of;
  for (std::size_t i = 0; i < k_truth.size(); ++i) {
    const std::string id = "p" + std::to_string(i / 4) + "_leaf_" + std::to_string(i % 4);
    plant_of[id] = "plant_" + std::to_string(i / 4);
    rows.push_back(row(id, "lw.a", k_truth[i], k_est_a[i]));
    rows.push_back(row(id, "lw.b", k_truth[i], k_est_b[i]));
    rows.push_back(row(id, "lw.c", k_truth[i], i == kFailedC ? std::nullopt : std::optional<double>(k_est_c[i])));
  }
  const auto s = select_methods(rows, plant_of, options_for()).front();
  EXPECT_EQ(s.clusters, 6u);
  for (const auto& o : kPairs) {
    const auto* p = find_pair(s, o.x, o.y);
    ASSERT_NE(p, nullptr) << o.x << " " << o.y;
    const double sign = p->a == o.x ? 1.0 : -1.0;  // the oracle's d is loss(x) - loss(y)
    EXPECT_EQ(p->n, o.n);
    EXPECT_NEAR(sign * p->delta, o.delta, 1e-15) << o.x << " " << o.y;
    EXPECT_NEAR(sign > 0 ? p->ci_low : -p->ci_high, o.ci_low, 1e-15) << o.x << " " << o.y;
    EXPECT_NEAR(sign > 0 ? p->ci_high : -p->ci_low, o.ci_high, 1e-15) << o.x << " " << o.y;
    EXPECT_NEAR(p->p, o.p, 1e-12);
    EXPECT_NEAR(p->p_adjusted, o.p_adjusted, 1e-12);
    EXPECT_NEAR(p->p_failures, o.p_failures, 1e-12);
  }
  // Ranks 1 and 2 are a and c: equivalent on what both measured, but c
  // failed once, so undecided; the sample size is the oracle's for that pair.
  ASSERT_FALSE(s.decided);
  const auto& top = s.pairs.front();
  const auto& o = kPairs[1];  // lw.a, lw.c
  ASSERT_EQ(find_pair(s, o.x, o.y), &top) << top.a << " " << top.b;
  EXPECT_EQ(top.accuracy, "equivalent");
  EXPECT_NEAR(s.clusters_to_detect, o.detect, 1e-9 * o.detect);
  EXPECT_NEAR(s.clusters_for_equivalence, o.equivalence, 1e-9 * o.equivalence);
  EXPECT_EQ(s.more_clusters, 1.0);  // 2 in all for equivalence, 6 there already: at least 1 more
}

}  // namespace
}  // namespace tb
