// `compare` judges per sample: a 3 % bias on every sample is caught, noise
// is not, a changed truth is reported as such, a newly failing sample is
// named, and the same run (or a rerun with another bootstrap seed) is
// unchanged. First on constructed rows, then end to end on the built-in
// leaves with a deliberately degraded copy of a method.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/random.hpp"
#include "harness/outputs.hpp"
#include "harness/run.hpp"
#include "harness/run_comparison.hpp"
#include "support/temp_dir.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;

namespace {

// 24 samples of a leaf length around 0.1 m with errors of a few mm.
std::vector<ResultRow> rows_of(const std::string& method, double bias = 0.0, double jitter = 0.0,
                               std::uint64_t seed = 1) {
  std::vector<ResultRow> rows;
  Rng truth_rng(7), error_rng(8), jitter_rng(seed);
  for (int i = 0; i < 24; ++i) {
    ResultRow r;
    r.sample_id = "leaf_" + std::to_string(i);
    r.method = method;
    r.trait = Trait::LeafLength;
    const double t = 0.08 + 0.04 * truth_rng.uniform();
    const double e = t + error_rng.normal(0.002, 0.002);
    r.truth = t;
    r.estimate = e + (e >= t ? 1 : -1) * bias * t + jitter * jitter_rng.normal();
    r.ok = true;
    r.seconds = 0.01;
    rows.push_back(r);
  }
  return rows;
}

const ComparisonRow& row(const RunComparison& c, const std::string& method, const std::string& metric = "abs_error") {
  for (const auto& r : c.rows)
    if (r.method == method && r.metric == metric) return r;
  throw std::runtime_error("no row " + method + " " + metric);
}

}  // namespace

TEST(RunComparison, TheSameRowsAreUnchanged) {
  const auto rows = rows_of("lw.a");
  const auto c = compare_rows(rows, rows, {}, {});
  EXPECT_EQ(row(c, "lw.a").verdict, "unchanged");
  EXPECT_EQ(row(c, "lw.a", "ape").verdict, "unchanged");
  EXPECT_FALSE(c.any_worse());
  // Another bootstrap seed changes nothing: bit-identical estimates decide.
  RunComparisonOptions o;
  o.seed = 99;
  EXPECT_EQ(row(compare_rows(rows, rows, {}, o), "lw.a").verdict, "unchanged");
}

TEST(RunComparison, AThreePercentBiasOnEverySampleIsWorse) {
  const auto c = compare_rows(rows_of("lw.a"), rows_of("lw.a", 0.03), {}, {});
  const auto& r = row(c, "lw.a");
  EXPECT_EQ(r.verdict, "worse");
  EXPECT_GT(r.ci_low, 1e-3);  // about 3 mm on a 0.1 m leaf, past the 1 mm tolerance
  EXPECT_TRUE(c.any_worse());
  EXPECT_EQ(row(c, "lw.a", "ape").verdict, "worse");
  // And the other way round it is an improvement, not silence.
  EXPECT_EQ(row(compare_rows(rows_of("lw.a", 0.03), rows_of("lw.a"), {}, {}), "lw.a").verdict, "better");
}

TEST(RunComparison, JitterFarBelowTheToleranceIsEquivalent) {
  const auto c = compare_rows(rows_of("lw.a"), rows_of("lw.a", 0.0, 2e-5), {}, {});
  EXPECT_EQ(row(c, "lw.a").verdict, "equivalent");
  EXPECT_FALSE(c.any_worse());
}

TEST(RunComparison, ALargeImprovementIsBetter) {
  // 50 % -> 2 % error: the old summary comparison did not show it.
  auto base = rows_of("lw.a"), cur = base;
  for (std::size_t i = 0; i < base.size(); ++i) {
    base[i].estimate = *base[i].truth * 1.5;
    cur[i].estimate = *cur[i].truth * 1.02;
  }
  EXPECT_EQ(row(compare_rows(base, cur, {}, {}), "lw.a").verdict, "better");
}

