// Tests of harness/metrics: exact values for a hand-worked case, values
// computed independently in Python for paper rows, undefined cases, input
// errors, numerical care, and the seeded bootstrap.
#include "harness/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/random.hpp"

namespace {

using Vec = std::vector<double>;

// truth 1..4, errors (0.5, -0.5, 0.5, 0.5). By hand (exact fractions):
// Sxx = 5, Syy = 27/4, Sxy = 11/2, so r^2 = 121/135, slope = 11/10,
// intercept = 0, r2_identity = 1 - 1/5, ccc = 11/12; MAPE = 625/24, MPE = 325/24;
// SD of the errors 0.5, so LoA = 0.25 -+ 0.98.
const Vec kHandTruth{1, 2, 3, 4};
const Vec kHandEstimate{1.5, 1.5, 3.5, 4.5};

// corn-tof Table 1 stem height rows (../shared/paper-tables). Expected values
// from plain Python 3 (two-pass sums in double precision; the p-value from
// the closed form of Student's t with 3 degrees of freedom).
const Vec kStemTruth{11.24, 12.38, 13.83, 9.39, 11.81};
const Vec kStemEstimate{10.87, 13.15, 13.23, 7.67, 11.21};

TEST(Metrics, HandWorkedCase) {
  EXPECT_DOUBLE_EQ(tb::bias(kHandTruth, kHandEstimate), 0.25);
  EXPECT_DOUBLE_EQ(tb::mae(kHandTruth, kHandEstimate), 0.5);
  EXPECT_DOUBLE_EQ(tb::rmse(kHandTruth, kHandEstimate), 0.5);
  EXPECT_NEAR(tb::mape(kHandTruth, kHandEstimate), 625.0 / 24.0, 1e-12);
  EXPECT_NEAR(tb::laa(kHandTruth, kHandEstimate), 100.0 - 625.0 / 24.0, 1e-12);
  // Signed: 100/4 (1/2 - 1/4 + 1/6 + 1/8) = 325/24; the -1/4 cancels part of the rest.
  EXPECT_NEAR(tb::mpe(kHandTruth, kHandEstimate), 325.0 / 24.0, 1e-12);
  EXPECT_NEAR(tb::r2(kHandTruth, kHandEstimate), 121.0 / 135.0, 1e-14);
  EXPECT_NEAR(tb::pearson_r(kHandTruth, kHandEstimate), std::sqrt(121.0 / 135.0), 1e-14);
  EXPECT_NEAR(tb::r2_identity(kHandTruth, kHandEstimate), 0.8, 1e-14);
  EXPECT_NEAR(tb::slope(kHandTruth, kHandEstimate), 1.1, 1e-14);
  EXPECT_NEAR(tb::intercept(kHandTruth, kHandEstimate), 0.0, 1e-14);
  EXPECT_NEAR(tb::ccc(kHandTruth, kHandEstimate), 11.0 / 12.0, 1e-14);
  EXPECT_NEAR(tb::loa_low(kHandTruth, kHandEstimate), -0.73, 1e-14);
  EXPECT_NEAR(tb::loa_high(kHandTruth, kHandEstimate), 1.23, 1e-14);
}

TEST(Metrics, CornTofStemHeightAgainstPython) {
  EXPECT_NEAR(tb::bias(kStemTruth, kStemEstimate), -0.5040000000000002, 1e-12);
  EXPECT_NEAR(tb::mae(kStemTruth, kStemEstimate), 0.812, 1e-12);
  EXPECT_NEAR(tb::rmse(kStemTruth, kStemEstimate), 0.9389568680189736, 1e-12);
  EXPECT_NEAR(tb::mape(kStemTruth, kStemEstimate), 7.449543629242259, 1e-11);
  EXPECT_NEAR(tb::laa(kStemTruth, kStemEstimate), 92.55045637075773, 1e-11);
  // The paper prints R^2 = 0.90: the squared Pearson r, not r2_identity.
  EXPECT_NEAR(tb::r2(kStemTruth, kStemEstimate), 0.9002551134232584, 1e-12);
  EXPECT_NEAR(tb::r2_identity(kStemTruth, kStemEstimate), 0.5823432437041667, 1e-12);
  EXPECT_NEAR(tb::pearson_r(kStemTruth, kStemEstimate), 0.9488177451034832, 1e-12);
  EXPECT_NEAR(tb::slope(kStemTruth, kStemEstimate), 1.3220017812138787, 1e-12);
  EXPECT_NEAR(tb::intercept(kStemTruth, kStemEstimate), -4.281080893638796, 1e-11);
  EXPECT_NEAR(tb::ccc(kStemTruth, kStemEstimate), 0.8635848811373188, 1e-12);
  EXPECT_NEAR(tb::loa_low(kStemTruth, kStemEstimate), -2.2400444833010473, 1e-12);
  EXPECT_NEAR(tb::loa_high(kStemTruth, kStemEstimate), 1.2320444833010469, 1e-12);
  // The paper prints p = 0.0138.
  EXPECT_NEAR(tb::pearson_p_value(kStemTruth, kStemEstimate), 0.013792734613853552, 1e-10);
  EXPECT_NEAR(tb::pearson_p_value(kStemTruth, kStemEstimate, true), 0.006896367306926776, 1e-10);
}

TEST(Metrics, InfosInContractOrder) {
  const std::vector<std::string> expected{"n",         "bias",      "mae",       "rmse",     "mape",
                                          "laa",       "r2",        "r2_identity", "pearson_r", "slope",
                                          "intercept", "ccc",       "loa_low",   "loa_high", "mpe"};
  const auto infos = tb::metric_infos();
  ASSERT_EQ(infos.size(), expected.size());
  for (std::size_t i = 0; i < infos.size(); ++i) {
    EXPECT_EQ(infos[i].name, expected[i]);
    EXPECT_EQ(infos[i].higher_is_better, infos[i].better == tb::Better::Higher) << infos[i].name;
    EXPECT_FALSE(infos[i].definition.empty());
  }
  EXPECT_TRUE(tb::find_metric("r2")->higher_is_better);
  EXPECT_FALSE(tb::find_metric("rmse")->higher_is_better);
  EXPECT_EQ(tb::find_metric("mape")->unit_kind, "percent");
  EXPECT_EQ(tb::find_metric("bias")->unit_kind, "trait");
  EXPECT_EQ(tb::find_metric("slope")->target, 1.0);
  EXPECT_EQ(tb::find_metric("nope"), nullptr);
}

TEST(Metrics, AgreementHoldsEveryMetricButN) {
  const tb::Agreement a = tb::agreement(kStemTruth, kStemEstimate, {.resamples = 200});
  EXPECT_EQ(a.n, 5u);
  EXPECT_EQ(a.metrics.size(), tb::metric_infos().size() - 1);
  for (const auto& info : tb::metric_infos())
    EXPECT_EQ(a.metrics.contains(info.name), info.name != "n") << info.name;
  EXPECT_DOUBLE_EQ(a.at("r2").value, tb::r2(kStemTruth, kStemEstimate));
  EXPECT_DOUBLE_EQ(a.at("loa_high").value, tb::loa_high(kStemTruth, kStemEstimate));
  EXPECT_THROW((void)a.at("R2"), tb::Error);
}

TEST(Metrics, UndefinedCasesAreNaN) {
  const Vec empty;
  EXPECT_TRUE(std::isnan(tb::bias(empty, empty)));
  EXPECT_TRUE(std::isnan(tb::mape(empty, empty)));
  // One pair: errors are defined, correlations and limits are not.
  EXPECT_DOUBLE_EQ(tb::bias(Vec{2}, Vec{3}), 1.0);
  EXPECT_TRUE(std::isnan(tb::r2(Vec{2}, Vec{3})));
  EXPECT_TRUE(std::isnan(tb::loa_low(Vec{2}, Vec{3})));
  // Constant truth: no correlation, no fit, no r2_identity.
  const Vec flat{0.1, 0.1, 0.1};  // 0.1 is inexact: the mean need not equal it
  EXPECT_TRUE(std::isnan(tb::r2(flat, Vec{1, 2, 3})));
  EXPECT_TRUE(std::isnan(tb::r2_identity(flat, Vec{1, 2, 3})));
  EXPECT_TRUE(std::isnan(tb::slope(flat, Vec{1, 2, 3})));
  // Constant estimate: r undefined, but the fit (slope 0) is defined.
  EXPECT_TRUE(std::isnan(tb::pearson_r(Vec{1, 2, 3}, flat)));
  EXPECT_DOUBLE_EQ(tb::slope(Vec{1, 2, 3}, flat), 0.0);
  // Zero truth: relative errors undefined, others fine.
  EXPECT_TRUE(std::isnan(tb::mape(Vec{0, 1, 2}, Vec{0.5, 1, 2})));
  EXPECT_TRUE(std::isnan(tb::laa(Vec{0, 1, 2}, Vec{0.5, 1, 2})));
  EXPECT_FALSE(std::isnan(tb::rmse(Vec{0, 1, 2}, Vec{0.5, 1, 2})));
  // All equal and equal to each other: ccc is 0/0.
  EXPECT_TRUE(std::isnan(tb::ccc(Vec{2, 2}, Vec{2, 2})));
  // Perfect agreement.
  EXPECT_DOUBLE_EQ(tb::r2_identity(kStemTruth, kStemTruth), 1.0);
  EXPECT_DOUBLE_EQ(tb::ccc(kStemTruth, kStemTruth), 1.0);
}

TEST(Metrics, BadInputsThrowNamingTheMetric) {
  try {
    (void)tb::agreement(Vec{1, 2, 3, 4, 5}, Vec{1, 2, 3, 4});
    FAIL() << "no throw";
  } catch (const tb::Error& e) {
    EXPECT_STREQ(e.what(), "metrics: truth has 5 values, estimate 4");
    EXPECT_EQ(e.kind(), tb::Error::Kind::Input);
  }
  try {
    (void)tb::rmse(Vec{1, 2}, Vec{1, NAN});
    FAIL() << "no throw";
  } catch (const tb::Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("metrics: rmse: estimate[1] is nan", 0), 0u) << e.what();
  }
  EXPECT_THROW((void)tb::mape(Vec{INFINITY}, Vec{1}), tb::Error);
  EXPECT_THROW((void)tb::agreement(kStemTruth, kStemEstimate, {.resamples = -1}), tb::Error);
  EXPECT_THROW((void)tb::agreement(kStemTruth, kStemEstimate, {.level = 1.0}), tb::Error);
}

