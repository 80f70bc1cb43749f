// lw.cutting_plane (eggplant-lw 2.2, eq. 3-6, Fig. 5b-c, Alg. 2): the
// fallback of cutting planes that lie in the leaf on flat ellipses, the
// paper's equations on a bent one, the fallback rules' sensitivity over crop
// leaves, and the arched strap that defeats lw.cross_section's PCA frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "core/random.hpp"
#include "methods/common/pca.hpp"
#include "methods/lw/chord.hpp"
#include "methods/lw/cross_section.hpp"
#include "methods/lw/cutting_plane.hpp"
#include "support/errors.hpp"
#include "support/leaf_samples.hpp"
#include "synthetic/analytic_leaf.hpp"
#include "synthetic/leaf_crops.hpp"

using namespace tb;
using tb::test::ellipse_leaf;
using tb::test::message_of;

TEST(LwCuttingPlane, FlatEllipseFallsBackToTheCrossSectionPlane) {
  // The leaf point nearest each chord's midpoint lies in the leaf plane, so
  // the three points fix the leaf's own plane, not a cut: both cuts use the
  // cross-section plane, and give 2a and 2b as lw.cross_section does.
  const auto& m = builtin_methods().get("lw.cutting_plane");
  for (double inc : {0.0, 45.0, 80.0}) {
    const Sample s = ellipse_leaf(0.06, 0.03, INFINITY, inc, 120);
    const auto r = lw_cutting_plane(s);
    EXPECT_TRUE(r.length.fell_back && r.width.fell_back) << inc;
    EXPECT_GT(r.length.offset_angle_deg, 60.0);  // beside the chord, in the leaf's tangent plane
    EXPECT_NEAR(r.leaf_length, 0.12, 1e-9);
    EXPECT_NEAR(r.leaf_width, 0.06, 1e-9);
    const auto out = m.measure(s, {});
    ASSERT_EQ(out.notes.size(), 2u);
    EXPECT_EQ(out.notes[1],
              "plane perpendicular to the leaf used for the length and width (the three points fix no plane "
              "across the leaf)");
  }
}

// Eq. 3-6: p_target is the leaf point nearest the chord's midpoint (checked
// against a scan), the plane holds p_start, p_end and p_target. On a bent
// leaf the midpoint of the length chord lies R (1 - cos(a/R)) off the
// surface, the plane stands across the leaf (angle to uov near 90 deg) and
// the cut is the midrib: 2a as lw.cross_section. The width chord is the
// straight ruling at the centre, on the surface: collinear within a point
// spacing, so the width falls back.
TEST(LwCuttingPlane, BentEllipseFollowsEquationsThreeToSix) {
  const double a = 0.08, b = 0.025, R = 0.1;
  const Sample s = ellipse_leaf(a, b, R, 30, 10);
  const auto r = lw_cutting_plane(s);
  const auto& pts = s.cloud.points;
  const Vec3 center = 0.5 * (r.key_points.length_start + r.key_points.length_end);
  double best = INFINITY;
  for (const auto& p : pts) best = std::min(best, (p - center).norm());
  EXPECT_DOUBLE_EQ((r.length.target - center).norm(), best);
  EXPECT_NEAR(best, R * (1 - std::cos(a / R)), 1e-3);  // sagitta 30 mm, within a point spacing
  EXPECT_FALSE(r.length.fell_back);
  EXPECT_LT(r.length.offset_angle_deg, 5.0);  // across the chord, along the leaf's normal
  EXPECT_GT(r.length.plane_angle_deg, 85.0);
  const Vec3 d = r.key_points.length_end - r.key_points.length_start;
  EXPECT_NEAR(r.length.normal.dot(d.normalized()), 0.0, 1e-12);
  EXPECT_NEAR(r.length.normal.dot((r.length.target - r.key_points.length_start).normalized()), 0.0, 1e-12);
  EXPECT_NEAR(r.leaf_length, 2 * a, 1e-4);
  EXPECT_TRUE(r.width.fell_back);
  EXPECT_NEAR(r.leaf_width, 2 * b, 2e-5);
}