TEST(RunComparison, AChangedTruthIsReportedNotJudged) {
  auto cur = rows_of("lw.a", 0.03);
  *cur[5].truth += 1e-3;
  const auto c = compare_rows(rows_of("lw.a"), cur, {}, {});
  const auto& r = row(c, "lw.a");
  EXPECT_EQ(r.verdict, "truth_changed");
  ASSERT_EQ(r.truth_changed.size(), 1u);
  EXPECT_EQ(r.truth_changed[0], "leaf_5");
  EXPECT_FALSE(c.any_worse());
  EXPECT_TRUE(c.any_truth_changed());
}

TEST(RunComparison, ANewlyFailingSampleIsWorseByName) {
  auto cur = rows_of("lw.a");
  cur[3].ok = false;
  cur[3].estimate.reset();
  cur[3].error = "lw.a: need at least 3 points, got 2";
  const auto c = compare_rows(rows_of("lw.a"), cur, {}, {});
  const auto& r = row(c, "lw.a");
  EXPECT_EQ(r.verdict, "worse");
  ASSERT_EQ(r.newly_failing.size(), 1u);
  EXPECT_EQ(r.newly_failing[0], "leaf_3");
  EXPECT_NE(comparison_text(c).find("now failing: leaf_3"), std::string::npos);
  // A sample that disappeared from the current run counts as failing.
  auto fewer = rows_of("lw.a");
  fewer.pop_back();
  EXPECT_EQ(row(compare_rows(rows_of("lw.a"), fewer, {}, {}), "lw.a").verdict, "worse");
}

TEST(RunComparison, ClustersWidenTheIntervalOfNestedSamples) {
  // Six plants of four leaves whose change is the plant's: resampling
  // leaves would be overconfident; resampling plants is not.
  auto base = rows_of("lw.a"), cur = base;
  std::map<std::string, std::string> groups;
  for (std::size_t i = 0; i < cur.size(); ++i) {
    const int plant = static_cast<int>(i / 4);
    groups[cur[i].sample_id] = "plant_" + std::to_string(plant);
    const double shift = (plant % 2 ? 1 : -1) * 0.004 + 0.0005;
    cur[i].estimate = *base[i].estimate + ((*base[i].estimate >= *base[i].truth) ? shift : -shift);
  }
  const auto flat = row(compare_rows(base, cur, {}, {}), "lw.a");
  const auto nested = row(compare_rows(base, cur, groups, {}), "lw.a");
  EXPECT_EQ(nested.clusters, 6u);
  EXPECT_GT(nested.ci_high - nested.ci_low, flat.ci_high - flat.ci_low);
}

TEST(RunComparison, OneGroupForEverySampleIsNoNestingAndStillJudged) {
  // eggplant-kinect labels every leaf "leaf": one cluster would give no
  // interval and make a 3 % bias unjudgeable; each sample is its own cluster.
  auto base = rows_of("lw.a"), cur = base;
  std::map<std::string, std::string> groups;
  for (auto& r : cur) {
    groups[r.sample_id] = "leaf";
    r.estimate = *r.estimate + 0.03 * *r.truth * (*r.estimate >= *r.truth ? 1 : -1);
  }
  const auto one = row(compare_rows(base, cur, groups, {}), "lw.a");
  EXPECT_EQ(one.clusters, one.n);
  EXPECT_EQ(one.verdict, "worse");
}

