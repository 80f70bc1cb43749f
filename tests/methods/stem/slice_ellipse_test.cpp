// stem.slice_ellipse (corn-tof 2.2, Alg. 1): an elliptic cylinder gives its
// axes (exactly up to the 0.1 mm raster), with and without noise; a wider
// clump on top stops Alg. 1 at the stem top; errors; and synthetic V3 maize
// (corn-tof-v3) against the true stem axes. Also home of the cached corn
// plants the other corn tests share.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "core/random.hpp"
#include "harness/run.hpp"
#include "methods/method.hpp"
#include "methods/stem/slice_ellipse.hpp"
#include "support/corn_plants.hpp"
#include "support/errors.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"

using namespace tb;
using tb::test::message_of;


using tb::test::elliptic_cylinder;

TEST(StemSliceEllipse, EllipticCylinderGivesItsAxes) {
  const double a = 0.006, b = 0.0035;
  const auto pts = elliptic_cylinder(a, b, 0.5, {0.01, -0.02}, 0.14, 0.24, 0.0005, 240);
  const SliceEllipseStem r = stem_slice_ellipse(pts);
  std::printf("[slice_ellipse] cylinder 12 x 7 mm: %.4f x %.4f mm, angle %.3f rad, %zu ellipses, linkage %zu\n",
              1e3 * r.e3.major, 1e3 * r.e3.minor, r.e3.angle, r.all.size(), r.linkage.size());
  // One ellipse per slice, all linked; the raster is 0.1 mm.
  EXPECT_EQ(r.all.size(), 50u);
  EXPECT_EQ(r.linkage.size(), 50u);
  EXPECT_NEAR(r.e3.major, 2 * a, 1.5e-4);
  EXPECT_NEAR(r.e3.minor, 2 * b, 1.5e-4);
  EXPECT_NEAR(r.e3.angle, 0.5, 0.02);
  EXPECT_NEAR(r.e3.centre.x(), 0.01, 5e-5);
  EXPECT_NEAR(r.e3.centre.y(), -0.02, 5e-5);
  // No merged leaves above: the centre line runs through all of E2, vertically.
  EXPECT_EQ(r.stop, 49u);
  EXPECT_GT(r.axis.direction.z(), 1.0 - 1e-6);
  EXPECT_NEAR(r.axis.distance(Vec3(0.01, -0.02, 0.2)), 0.0, 5e-5);
  // The Method adapter gives the same.
  Sample s;
  s.level = Level::Plant;
  s.cloud.points = pts;
  const auto m = builtin_methods().get("stem.slice_ellipse").measure(s, {});
  EXPECT_DOUBLE_EQ(m.values.at(Trait::StemMajorAxis), r.e3.major);
  EXPECT_DOUBLE_EQ(m.values.at(Trait::StemMinorAxis), r.e3.minor);
  EXPECT_EQ(m.details.at("ellipses"), 50.0);
  EXPECT_EQ(m.details.at("linkage_ellipses"), 50.0);
  EXPECT_EQ(m.details.at("stop"), 50.0);
  EXPECT_EQ(m.details.at("stem_top_z_m"), r.top.z());
}

TEST(StemSliceEllipse, NoiseWidensTheOuterContour) {
  // The outer contour runs along the outermost noisy points: the axes grow
  // by about twice the noise sd (a property of contour-based fitting).
  const double a = 0.006, b = 0.0035;
  for (double sd : {0.0002, 0.0005}) {
    const auto pts = elliptic_cylinder(a, b, 1.2, {0, 0}, 0.0, 0.1, 0.0005, 240, sd, 7);
    const SliceEllipseStem r = stem_slice_ellipse(pts);
    std::printf("[slice_ellipse] noise %.1f mm: %.4f x %.4f mm (true 12 x 7)\n", 1e3 * sd, 1e3 * r.e3.major,
                1e3 * r.e3.minor);
    EXPECT_GT(r.e3.major, 2 * a - 1e-4);
    EXPECT_LT(r.e3.major, 2 * a + 8 * sd + 2e-4);
    EXPECT_GT(r.e3.minor, 2 * b - 1e-4);
    EXPECT_LT(r.e3.minor, 2 * b + 8 * sd + 2e-4);
  }
}

