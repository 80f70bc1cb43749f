// The reference truth (harness/reference_truth.hpp): exact cases, the
// distribution of the reading error against its sd, and determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <set>
#include <string>
#include <vector>

#include "core/csv.hpp"
#include "harness/reference_truth.hpp"

using namespace tb;

namespace {

InstrumentModel model(double resolution, double sd, double relative_sd = 0.0) {
  InstrumentModel m;
  m.instrument = "test";
  m.resolution = resolution;
  m.sd = sd;
  m.relative_sd = relative_sd;
  m.source = "test";
  return m;
}

// Sample mean and sd of the reference minus the exact value over `n` samples.
std::pair<double, double> error_moments(const InstrumentModel& m, double exact, int n, bool relative) {
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    double d = reference_value(m, exact, 7, fmt::format("s{:05d}", i), Trait::LeafLength) - exact;
    if (relative) d /= exact;
    sum += d;
    sum2 += d * d;
  }
  const double mean = sum / n;
  return {mean, std::sqrt((sum2 - n * mean * mean) / (n - 1))};
}

}  // namespace

TEST(ReferenceTruth, NoErrorGivesTheExactValue) {
  for (double x : {0.0, 1e-6, 0.123456789, 3.5, 87.25})
    EXPECT_EQ(reference_value(model(0.0, 0.0), x, 1, "plant_001", Trait::HeightRelative), x) << x;
  // Any model at scale 0 is the exact value (the sweep's first point).
  InstrumentModel m = model(0.001, 0.002, 0.05);
  m.bias = 0.003;
  m.relative_bias = -0.02;
  for (double x : {0.0417, 0.25, 1.9})
    EXPECT_EQ(reference_value(m, x, 1, "plant_001", Trait::HeightRelative, 0.0), x) << x;
}

TEST(ReferenceTruth, ResolutionOnlyRoundsToTheGraduation) {
  const InstrumentModel ruler = model(0.001, 0.0);  // 1 mm graduation, no reading error
  EXPECT_DOUBLE_EQ(reference_value(ruler, 0.12345, 1, "a", Trait::LeafLength), 0.123);
  EXPECT_DOUBLE_EQ(reference_value(ruler, 0.12355, 1, "a", Trait::LeafLength), 0.124);
  EXPECT_DOUBLE_EQ(reference_value(ruler, 0.1, 1, "a", Trait::LeafLength), 0.1);
  // 0.5 degree graduation.
  EXPECT_DOUBLE_EQ(reference_value(model(0.5, 0.0), 37.3, 1, "a", Trait::LeafInclination), 37.5);
  EXPECT_DOUBLE_EQ(reference_value(model(0.5, 0.0), 37.2, 1, "a", Trait::LeafInclination), 37.0);
  // Scale 2 doubles the graduation.
  EXPECT_DOUBLE_EQ(reference_value(model(0.5, 0.0), 37.6, 1, "a", Trait::LeafInclination, 2.0), 38.0);
  // With a reading error every reference is a multiple of the graduation.
  const InstrumentModel read = model(0.001, 0.0015);
  for (int i = 0; i < 200; ++i) {
    const double v = reference_value(read, 0.2 + 1e-4 * i, 3, fmt::format("leaf_{}", i), Trait::LeafWidth);
    EXPECT_NEAR(v * 1000.0, std::round(v * 1000.0), 1e-9) << v;
  }
}

// The reading error over 20000 keys: mean 0 and sd the model's (the sd's own
// standard error here is 0.5 %; 3 % fails a model off by a factor).
TEST(ReferenceTruth, ReadingErrorHasTheModelsSd) {
  const int n = 20000;
  const auto [mean, sd] = error_moments(model(0.0, 0.002), 0.15, n, false);
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.002 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.002, 0.03 * 0.002);
  const auto [rmean, rsd] = error_moments(model(0.0, 0.0, 0.05), 0.004, n, true);
  EXPECT_NEAR(rmean, 0.0, 4.0 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(rsd, 0.05, 0.03 * 0.05);
  // Scale 2: twice the sd.
  double sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double d = reference_value(model(0.0, 0.002), 0.15, 7, fmt::format("s{:05d}", i), Trait::LeafLength, 2.0) - 0.15;
    sum2 += d * d;
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.004, 0.03 * 0.004);
  // Biases shift every reading.
  InstrumentModel biased = model(0.0, 0.0);
  biased.bias = 0.001;
  biased.relative_bias = 0.1;
  EXPECT_DOUBLE_EQ(reference_value(biased, 0.2, 1, "a", Trait::LeafLength), 0.2 * 1.1 + 0.001);
}

TEST(ReferenceTruth, DeterministicPerSeedSampleAndTrait) {
  const InstrumentModel m = model(0.0, 0.01);
  const double a = reference_value(m, 1.0, 5, "plant_003", Trait::HeightRelative);
  EXPECT_EQ(reference_value(m, 1.0, 5, "plant_003", Trait::HeightRelative), a);
  EXPECT_NE(reference_value(m, 1.0, 6, "plant_003", Trait::HeightRelative), a);   // seed
  EXPECT_NE(reference_value(m, 1.0, 5, "plant_004", Trait::HeightRelative), a);   // sample
  EXPECT_NE(reference_value(m, 1.0, 5, "plant_003", Trait::HeightAbsolute), a);   // trait
  // Independent of the row order and of the method: a run's rows in any order
  // get the same reference per (sample, trait).
  RunResult run;
  for (const char* method : {"m1", "m2"})
    for (const char* sample : {"p1", "p2", "p3"}) {
      ResultRow r;
      r.sample_id = sample;
      r.method = method;
      r.trait = Trait::HeightRelative;
      r.truth = 0.2;
      r.estimate = 0.21;
      r.ok = true;
      run.rows.push_back(r);
    }
  RunResult reversed = run;
  std::reverse(reversed.rows.begin(), reversed.rows.end());
  ReferenceProtocol protocol{{Trait::HeightRelative, m}};
  const RunResult x = with_reference_truth(run, protocol, 5);
  const RunResult y = with_reference_truth(reversed, protocol, 5);
  for (const auto& r : x.rows) {
    EXPECT_EQ(*r.truth, reference_value(m, 0.2, 5, r.sample_id, r.trait));
    for (const auto& q : y.rows)
      if (q.sample_id == r.sample_id) {
        EXPECT_EQ(*q.truth, *r.truth);
      }
  }
  // A trait the protocol does not list keeps the exact truth.
  EXPECT_EQ(*with_reference_truth(run, ReferenceProtocol{{Trait::LeafLength, m}}, 5).rows[0].truth, 0.2);
  // reference_truth.csv: one row per (sample, trait), not per method.
  const CsvTable t = parse_csv(reference_truth_csv(run, protocol, 5), "reference_truth.csv");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.header, (std::vector<std::string>{"sample", "trait", "exact", "reference", "instrument"}));
  EXPECT_EQ(t.rows[0][0], "p1");
  EXPECT_EQ(std::stod(t.rows[0][3]), reference_value(m, 0.2, 5, "p1", Trait::HeightRelative));
}
