// lw.chord (eggplant-lw 1, refs 3-6): the straight distance between the key
// points. Exact on flat and bent ellipses; automatic key points on a leaf
// whose extremes are known exactly.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "methods/lw/chord.hpp"
#include "methods/lw/cross_section.hpp"
#include "support/errors.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;
using tb::test::message_of;

TEST(LwChord, FlatEllipseGivesFullAxesBentGivesTheChord) {
  // The sample's key points are exact (the tips and width ends of the
  // model), so the chords are exact: 2a and 2b flat; bent onto radius R,
  // 2 R sin(a / R) for the length and still 2b for the width (the central
  // cross-section is a straight ruling). On the bent leaf lw.cross_section
  // gives the arc 2a: the chord answers "how far apart are base and tip",
  // the cut "how long is the midrib"; the leaf_length truth is the second.
  for (double R : {double(INFINITY), 0.3, 0.1, 0.06}) {
    EllipseLeafSpec e;
    e.semi_length = 0.08;
    e.semi_width = 0.03;
    e.bend_radius = R;
    e.inclination_deg = 40;
    e.azimuth_deg = 75;
    e.centre = {1, 2, 3};
    const Sample s = make_ellipse_leaf(e, "x");
    const auto r = lw_chord(s);
    const double chord = std::isinf(R) ? 0.16 : 2 * R * std::sin(0.08 / R);
    EXPECT_NEAR(r.leaf_length, chord, 1e-12) << R;
    EXPECT_NEAR(r.leaf_width, 0.06, 1e-12) << R;
    EXPECT_TRUE(r.key_points.length_from_sample);
    if (!std::isinf(R)) {
      EXPECT_LT(r.leaf_length, s.truth.at(Trait::LeafLength));
      EXPECT_NEAR(lw_cross_section(s).leaf_length, s.truth.at(Trait::LeafLength), 1e-4) << R;
    }
  }
}

TEST(LwChord, AutomaticKeyPointsAreTheBoxExtremes) {
  // Concentric rings of an ellipse including its boundary at angles 0, 90,
  // 180, 270 deg: the PCA box extremes are exactly (+-a, 0) and (0, +-b).
  const double a = 0.07, b = 0.03;
  Sample s;
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (int ring = 1; ring <= 20; ++ring)
    for (int k = 0; k < 360; ++k) {
      const double th = 2 * std::numbers::pi * k / 360.0, f = ring / 20.0;
      s.cloud.points.push_back(rot * Vec3(f * a * std::cos(th), f * b * std::sin(th), 0) + Vec3(0.5, 0, 0));
    }
  ChordOptions o;
  o.use_sample_key_points = false;
  const auto r = lw_chord(s, o);
  EXPECT_NEAR(r.leaf_length, 2 * a, 1e-12);
  EXPECT_NEAR(r.leaf_width, 2 * b, 1e-12);
  EXPECT_FALSE(r.key_points.length_from_sample || r.key_points.width_from_sample);
  // With use_sample_key_points on but no key points in the sample, the
  // automatic rule is used all the same, and the note says so.
  EXPECT_EQ(lw_chord(s).key_points.note(), "key points: automatic (PCA box extremes, eggplant-lw 2.2)");
}

TEST(LwChord, CoincidentKeyPointsAreRefused) {
  Sample s = make_ellipse_leaf({}, "x");
  s.key_points.width_right = s.key_points.width_left;
  EXPECT_EQ(message_of([&] { (void)lw_chord(s); }), "width: the two key points coincide");
  // A run names the method (with_owner).
  EXPECT_EQ(with_owner("lw.chord", message_of([&] { (void)builtin_methods().get("lw.chord").measure(s, {}); })),
            "lw.chord: width: the two key points coincide");
}