TEST(StemSliceEllipse, MergedLeavesAboveStopTheStemAtItsTop) {
  // A stem 0.1 m tall, then a clump 2.2 times as wide (area 4.7 x e3's):
  // linked (overlap 1 / 4.7 >= 20 %) but Alg. 1 stops below it.
  auto pts = elliptic_cylinder(0.005, 0.004, 0.0, {0, 0}, 0.0, 0.1, 0.0005, 200);
  const auto clump = elliptic_cylinder(0.011, 0.0088, 0.0, {0, 0}, 0.1025, 0.15, 0.0005, 400);
  pts.insert(pts.end(), clump.begin(), clump.end());
  const SliceEllipseStem r = stem_slice_ellipse(pts);
  std::printf("[slice_ellipse] clump: linkage %zu, stop %zu at z = %.4f m, e3 %.4f x %.4f mm\n", r.linkage.size(),
              r.stop, r.top.z(), 1e3 * r.e3.major, 1e3 * r.e3.minor);
  EXPECT_GT(r.linkage.size(), r.stop + 1);  // the clump is in E2
  EXPECT_NEAR(r.top.z(), 0.1, 0.0035);      // within a slice step (3 mm) of the top
  EXPECT_NEAR(r.e3.major, 0.010, 1.5e-4);
  EXPECT_NEAR(r.e3.minor, 0.008, 1.5e-4);
}

TEST(StemSliceEllipse, Errors) {
  EXPECT_EQ(message_of([] { (void)stem_slice_ellipse(std::vector<Vec3>(4, Vec3::Zero())); }),
            "need at least 5 plant points, got 4");
  SliceEllipseOptions o;
  o.slices = 0;
  EXPECT_EQ(message_of([&] { (void)stem_slice_ellipse(std::vector<Vec3>(9, Vec3::Zero()), o); }),
            "option slices = 0 is outside its valid range [1, 10000]");
  o = {};
  o.small_area = 5;
  EXPECT_EQ(message_of([&] { (void)stem_slice_ellipse(std::vector<Vec3>(9, Vec3::Zero()), o); }),
            "need 0 < small_area (t_n) <= large_area (t_m), got t_n = 5, t_m = 4");
  // Five scattered points: no component of 250 px.
  const std::vector<Vec3> sparse{{0, 0, 0}, {0.1, 0, 0.01}, {0, 0.1, 0.02}, {0.1, 0.1, 0.03}, {0.05, 0.05, 0.04}};
  EXPECT_NE(message_of([&] { (void)stem_slice_ellipse(sparse); }).find("no slice has a component of at least 250 px"),
            std::string::npos);
  Sample s;
  s.cloud.points = sparse;
  s.frame.up = Vec3::UnitY();
  EXPECT_NE(message_of([&] { (void)builtin_methods().get("stem.slice_ellipse").measure(s, {}); }).find("needs z up"),
            std::string::npos);
  // What a user reads: the harness names the method.
  EXPECT_EQ(run_one(builtin_methods().get("stem.slice_ellipse"), s, {}).error,
            "stem.slice_ellipse: needs z up; the sample's up is (0, 1, 0)");
  s.frame.up = Vec3::UnitZ();
  MethodCall call;
  call.settings = {{"small_area", "5"}};
  EXPECT_EQ(run_one(builtin_methods().get("stem.slice_ellipse"), s, call).error,
            "stem.slice_ellipse: need 0 < small_area (t_n) <= large_area (t_m), got t_n = 5, t_m = 4");
}