// The fallback rules of lw.cutting_plane (cutting_plane.hpp), over 30
// random leaves each of eggplant, Maranta and Dieffenbachia, noise-free and
// with 0.5 mm noise (binned at 5 mm so that the zigzag does not hide the
// plane's effect). Where a three-point plane tips into the leaf, either
// rule replaces it: the offset angle before cutting, the grazing test
// (slab twice the perpendicular plane's) after. With both, every cut is
// within 1 % noise-free and 1.5 % noisy whatever max_offset_angle_deg in
// 15-90 deg; lower thresholds only replace more planes (for no gain, and
// the paper's plane is the method), 90 leaves the grazing test alone. 30
// deg is where the offset rule still catches the flat leaves and rulings
// it exists for (LwCuttingPlane.FlatEllipseFallsBackToTheCrossSectionPlane,
// BentEllipseFollowsEquationsThreeToSix).
TEST(LwCuttingPlane, OffsetAngleSensitivity) {
  struct Tally {
    double worst = 0;
    int fell_back = 0;
  };
  std::map<std::pair<double, double>, Tally> tally;  // (noise, threshold)
  for (Crop crop : {Crop::Eggplant, Crop::Maranta, Crop::Dieffenbachia}) {
    Rng rng(derive_seed(4, crop_name(crop)));
    for (int i = 0; i < 30; ++i) {
      LeafSpec spec = random_leaf_spec(crop, rng);
      spec.petiole.reset();
      const LeafModel m = build_leaf(spec);
      const auto n = static_cast<std::size_t>(m.truth.at(Trait::LeafArea) * 1e6);
      const double L = m.truth.at(Trait::LeafLength), W = m.truth.at(Trait::LeafWidth);
      for (double noise : {0.0, 0.0005}) {
        const Sample s = test::sample_leaf_model(m, n, noise, 7 + i);
        for (double threshold : {15.0, 30.0, 90.0}) {
          CuttingPlaneOptions o;
          o.max_offset_angle_deg = threshold;
          o.bin_width = noise > 0 ? 0.005 : 0.0;
          const auto r = lw_cutting_plane(s, o);
          auto& t = tally[{noise, threshold}];
          t.worst = std::max({t.worst, std::abs(r.leaf_length / L - 1), std::abs(r.leaf_width / W - 1)});
          t.fell_back += r.length.fell_back + r.width.fell_back;
        }
      }
    }
  }
  for (const auto& [key, t] : tally)
    std::printf("[cutting plane] noise %.1f mm, max_offset_angle_deg %2.0f: worst |error| %.2f %%, %d of 180 cuts "
                "fell back\n",
                key.first * 1e3, key.second, 100 * t.worst, t.fell_back);
  const auto at = [&](double noise, double threshold) { return tally[std::make_pair(noise, threshold)]; };
  for (double threshold : {15.0, 30.0, 90.0}) {
    EXPECT_LT(at(0.0, threshold).worst, 0.01) << threshold;
    EXPECT_LT(at(0.0005, threshold).worst, 0.015) << threshold;
  }
  for (double noise : {0.0, 0.0005}) {
    EXPECT_GT(at(noise, 15.0).fell_back, at(noise, 30.0).fell_back);
    EXPECT_GT(at(noise, 30.0).fell_back, at(noise, 90.0).fell_back);
  }
}

// A strap bent into an arch whose sagitta exceeds its width (b = 12 mm,
// a = 15 cm, R = 0.2 m: sagitta 54 mm). PCA's second axis is then the
// sagitta, its third (w) the width direction: eggplant-lw's frame ("u is
// the axis of leaf length, v ... width, w ... thickness") no longer holds.
// lw.cross_section's length plane, holding the chord and that w, misses the
// arch between its ends: no cut points, an error. lw.cutting_plane needs no
// frame (2.2: "the process of coordinate system transformation can be
// omitted"): the chord's midpoint lies under the arch's apex, the plane
// through the apex is the midrib's, and the cut gives 2a (the polyline is
// inscribed: short by (g/R)^2 / 24 over its gaps); the width falls back to
// the plane holding the leaf's normal at the centre, the true section: 2b.
TEST(LwCuttingPlane, ArchedStrapKeepsTheMidribWhereThePcaFrameFails) {
  EllipseLeafSpec e;
  e.semi_length = 0.15;
  e.semi_width = 0.012;
  e.bend_radius = 0.2;
  e.inclination_deg = 20;
  e.points = 20000;
  const Sample s = make_ellipse_leaf(e, "arch");
  const auto frame = pca_frame(s.cloud.points, "test");
  const Vec3 width_direction = (*s.key_points.width_right - *s.key_points.width_left).normalized();
  EXPECT_GT(std::abs(frame.axis(2).dot(width_direction)), 0.99);
  EXPECT_EQ(message_of([&] { (void)lw_cross_section(s); }).rfind("lw.cross_section: length: no leaf point within", 0),
            0u);
  const auto r = lw_cutting_plane(s);
  EXPECT_FALSE(r.length.fell_back);
  EXPECT_LT(r.length.offset_angle_deg, 2.0);
  EXPECT_NEAR(r.leaf_length, 0.3, 3e-4);
  EXPECT_TRUE(r.width.fell_back);
  EXPECT_NEAR(r.leaf_width, 0.024, 1e-4);
  EXPECT_NEAR(lw_chord(s).leaf_length, 2 * 0.2 * std::sin(0.15 / 0.2), 1e-12);  // 0.273 m: the chord
}
