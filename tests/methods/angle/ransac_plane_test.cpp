// angle.ransac_plane (corn-tof 2.4.3, 3.4): a plane leaving a cylinder at a
// known angle gives it exactly (one iteration: the adaptive k falls to 0 at
// w = 1), with outliers and with noise; the adaptive k; seeds and errors;
// synthetic V3 maize leaves against their leaf_angle truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/random.hpp"
#include "harness/run.hpp"
#include "methods/angle/ransac_plane.hpp"
#include "methods/method.hpp"
#include "methods/stage.hpp"
#include "support/corn_plants.hpp"
#include "support/errors.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"

using namespace tb;
using tb::test::message_of;

using tb::test::leaf_strip;

namespace {

Sample leaf_sample(const std::vector<Vec3>& leaf, const std::vector<Vec3>& stem) {
  Sample s;
  s.cloud.points = leaf;
  s.parts[kPartStem].points = stem;
  return s;
}

}  // namespace

TEST(AngleRansacPlane, PlaneMeetingACylinderAtAKnownAngle) {
  const auto stem = tb::test::elliptic_cylinder(0.005, 0.004, 0.3, {0, 0}, 0.0, 0.2, 0.002, 36);
  for (double deg : {10.0, 30.0, 45.0, 60.0, 85.0}) {
    const Sample s = leaf_sample(leaf_strip(deg, 0.1, 0.006, 0.2, 0.02, 0.002), stem);
    const auto m = builtin_methods().get("angle.ransac_plane").measure(s, {});
    EXPECT_NEAR(m.values.at(Trait::LeafAngle), deg, 1e-7) << deg;
    const Line3 axis{Vec3::Zero(), Vec3::UnitZ()};
    const RansacPlaneResult r = angle_ransac_plane(s.cloud.points, axis, {}, 1);
    EXPECT_EQ(r.iterations, 1u);  // w = 1: k = 0 after the first plane
    EXPECT_EQ(r.inliers, r.near_points);
    EXPECT_NEAR(r.leaf_angle, deg, 1e-7);
    // Only the points within 0.05 m of the axis take part.
    const double a = deg * std::numbers::pi / 180.0;
    std::size_t expect = 0;
    for (const auto& p : s.cloud.points) expect += std::hypot(p.x(), p.y()) <= 0.05;
    EXPECT_EQ(r.near_points, expect);
    (void)a;
  }
}

// corn-tof 2.4.3 measures against the stem centre line L: with a part
// "stem_axis" (the slice-ellipse centres) the axis is that line, not the
// stem points' (centre_line = false falls back to them). A leaf plane at
// 30 degrees from z meets a centre line tilted 10 degrees toward it at
// exactly 20 degrees.
TEST(AngleRansacPlane, StemAxisIsTheCentreLineWhenGiven) {
  const auto stem = tb::test::elliptic_cylinder(0.005, 0.004, 0.3, {0, 0}, 0.0, 0.2, 0.002, 36);
  Sample s = leaf_sample(leaf_strip(30.0, 0.1, 0.006, 0.2, 0.02, 0.002), stem);
  const double tilt = 10.0 * std::numbers::pi / 180.0;
  for (int k = 0; k < 5; ++k)
    s.parts[kPartStemAxis].points.push_back(0.04 * k * Vec3(std::sin(tilt), 0.0, std::cos(tilt)));
  const auto& method = builtin_methods().get("angle.ransac_plane");
  const auto m = method.measure(s, {});
  EXPECT_NEAR(m.values.at(Trait::LeafAngle), 20.0, 1e-7);
  ASSERT_FALSE(m.notes.empty());
  EXPECT_NE(m.notes.front().find("centre line L through 5 slice-ellipse centres"), std::string::npos) << m.notes.front();
  MethodCall off;
  off.settings = {{"centre_line", "false"}};
  EXPECT_NEAR(method.measure(s, off).values.at(Trait::LeafAngle), 30.0, 1e-7);
  // Two centres make the line through both; one (or coincident ones) is no line: the stem points.
  s.parts[kPartStemAxis].points.resize(2);
  EXPECT_NEAR(method.measure(s, {}).values.at(Trait::LeafAngle), 20.0, 1e-7);
  s.parts[kPartStemAxis].points.resize(1);
  EXPECT_NEAR(method.measure(s, {}).values.at(Trait::LeafAngle), 30.0, 1e-7);
  // The skeleton baseline takes the same axis.
  s.parts[kPartStemAxis].points = {Vec3::Zero(), 0.1 * Vec3(std::sin(tilt), 0.0, std::cos(tilt))};
  const auto& skeleton = builtin_methods().get("angle.skeleton");
  EXPECT_NE(skeleton.measure(s, {}).notes.back().find("stem centre line L"), std::string::npos);
  EXPECT_NE(skeleton.measure(s, off).notes.back().find("PCA line of"), std::string::npos);
}

