// angle.skeleton (corn-tof 3.4's baseline; skeleton ours): a straight strip
// leaving a cylinder at a known angle gives it exactly (its level-set
// centroids lie on the midline by symmetry); a strip bent into a circular
// arc gives the angle of the chord of its first 5 cm; errors; synthetic V3
// maize leaves against their leaf_angle truth (the plane's, which the
// skeleton only approximates: the paper's skeleton erred by 80 %).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "harness/run.hpp"
#include "methods/angle/skeleton.hpp"
#include "methods/method.hpp"
#include "methods/stage.hpp"
#include "support/corn_plants.hpp"
#include "support/errors.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"

using namespace tb;
using tb::test::message_of;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

TEST(AngleSkeleton, StraightStripFromACylinder) {
  const auto stem = tb::test::elliptic_cylinder(0.005, 0.004, 0.0, {0, 0}, 0.0, 0.2, 0.002, 36);
  for (double deg : {20.0, 45.0, 70.0}) {
    Sample s;
    s.cloud.points = tb::test::leaf_strip(deg, 0.1, 0.006, 0.2, 0.01, 0.001);
    s.parts[kPartStem].points = stem;
    const auto m = builtin_methods().get("angle.skeleton").measure(s, {});
    EXPECT_NEAR(m.values.at(Trait::LeafAngle), deg, 1e-6) << deg;
    const SkeletonAngleResult r = angle_skeleton(s.cloud.points, Line3{Vec3::Zero(), Vec3::UnitZ()});
    EXPECT_GT(r.nodes.size(), 30u);
    EXPECT_NEAR(r.junction.y(), 0.0, 1e-12);  // the base edge's midpoint is nearest the axis
  }
}

TEST(AngleSkeleton, BentStripGivesItsInitialChord) {
  // The midrib leaves at 40 degrees from the axis and bends away from it on
  // a circle of radius R; the chord over arc length 0.05 m (the level sets
  // within initial_length) turns by half the arc's angle, 0.05 / (2R).
  const double start = 40.0 * kDeg, radius = 0.15, half_width = 0.008, step = 0.001;
  std::vector<Vec3> leaf;
  for (double s = 0.006; s <= 0.2; s += step) {
    const double phi = start + (s - 0.006) / radius;  // tangent angle from +z, in the x-z plane
    // Midrib point by integrating the tangent from (s0 sin a, 0, s0 cos a).
    const double x = 0.006 * std::sin(start) + radius * (std::cos(start) - std::cos(phi));
    const double z = 0.1 + 0.006 * std::cos(start) + radius * (std::sin(phi) - std::sin(start));
    for (double v = -half_width; v <= half_width + 1e-12; v += step) leaf.emplace_back(x, v, z);
  }
  const SkeletonAngleResult r = angle_skeleton(leaf, Line3{Vec3::Zero(), Vec3::UnitZ()});
  // The nodes within 0.05 m cover arc [0, ~0.05]; the kNN geodesic runs a
  // little long, so the covered arc is slightly shorter.
  const double expect = (start + 0.05 / (2 * radius)) / kDeg;
  std::printf("[skeleton] bent strip: %.3f deg (chord of the first 5 cm %.3f, tangent at the base 40)\n", r.leaf_angle,
              expect);
  EXPECT_NEAR(r.leaf_angle, expect, 1.0);
}

TEST(AngleSkeleton, Errors) {
  Sample s;
  s.cloud.points = tb::test::leaf_strip(30.0, 0.1, 0.006, 0.1, 0.01, 0.002);
  EXPECT_EQ(message_of([&] { (void)builtin_methods().get("angle.skeleton").measure(s, {}); }),
            "angle.skeleton: the leaf sample has no 'stem_axis' or 'stem' part (its plant's stem centre line or stem "
            "points, which the pipeline supplies): no stem axis");
  SkeletonAngleOptions o;
  o.initial_length = 0.001;
  EXPECT_EQ(message_of([&] { (void)angle_skeleton(s.cloud.points, Line3{}, o); }),
            "0 skeleton nodes within initial_length = 0.001 m of the junction, the direction needs 2");
  o = {};
  o.bin = 0;
  EXPECT_EQ(message_of([&] { (void)angle_skeleton(s.cloud.points, Line3{}, o); }),
            "option bin = 0 is outside its valid range (0, 1]");
}

// The catalogue entry: the skeleton's size and junction in the details,
// the method's own refusals named by the harness.
TEST(AngleSkeleton, CatalogueEntryDetailsAndMessages) {
  Sample s;
  s.cloud.points = tb::test::leaf_strip(30.0, 0.1, 0.006, 0.2, 0.01, 0.001);
  s.parts[kPartStem].points = tb::test::elliptic_cylinder(0.005, 0.004, 0.0, {0, 0}, 0.0, 0.2, 0.002, 36);
  const auto& method = builtin_methods().get("angle.skeleton");
  const Measurement m = method.measure(s, {});
  const SkeletonAngleOptions o;
  const SkeletonAngleResult r = angle_skeleton(s.cloud.points, leaf_stem_axis(s, o, "test"), o);
  EXPECT_EQ(m.values.at(Trait::LeafAngle), r.leaf_angle);
  EXPECT_EQ(m.details.at("skeleton_nodes"), static_cast<double>(r.nodes.size()));
  EXPECT_EQ(m.details.at("junction_x_m"), r.junction.x());
  EXPECT_EQ(m.details.at("junction_y_m"), r.junction.y());
  EXPECT_EQ(m.details.at("junction_z_m"), r.junction.z());
  MethodCall call;
  call.settings = {{"initial_length", "0.001"}};
  EXPECT_EQ(run_one(method, s, call).error,
            "angle.skeleton: 0 skeleton nodes within initial_length = 0.001 m of the junction, the direction needs 2");
}

TEST(AngleSkeleton, SyntheticCornTofLeaves) {
  double sum = 0.0, worst = 0.0;
  int n = 0;
  for (int index = 0; index < 5; ++index) {
    const auto& p = tb::test::corn_plant("corn-tof-v3", index, SensorKind::Ideal, 1e6);
    for (const auto& leaf : tb::test::corn_leaves(p)) {
      const double est = builtin_methods().get("angle.skeleton").measure(leaf.sample, {}).values.at(Trait::LeafAngle);
      const double err = est - leaf.truth;
      sum += std::abs(err);
      worst = std::max(worst, std::abs(err));
      ++n;
      EXPECT_GE(est, 0.0);
      EXPECT_LE(est, 90.0);
    }
  }
  std::printf("[skeleton] corn-tof-v3 ideal: %d leaves, mean |error| %.2f deg, worst %.2f deg against the plane truth\n",
              n, sum / n, worst);
  EXPECT_GT(n, 15);
  EXPECT_LT(sum / n, 20.0);
}