// One-pass formulas (sum of squares minus square of sums) lose every digit
// with an offset of 1e9; the centred two-pass sums keep them.
TEST(Metrics, LargeOffsetKeepsPrecision) {
  Vec t, e;
  for (std::size_t i = 0; i < kStemTruth.size(); ++i) {
    t.push_back(1e9 + kStemTruth[i]);
    e.push_back(1e9 + kStemEstimate[i]);
  }
  EXPECT_NEAR(tb::r2(t, e), 0.9002551134232584, 1e-6);
  EXPECT_NEAR(tb::r2_identity(t, e), 0.5823432437041667, 1e-6);
  EXPECT_NEAR(tb::ccc(t, e), 0.8635848811373188, 1e-6);
  EXPECT_NEAR(tb::loa_high(t, e), 1.2320444833010469, 1e-6);
}

// Well-behaved data: estimate = 1.1 * truth + 0.3 + noise.
void linear_data(std::uint64_t seed, std::size_t n, double noise, Vec& t, Vec& e) {
  tb::Rng rng(seed);
  t.clear();
  e.clear();
  for (std::size_t i = 0; i < n; ++i) {
    t.push_back(rng.uniform(5.0, 50.0));
    e.push_back(1.1 * t.back() + 0.3 + rng.normal(0.0, noise));
  }
}

