// filter.mie, our stand-in for lettuce-kinect 2.4.1's multi-view
// interference elimination (methods/stage/filter/mie.hpp): two parallel planes 4 mm
// apart (a scattering double layer) become one layer at the middle; a single
// noisy plane stays nearly as it was; the two layers of a thin bent sheet
// meet at its mid-surface; two leaves 3 cm apart are not touched; a thin
// stem is left alone; the same bits with one thread and many; the same
// bits when later iterations test only the points near a move as when
// every point is tested; the stage and its errors.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/random.hpp"
#include "core/sample.hpp"
#include "methods/stage.hpp"
#include "methods/stage/filter/mie.hpp"
#include "support/errors.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

constexpr double kPi = std::numbers::pi;

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// A square layer of n points at height z, half-width w, noise sd along z.
void add_layer(std::vector<Vec3>& pts, std::size_t n, double z, double w, double sd, Rng& rng) {
  for (std::size_t i = 0; i < n; ++i)
    pts.emplace_back(rng.uniform(-w, w), rng.uniform(-w, w), z + rng.normal(0.0, sd));
}

}  // namespace

TEST(StageMie, DoubleLayerFourMillimetresApartBecomesOneAtTheMiddle) {
  Rng rng(1);
  std::vector<Vec3> pts;
  add_layer(pts, 8000, 0.0, 0.03, 0.0003, rng);
  add_layer(pts, 8000, 0.004, 0.03, 0.0003, rng);
  const MieResult r = mie_collapse(pts);
  std::vector<double> err;
  double lower_mean = 0.0, upper_mean = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    err.push_back(std::abs(r.points[i].z() - 0.002));
    (i < 8000 ? lower_mean : upper_mean) += r.points[i].z() / 8000.0;
    // Only along the local normal (z here, to PCA accuracy; away from the
    // square's edges, where half a ball tilts the PCA plane more).
    if (std::max(std::abs(pts[i].x()), std::abs(pts[i].y())) < 0.02) {
      EXPECT_LT((r.points[i] - pts[i]).head<2>().norm(), 1e-4);
    }
  }
  std::printf("[ double layer 4 mm ] |z - mid| median %.3g mm, 99 %% %.3g mm; layer means %.4f, %.4f mm; %zu moved, "
              "%d iterations\n",
              1e3 * quantile(err, 0.5), 1e3 * quantile(err, 0.99), 1e3 * lower_mean, 1e3 * upper_mean,
              r.moved_points, r.iterations_run);
  EXPECT_NEAR(lower_mean, 0.002, 1e-4);
  EXPECT_NEAR(upper_mean, 0.002, 1e-4);
  EXPECT_LT(quantile(err, 0.5), 0.0004);  // each layer keeps its own 0.3 mm noise
  EXPECT_LT(quantile(err, 0.99), 0.0012);
  EXPECT_GE(r.moved_points, 15800u);
  EXPECT_LE(r.iterations_run, 3);
}

TEST(StageMie, SingleNoisyPlaneIsNearlyUnchanged) {
  Rng rng(2);
  std::vector<Vec3> pts;
  add_layer(pts, 16000, 0.1, 0.05, 0.0005, rng);
  const MieResult r = mie_collapse(pts);
  std::printf("[ single plane, 0.5 mm noise ] %zu of %zu moved, max shift %.3g mm\n", r.moved_points, pts.size(),
              1e3 * r.max_shift);
  EXPECT_LT(static_cast<double>(r.moved_points), 0.002 * static_cast<double>(pts.size()));
}

TEST(StageMie, BentSheetsTwoLayersMeetAtItsMidSurface) {
  // A quarter of a cylinder of radius 5 cm, 6 cm tall, seen as two layers
  // at R -+ 2 mm with 0.2 mm noise: a curled leaf's double layer.
  const double R = 0.05;
  Rng rng(3);
  std::vector<Vec3> pts;
  for (double rho : {R - 0.002, R + 0.002})
    for (int i = 0; i < 10000; ++i) {
      const double th = rng.uniform(0.0, kPi / 2), z = rng.uniform(0.0, 0.06), d = rho + rng.normal(0.0, 0.0002);
      pts.emplace_back(d * std::cos(th), d * std::sin(th), z);
    }
  const MieResult r = mie_collapse(pts);
  std::vector<double> err;
  for (const auto& p : r.points) err.push_back(std::abs(p.head<2>().norm() - R));
  std::printf("[ bent double layer ] |rho - R| median %.3g mm, 95 %% %.3g mm, max %.3g mm; %zu moved\n",
              1e3 * quantile(err, 0.5), 1e3 * quantile(err, 0.95), 1e3 * quantile(err, 1.0), r.moved_points);
  EXPECT_LT(quantile(err, 0.5), 0.0003);
  EXPECT_LT(quantile(err, 0.95), 0.0008);
}