TEST(AngleRansacPlane, OutliersAndNoise) {
  const Line3 axis{Vec3::Zero(), Vec3::UnitZ()};
  for (double sd : {0.0, 0.0005, 0.001}) {
    auto leaf = leaf_strip(35.0, 0.1, 0.006, 0.06, 0.02, 0.001);
    Rng rng(8);
    for (auto& p : leaf) p += sd * Vec3(rng.normal(), rng.normal(), rng.normal());
    const std::size_t clean = leaf.size();
    for (std::size_t k = 0; k < clean * 2 / 3; ++k)  // 40 % outliers in the box around
      leaf.emplace_back(rng.uniform(-0.04, 0.04), rng.uniform(-0.04, 0.04), rng.uniform(0.05, 0.15));
    RansacPlaneOptions o;
    if (sd == 0.0) o.inlier_distance = 1e-6;  // exact points: a band that lets no outlier into the refit
    const RansacPlaneResult r = angle_ransac_plane(leaf, axis, o, 3);
    std::printf("[ransac_plane] 35 deg, noise %.1f mm, 40 %% outliers: %.3f deg, %zu of %zu inliers, %zu iterations\n",
                1e3 * sd, r.leaf_angle, r.inliers, r.near_points, r.iterations);
    EXPECT_NEAR(r.leaf_angle, 35.0, sd == 0.0 ? 1e-7 : 1.0);
    EXPECT_LT(r.iterations, 500u);
    const RansacPlaneResult again = angle_ransac_plane(leaf, axis, o, 3);
    EXPECT_EQ(again.leaf_angle, r.leaf_angle);
    EXPECT_EQ(again.iterations, r.iterations);
  }
}

TEST(AngleRansacPlane, AdaptiveIterationCount) {
  EXPECT_NEAR(ransac_iterations(0.99, 0.5, 500), std::log(0.01) / std::log(0.875), 1e-12);  // 34.5
  EXPECT_EQ(ransac_iterations(0.99, 0.1, 500), 500.0);  // 4603 capped
  EXPECT_EQ(ransac_iterations(0.99, 0.0, 500), 500.0);
  EXPECT_EQ(ransac_iterations(0.99, 1.0, 500), 0.0);
}

TEST(AngleRansacPlane, Errors) {
  const auto leaf = leaf_strip(30.0, 0.1, 0.006, 0.1, 0.01, 0.002);
  Sample s;
  s.cloud.points = leaf;
  EXPECT_EQ(message_of([&] { (void)builtin_methods().get("angle.ransac_plane").measure(s, {}); }),
            "angle.ransac_plane: the leaf sample has no 'stem_axis' or 'stem' part (its plant's stem centre line or stem "
            "points, which the pipeline supplies): no stem axis");
  const Line3 far{Vec3(1, 1, 0), Vec3::UnitZ()};
  EXPECT_EQ(message_of([&] { (void)angle_ransac_plane(leaf, far, {}, 1); }),
            "0 leaf points within 0.05 m of the stem axis, a plane needs 3");
  RansacPlaneOptions o;
  o.probability = 1.0;
  EXPECT_EQ(message_of([&] { (void)angle_ransac_plane(leaf, far, o, 1); }),
            "option probability = 1 is outside its valid range (0, 1)");
}

// The catalogue entry: counts in the details, the axis in the notes, and
// the method's own refusals named by the harness.
TEST(AngleRansacPlane, CatalogueEntryDetailsAndMessages) {
  const auto stem = tb::test::elliptic_cylinder(0.005, 0.004, 0.3, {0, 0}, 0.0, 0.2, 0.002, 36);
  Sample s = leaf_sample(leaf_strip(45.0, 0.1, 0.006, 0.2, 0.02, 0.002), stem);
  const auto& method = builtin_methods().get("angle.ransac_plane");
  const Measurement m = method.measure(s, {});
  const RansacPlaneOptions o;
  const RansacPlaneResult r = angle_ransac_plane(s.cloud.points, leaf_stem_axis(s, o, "test"), o, 0);  // seed 0: {}
  EXPECT_EQ(m.values.at(Trait::LeafAngle), r.leaf_angle);
  EXPECT_EQ(m.details.at("near_points"), static_cast<double>(r.near_points));
  EXPECT_EQ(m.details.at("inliers"), static_cast<double>(r.inliers));
  EXPECT_EQ(m.details.at("iterations"), static_cast<double>(r.iterations));
  ASSERT_EQ(m.notes.size(), 1u);
  EXPECT_EQ(m.notes.front().rfind("stem axis: the PCA line of ", 0), 0u) << m.notes.front();
  for (auto& p : s.cloud.points) p.x() += 1.0;  // the leaf away from the stem
  EXPECT_EQ(run_one(method, s, {}).error,
            "angle.ransac_plane: 0 leaf points within 0.05 m of the stem axis, a plane needs 3");
}

// Synthetic V3 maize (ideal sensor): each leaf's points (true labels) with
// the plant's stem points, against the leaf_angle truth (least-squares plane
// of the true blade within 0.05 m of the true axis).
TEST(AngleRansacPlane, SyntheticCornTofLeaves) {
  double sum = 0.0, worst = 0.0;
  int n = 0;
  for (int index = 0; index < 5; ++index) {
    const auto& p = tb::test::corn_plant("corn-tof-v3", index, SensorKind::Ideal, 1e6);
    for (const auto& leaf : tb::test::corn_leaves(p)) {
      const std::size_t k = leaf.index;
      MethodCall call;
      call.seed = 100 + k;
      const double est =
          builtin_methods().get("angle.ransac_plane").measure(leaf.sample, call).values.at(Trait::LeafAngle);
      const double err = est - leaf.truth;
      std::printf("[ransac_plane] %s leaf %zu: %.2f deg (true %.2f, %+.2f)\n", p.sample.id.c_str(), k + 1, est,
                  leaf.truth, err);
      sum += std::abs(err);
      worst = std::max(worst, std::abs(err));
      ++n;
      EXPECT_NEAR(est, leaf.truth, 5.0) << p.sample.id << " leaf " << k + 1;
    }
  }
  std::printf("[ransac_plane] corn-tof-v3 ideal: %d leaves, mean |error| %.2f deg, worst %.2f deg\n", n, sum / n, worst);
  EXPECT_LT(sum / n, 2.0);
}