TEST(Metrics, BootstrapIsDeterministicWithItsSeed) {
  Vec t, e;
  linear_data(7, 40, 2.0, t, e);
  const tb::Agreement a = tb::agreement(t, e, {.resamples = 500, .seed = 11});
  const tb::Agreement b = tb::agreement(t, e, {.resamples = 500, .seed = 11});
  const tb::Agreement c = tb::agreement(t, e, {.resamples = 500, .seed = 12});
  for (const auto& [name, value] : a.metrics) {
    EXPECT_EQ(value.ci95.low, b.at(name).ci95.low) << name;
    EXPECT_EQ(value.ci95.high, b.at(name).ci95.high) << name;
  }
  EXPECT_NE(a.at("rmse").ci95.low, c.at("rmse").ci95.low);
}

TEST(Metrics, BootstrapIntervalContainsThePointValue) {
  Vec t, e;
  linear_data(3, 60, 2.0, t, e);
  const tb::Agreement a = tb::agreement(t, e);
  for (const auto& [name, value] : a.metrics) {
    ASSERT_TRUE(std::isfinite(value.value)) << name;
    EXPECT_LT(value.ci95.low, value.value) << name;
    EXPECT_GT(value.ci95.high, value.value) << name;
  }
  // A wider level gives a wider interval.
  const tb::Agreement wide = tb::agreement(t, e, {.level = 0.99});
  EXPECT_LT(wide.at("bias").ci95.low, a.at("bias").ci95.low);
  EXPECT_GT(wide.at("bias").ci95.high, a.at("bias").ci95.high);
}

