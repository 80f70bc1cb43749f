// lw.pca_box (mvs-ornamentals II-G-2): exact cases first, then degenerate
// input, then seeded sweeps over analytic leaves, which check
// angle.pca_normal on the same leaves (its exact cases are in
// tests/methods/angle/pca_normal_test.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/random.hpp"
#include "methods/angle/pca_normal.hpp"
#include "methods/lw/pca_box.hpp"
#include "support/errors.hpp"
#include "support/ring_leaves.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;
using tb::test::ellipse_rings;
using tb::test::message_of;
using tb::test::tilt;

TEST(PcaBox, FlatEllipseGivesFullAxesInAnyPose) {
  const double a = 0.07, b = 0.03;
  for (double inc : {0.0, 25.0, 60.0, 89.0})
    for (double az : {0.0, 40.0, 200.0}) {
      const auto r = lw_pca_box(ellipse_rings(a, b, INFINITY, tilt(inc, az), {0.3, -1.2, 0.8}));
      EXPECT_NEAR(r.leaf_length, 2 * a, 1e-12) << inc << " " << az;
      EXPECT_NEAR(r.leaf_width, 2 * b, 1e-12);
      EXPECT_NEAR(r.thickness, 0.0, 1e-12);
    }
}

TEST(PcaBox, BentEllipseGivesTheChordNotTheArc) {
  // Bent developably onto an arc of radius R, the midrib keeps its length 2a
  // (the leaf_length truth) but the box side is the chord 2 R sin(a / R):
  // both correct answers, to different questions. The width is unchanged.
  const double a = 0.08, b = 0.025, R = 0.1;
  const auto r = lw_pca_box(ellipse_rings(a, b, R, tilt(30, 10), {0, 0, 0.5}));
  EXPECT_NEAR(r.leaf_length, 2 * R * std::sin(a / R), 1e-12);
  EXPECT_NEAR(r.leaf_width, 2 * b, 1e-12);
  EXPECT_LT(r.leaf_length, 2 * a * 0.9);  // 11 % short at a / R = 0.8
}

TEST(PcaBox, DegenerateLeavesGiveClearErrors) {
  PointCloud two;
  two.points = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_EQ(message_of([&] { (void)lw_pca_box(two); }), "lw.pca_box: need at least 3 points, got 2");
  PointCloud same;
  same.points.assign(50, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(message_of([&] { (void)lw_pca_box(same); }), "lw.pca_box: all 50 points coincide");
  PointCloud line;
  for (int i = 0; i < 20; ++i) line.points.push_back(Vec3(1, 2, 3) * (0.01 * i));
  EXPECT_NE(message_of([&] { (void)angle_pca_normal(line, Vec3::UnitZ()); }).find("angle.pca_normal: the 20 points are collinear"),
            std::string::npos);
  PointCloud empty;
  EXPECT_EQ(message_of([&] { (void)angle_pca_normal(empty, Vec3::UnitZ()); }),
            "angle.pca_normal: need at least 3 points, got 0");
}

TEST(PcaBox, RegisteredMethodsReadSamplesAndRefuseOptions) {
  const auto& reg = builtin_methods();
  Sample s = make_ellipse_leaf({}, "leaf");
  const auto m = reg.get("lw.pca_box").measure(s, {});
  EXPECT_EQ(m.values.size(), 2u);
  EXPECT_NEAR(m.values.at(Trait::LeafLength), 0.12, 0.002);
  MethodCall bad;
  bad.settings["slab_width"] = "0.001";
  EXPECT_NE(message_of([&] { (void)reg.get("lw.pca_box").measure(s, bad); }).find("unknown option 'slab_width'"),
            std::string::npos);
}

// Sweep: random analytic leaves, 4000 points uniform by area. Tolerances:
// the extreme points of a uniform sample fall short of the ellipse tips by
// about (A / n) ^ (2/3) scaled by the tip curvature (0.3-0.6 mm here), so
// flat-leaf length and width are within 1.5 % below truth; noise of 0.5 mm
// adds at most about 1 mm of box thickness and turns the normal by < 1 deg.
TEST(PcaBox, SweepOverFlatAnalyticLeaves) {
  Rng rng(2026);
  for (int i = 0; i < 40; ++i) {
    EllipseLeafSpec spec;
    spec.semi_length = rng.uniform(0.04, 0.10);
    spec.semi_width = spec.semi_length / rng.uniform(1.3, 3.0);
    spec.inclination_deg = rng.uniform(0, 85);
    spec.azimuth_deg = rng.uniform(0, 360);
    spec.noise_sd = i % 2 ? 0.0005 : 0.0;
    spec.seed = 100 + i;
    const Sample s = make_ellipse_leaf(spec, "sweep");
    const auto box = lw_pca_box(s.cloud);
    const auto inc = angle_pca_normal(s.cloud, s.frame.up);
    const double L = s.truth.at(Trait::LeafLength), W = s.truth.at(Trait::LeafWidth);
    EXPECT_LT(box.leaf_length, L * 1.005) << i;
    EXPECT_GT(box.leaf_length, L * 0.985) << i;
    EXPECT_LT(box.leaf_width, W * 1.005 + 0.001) << i;
    EXPECT_GT(box.leaf_width, W * 0.985) << i;
    EXPECT_NEAR(inc.leaf_inclination, spec.inclination_deg, 1.0) << i;
  }
}

// Sweep over bent leaves: the box length follows the chord 2 R sin(a / R)
// (within the same sampling shortfall as flat leaves), never the arc, and the
// normal of a symmetric bend stays the tilt.
TEST(PcaBox, SweepOverBentAnalyticLeavesFollowsTheChord) {
  Rng rng(77);
  for (int i = 0; i < 30; ++i) {
    EllipseLeafSpec spec;
    spec.semi_length = rng.uniform(0.04, 0.10);
    spec.semi_width = spec.semi_length / rng.uniform(1.5, 3.0);
    spec.bend_radius = spec.semi_length / rng.uniform(0.2, 0.6);
    spec.inclination_deg = rng.uniform(0, 80);
    spec.azimuth_deg = rng.uniform(0, 360);
    spec.seed = 500 + i;
    const Sample s = make_ellipse_leaf(spec, "bent");
    const double chord = 2 * spec.bend_radius * std::sin(spec.semi_length / spec.bend_radius);
    const auto box = lw_pca_box(s.cloud);
    EXPECT_LT(box.leaf_length, chord * 1.001) << i;
    EXPECT_GT(box.leaf_length, chord * 0.985) << i;
    EXPECT_LT(box.leaf_length, s.truth.at(Trait::LeafLength)) << i;
    EXPECT_NEAR(angle_pca_normal(s.cloud, s.frame.up).leaf_inclination, spec.inclination_deg, 1.0) << i;
  }
}

TEST(PcaBox, FarFromTheOriginLosesNoPrecision) {
  // A 14 cm leaf 10 km from the origin (georeferenced scans): the covariance
  // must not cancel away its variance.
  const auto r = lw_pca_box(ellipse_rings(0.07, 0.03, INFINITY, tilt(20, 30), {1e4, -1e4, 50}));
  EXPECT_NEAR(r.leaf_length, 0.14, 1e-9);
  EXPECT_NEAR(r.leaf_width, 0.06, 1e-9);
  const auto n = angle_pca_normal(ellipse_rings(0.07, 0.03, INFINITY, tilt(20, 30), {1e4, -1e4, 50}), Vec3::UnitZ());
  EXPECT_NEAR(n.leaf_inclination, 20.0, 1e-6);
}