TEST(RunComparison, AMethodInOneRunOnlyIsSaidNotJudged) {
  auto base = rows_of("lw.a"), failing = rows_of("lw.b");
  for (auto& r : failing) r.ok = false, r.estimate.reset(), r.error = "declined";
  auto with_b = base;
  with_b.insert(with_b.end(), failing.begin(), failing.end());
  // lw.b failed everywhere and is gone: missing, not worse.
  auto c = compare_rows(with_b, base, {}, {});
  EXPECT_EQ(row(c, "lw.b").verdict, "missing");
  EXPECT_FALSE(c.any_worse());
  EXPECT_EQ(row(compare_rows(base, with_b, {}, {}), "lw.b").verdict, "new");
  // lw.a was ok and is gone: worse, by sample.
  c = compare_rows(base, {}, {}, {});
  EXPECT_EQ(row(c, "lw.a").verdict, "worse");
}

TEST(RunComparison, RuntimeIsReportedAndGatesOnlyWhenAsked) {
  auto base = rows_of("lw.a"), cur = base;
  for (auto& r : cur) r.seconds *= 3.0;
  RunComparisonOptions o;
  o.runtime = true;
  const auto c = compare_rows(base, cur, {}, o);
  const auto& r = row(c, "lw.a", "seconds");
  EXPECT_NEAR(r.delta, 3.0, 1e-12);
  EXPECT_EQ(r.verdict, "slower");
  EXPECT_FALSE(c.any_worse());
  o.runtime_gate = 2.0;
  EXPECT_TRUE(compare_rows(base, cur, {}, o).any_worse());
}

TEST(RunComparison, ToleranceFilesAreCheckedByKey) {
  tb::test::TempDir dir;
  const auto good = dir.path() / "tol.yaml";
  std::ofstream(good) << "leaf_length: 0.002\nleaf_area: 1e-4\n";
  const auto tol = read_tolerance_file(good);
  EXPECT_DOUBLE_EQ(tol.at(Trait::LeafLength), 0.002);
  const auto bad = dir.path() / "bad.yaml";
  std::ofstream(bad) << "leaf_length: 0.002\nleaf_lenght: 1\n";
  try {
    (void)read_tolerance_file(bad);
    FAIL() << "accepted an unknown trait";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:2: leaf_lenght"), std::string::npos) << e.what();
  }
  const auto neg = dir.path() / "neg.yaml";
  std::ofstream(neg) << "leaf_length: -1\n";
  EXPECT_THROW((void)read_tolerance_file(neg), Error);
}

// End to end: the main job's leaves, once as they are and once with a copy
// of lw.pca_box whose every estimate is moved 3 % of the truth further away.
TEST(RunComparison, ADegradedMethodOnTheBuiltinLeavesIsCaught) {
  const Method& real = builtin_methods().get("lw.pca_box");
  Method degraded = real;
  degraded.measure = [&real](const Sample& s, const MethodCall& call) {
    Measurement m = real.measure(s, call);
    for (auto& [trait, v] : m.values)
      if (auto t = s.truth.find(trait); t != s.truth.end()) v += (v >= t->second ? 1 : -1) * 0.03 * std::abs(t->second);
    return m;
  };
  const Dataset ds = dataset_from_samples("builtin-analytic-leaves", builtin_leaf_set(1));
  RunOptions ro;
  ro.jobs = 2;
  tb::test::TempDir dir;
  ReportContext ctx;
  ctx.bootstrap.resamples = 50;
  const auto a = run_methods(ds, {&real}, ro);
  (void)write_run_outputs(dir.path() / "base", a, ctx);
  (void)write_run_outputs(dir.path() / "same", run_methods(ds, {&real}, ro), ctx);
  (void)write_run_outputs(dir.path() / "worse", run_methods(ds, {&degraded}, ro), ctx);
  const auto same = compare_runs(dir.path() / "base", dir.path() / "same", {});
  for (const auto& r : same.rows) EXPECT_EQ(r.verdict, "unchanged") << r.trait << " " << r.metric;
  const auto worse = compare_runs(dir.path() / "base", dir.path() / "worse", {});
  EXPECT_TRUE(worse.any_worse());
  for (const auto& r : worse.rows) {
    if (r.metric == "abs_error") {
      EXPECT_EQ(r.verdict, "worse") << r.trait;
    }
  }
}