TEST(Metrics, BootstrapSkippedOrUndefined) {
  const tb::Agreement none = tb::agreement(kStemTruth, kStemEstimate, {.resamples = 0});
  EXPECT_TRUE(std::isnan(none.at("bias").ci95.low));
  EXPECT_FALSE(std::isnan(none.at("bias").value));
  const tb::Agreement one = tb::agreement(Vec{1}, Vec{2});
  EXPECT_EQ(one.n, 1u);
  EXPECT_DOUBLE_EQ(one.at("bias").value, 1.0);
  EXPECT_TRUE(std::isnan(one.at("bias").ci95.low));
  const tb::Agreement zero = tb::agreement(Vec{0, 1, 2}, Vec{1, 1, 2});
  EXPECT_TRUE(std::isnan(zero.at("mape").value));
  EXPECT_TRUE(std::isnan(zero.at("mape").ci95.high));
}

// Coverage sanity: over many datasets drawn with known population bias, the
// 95 % interval of the bias covers it about 95 % of the time (the percentile
// bootstrap runs a little short at n = 40; the band allows for that and for
// the 200 trials).
TEST(Metrics, BootstrapCoverageIsRoughlyNominal) {
  constexpr double kTrueBias = 0.3;
  int covered = 0;
  constexpr int kTrials = 200;
  tb::Rng rng(99);
  for (int trial = 0; trial < kTrials; ++trial) {
    Vec t, e;
    for (int i = 0; i < 40; ++i) {
      t.push_back(rng.uniform(5.0, 50.0));
      e.push_back(t.back() + kTrueBias + rng.normal(0.0, 1.0));
    }
    const auto ci = tb::agreement(t, e, {.resamples = 500, .seed = static_cast<std::uint64_t>(trial)}).at("bias").ci95;
    covered += ci.low <= kTrueBias && kTrueBias <= ci.high ? 1 : 0;
  }
  EXPECT_GE(covered, 176);  // 88 %
  EXPECT_LE(covered, 199);
}

}  // namespace
