// lw.cross_section (eggplant-lw 2.2, Fig. 5a): exact cases on analytic
// ellipses (flat: the full axes; bent: the arc length where lw.chord gives
// the chord). The arched strap that defeats its PCA frame is in
// cutting_plane_test.cpp, degenerate leaves, options and registration of the
// plane family in plane_sweep_test.cpp, the slab's sensitivity in
// tests/methods/common/slab_polyline_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "methods/lw/chord.hpp"
#include "methods/lw/cross_section.hpp"
#include "support/leaf_samples.hpp"

using namespace tb;
using tb::test::ellipse_leaf;

// On a flat leaf the cut points, moved onto a plane perpendicular to the
// leaf through the chord, lie on the chord itself (the two planes meet in
// it): the polyline is the chord to rounding, 2a and 2b with the sample's
// key points at the tips and the width ends.
TEST(LwCrossSection, FlatEllipseGivesFullAxesInAnyPose) {
  const double a = 0.07, b = 0.03;
  for (double inc : {0.0, 25.0, 60.0, 89.0})
    for (double az : {0.0, 40.0, 200.0}) {
      const auto r = lw_cross_section(ellipse_leaf(a, b, INFINITY, inc, az));
      EXPECT_NEAR(r.leaf_length, 2 * a, 1e-9) << inc << " " << az;
      EXPECT_NEAR(r.leaf_width, 2 * b, 1e-9) << inc << " " << az;
      EXPECT_TRUE(r.key_points.length_from_sample && r.key_points.width_from_sample);
      EXPECT_GT(r.length_cut.slab_points, 50u);
      EXPECT_NEAR(r.length_normal.norm(), 1.0, 1e-12);
    }
}

// Bent developably onto an arc of radius R along the midrib, the leaf keeps
// its length 2a (the leaf_length truth): the length plane holds the midrib,
// the cut points slide onto the arc exactly (the surface is a cylinder along
// the cut's normal), and the polyline is inscribed in the arc, short by
// sum g^3 / (24 R^2) over its gaps g (a few mm at 4000 points: < 3e-5 m).
// lw.chord gives 2 R sin(a / R) for the same leaf. Both are correct
// answers, to different questions: how long the midrib is, and how far
// apart base and tip are. The width cut is the straight ruling at the
// centre: 2b.
TEST(LwCrossSection, BentEllipseGivesTheArcWhereTheChordGivesTheChord) {
  const double a = 0.08, b = 0.025, R = 0.1;
  for (double inc : {0.0, 30.0, 75.0}) {
    const Sample s = ellipse_leaf(a, b, R, inc, 10);
    const auto r = lw_cross_section(s);
    EXPECT_NEAR(r.leaf_length, 2 * a, 1e-4) << inc;
    EXPECT_NEAR(r.leaf_width, 2 * b, 2e-5) << inc;
    const auto chord = lw_chord(s);
    EXPECT_NEAR(chord.leaf_length, 2 * R * std::sin(a / R), 1e-12);
    EXPECT_GT(r.leaf_length - chord.leaf_length, 0.016);  // 2a - 2R sin(a/R) = 0.0165 m
  }
}