TEST(StageMie, TwoLeavesThreeCentimetresApartAreNotTouched) {
  Rng rng(4);
  std::vector<Vec3> pts;
  add_layer(pts, 6000, 0.0, 0.03, 0.0003, rng);
  add_layer(pts, 6000, 0.03, 0.03, 0.0003, rng);
  const MieResult r = mie_collapse(pts);
  EXPECT_EQ(r.moved_points, 0u);
  EXPECT_EQ(r.iterations_run, 0);
  EXPECT_EQ(r.points, pts);
  // 12 mm apart: beyond max_separation and the radius, still two.
  std::vector<Vec3> near;
  add_layer(near, 6000, 0.0, 0.03, 0.0003, rng);
  add_layer(near, 6000, 0.012, 0.03, 0.0003, rng);
  EXPECT_EQ(mie_collapse(near).moved_points, 0u);
}

TEST(StageMie, ThinStemIsLeftAlone) {
  // A stem of radius 2.5 mm: across its section the offsets are bimodal
  // (arcsine, Ashman's D = 4.1 < 5).
  Rng rng(5);
  std::vector<Vec3> pts;
  for (int i = 0; i < 8000; ++i) {
    const double th = rng.uniform(0, 2 * kPi);
    pts.emplace_back(0.0025 * std::cos(th), 0.0025 * std::sin(th), rng.uniform(0.0, 0.1));
  }
  const MieResult r = mie_collapse(pts);
  std::printf("[ stem r = 2.5 mm ] %zu of %zu moved\n", r.moved_points, pts.size());
  EXPECT_LT(static_cast<double>(r.moved_points), 0.05 * static_cast<double>(pts.size()));
}

TEST(StageMie, SameBitsWithOneThreadAndMany) {
  Rng rng(6);
  std::vector<Vec3> pts;
  add_layer(pts, 3000, 0.0, 0.02, 0.0003, rng);
  add_layer(pts, 3000, 0.003, 0.02, 0.0003, rng);
  const MieResult many = mie_collapse(pts);
  tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
  const MieResult one = mie_collapse(pts);
  EXPECT_EQ(one.points, many.points);
  EXPECT_GT(one.moved_points, 0u);
}

TEST(StageMie, StageMovesPointsKeepsAttributesAndRefusesBadOptions) {
  Rng rng(7);
  Sample s;
  add_layer(s.cloud.points, 3000, 0.0, 0.02, 0.0003, rng);
  add_layer(s.cloud.points, 3000, 0.004, 0.02, 0.0003, rng);
  for (std::size_t i = 0; i < s.cloud.size(); ++i) s.cloud.labels.push_back(i < 3000 ? 1 : 2);
  StageCall call;
  call.settings = {{"iterations", "3"}};
  const auto report = apply_stage(builtin_stages().get("filter.mie"), s, call);
  EXPECT_EQ(s.cloud.size(), 6000u);
  EXPECT_EQ(s.cloud.labels.size(), 6000u);
  EXPECT_EQ(s.cloud.labels[2999], 1);
  EXPECT_GT(report.values.at("moved_points"), 5000.0);
  EXPECT_LE(report.values.at("iterations_run"), 3.0);
  MieOptions o;
  o.max_separation = 0.0005;
  EXPECT_EQ(message_of([&] { (void)mie_collapse(s.cloud.points, o); }),
            "max_separation must lie in (min_separation = 0.001, 1] m, got 0.0005");
  EXPECT_EQ(message_of([&] { (void)mie_collapse({}); }), "filter.mie: the cloud is empty");
}

TEST(StageMie, TestingOnlyPointsNearAMoveGivesTheBitsOfTestingEveryPoint) {
  // After the first iteration mie_collapse tests only the points within
  // radius of a point that moved. The oracle: one iteration per call, every
  // point tested each time, fed back. A curled double layer whose ends and
  // curvature keep a few points moving for several iterations, beside a
  // flat one that collapses at once.
  const double R = 0.02;
  Rng rng(11);
  std::vector<Vec3> pts;
  for (double rho : {R - 0.003, R + 0.003})
    for (int i = 0; i < 6000; ++i) {
      const double th = rng.uniform(0.0, rho > R ? kPi : 0.8 * kPi), z = rng.uniform(0.0, 0.04);
      const double d = rho + rng.normal(0.0, 0.0005);
      pts.emplace_back(d * std::cos(th), d * std::sin(th), z);
    }
  add_layer(pts, 3000, 0.10, 0.02, 0.0005, rng);
  for (int i = 0; i < 2000; ++i) pts.emplace_back(rng.uniform(0.0, 0.03), rng.uniform(-0.02, 0.02), 0.105 + rng.normal(0.0, 0.0005));
  const MieResult all = mie_collapse(pts);
  std::printf("[ moves per iteration ]");
  for (const auto m : all.moved_per_iteration) std::printf(" %zu", m);
  std::printf("\n");
  ASSERT_GE(all.iterations_run, 2) << "the case must move points after the first iteration";
  MieOptions one;
  one.iterations = 1;
  std::vector<Vec3> oracle = pts;
  std::vector<std::size_t> moved;
  for (int it = 0; it < MieOptions{}.iterations; ++it) {
    MieResult step = mie_collapse(oracle, one);
    if (step.iterations_run == 0) break;
    moved.push_back(step.moved_per_iteration[0]);
    oracle = std::move(step.points);
  }
  EXPECT_EQ(all.moved_per_iteration, moved);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) differ += all.points[i] != oracle[i];
  EXPECT_EQ(differ, 0u);
}