// Synthetic V3 maize (ideal sensor, 1 point per mm², plant points only)
// against the true axes, which the truth takes 2 cm above the stem base.
// The paper's e3 comes from the two bottom-most linked ellipses, at the
// base, where the lowest blade of these plants touches the stem: merged
// with it, they overestimate the axes, as the paper's plant #4 (3.6).
// bottom_area_ratio = 2 (ours) skips them; what is left is the taper
// between the base and 2 cm.
TEST(StemSliceEllipse, SyntheticCornTofPlants) {
  double worst = 0.0;
  int good = 0;
  for (int index = 0; index < 5; ++index) {
    const auto& p = tb::test::corn_plant("corn-tof-v3", index, SensorKind::Ideal, 1e6);
    const double tm = p.sample.model.truth.at(Trait::StemMajorAxis), tn = p.sample.model.truth.at(Trait::StemMinorAxis);
    for (double ratio : {0.0, 2.0}) {
      SliceEllipseOptions o;
      o.bottom_area_ratio = ratio;
      const SliceEllipseStem r = stem_slice_ellipse(p.plant.points, o);
      const double em = (r.e3.major - tm) / tm, en = (r.e3.minor - tn) / tn;
      std::printf("[slice_ellipse] %s ratio %.0f: major %.2f mm (true %.2f, %+.1f %%), minor %.2f mm (true %.2f, "
                  "%+.1f %%), linkage %zu, e1 z %.4f, stop z %.4f (stem top %.4f)\n",
                  p.sample.id.c_str(), ratio, 1e3 * r.e3.major, 1e3 * tm, 100 * em, 1e3 * r.e3.minor, 1e3 * tn,
                  100 * en, r.linkage.size(), r.linkage[r.e1].z, r.top.z(),
                  p.sample.model.stem.base.z() + p.sample.model.stem.length);
      // Never well below the stem: merged leaves only add.
      EXPECT_GT(em, -0.10) << p.sample.id;
      EXPECT_GT(en, -0.10) << p.sample.id;
      if (ratio > 0.0 && std::abs(em) < 0.15 && std::abs(en) < 0.20) ++good;
      if (ratio > 0.0) worst = std::max({worst, std::abs(em), std::abs(en)});
    }
  }
  // Measured (seed 1): the paper's rule +74 % to +346 % on every plant; with
  // the ratio 2, plant 2 (+12 %, +11 %) within 15 / 20 %, the others
  // still linked to leaf crossings: the clean ideal scan's stem rings are 1-2
  // px wide after closing and fall below t_c = 250 px in many slices, which
  // breaks the stem's column of linked ellipses (real ToF noise thickens
  // them).
  std::printf("[slice_ellipse] corn-tof-v3 ideal, bottom_area_ratio 2: %d of 5 within 15 / 20 %%, worst %.1f %%\n",
              good, 100 * worst);
  EXPECT_GE(good, 1);
}

// The paper's sensor: SR4000 turntable scans of corn-tof-v3 (plant points
// by their true labels). The pot rim hides the stem's base, so the lowest
// linked ellipses sit higher; ToF noise widens the contours. Measured
// (seed 1): the paper's rule +20 to +137 % (major), +65 to +226 % (minor);
// bottom_area_ratio 2: +11 to +30 % (major), +65 to +110 % (minor: the
// noise, several mm, is a large share of a 4-8 mm axis). The paper itself
// reports 7.9 % and 15.2 % on its five real plants.
TEST(StemSliceEllipse, SyntheticCornTofSr4000Scans) {
  for (int index = 0; index < 3; ++index) {
    const auto& p = tb::test::corn_plant("corn-tof-v3", index, SensorKind::Sr4000, 1e6);
    const double tm = p.sample.model.truth.at(Trait::StemMajorAxis), tn = p.sample.model.truth.at(Trait::StemMinorAxis);
    for (double ratio : {0.0, 2.0}) {
      SliceEllipseOptions o;
      o.bottom_area_ratio = ratio;
      const SliceEllipseStem r = stem_slice_ellipse(p.plant.points, o);
      std::printf("[slice_ellipse] %s SR4000 ratio %.0f: major %.2f mm (true %.2f, %+.1f %%), minor %.2f mm (true "
                  "%.2f, %+.1f %%), linkage %zu\n",
                  p.sample.id.c_str(), ratio, 1e3 * r.e3.major, 1e3 * tm, 100 * (r.e3.major - tm) / tm,
                  1e3 * r.e3.minor, 1e3 * tn, 100 * (r.e3.minor - tn) / tn, r.linkage.size());
      EXPECT_GT(r.e3.major, 0.8 * tm) << p.sample.id;
      EXPECT_GT(r.e3.minor, 0.8 * tn) << p.sample.id;
    }
  }
}
