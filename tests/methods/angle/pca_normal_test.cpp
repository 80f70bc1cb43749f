// angle.pca_normal (mvs-ornamentals II-G-2, Fig. 8f): exact cases on flat
// and symmetrically bent ellipses, and the zenith taken from the sample
// frame. Degenerate input and the seeded sweeps over analytic leaves run
// beside lw.pca_box's (tests/methods/lw/pca_box_test.cpp), on the same
// leaves.
#include <gtest/gtest.h>

#include <cmath>

#include "methods/angle/pca_normal.hpp"
#include "support/ring_leaves.hpp"

using namespace tb;
using tb::test::ellipse_rings;
using tb::test::tilt;

TEST(PcaNormal, FlatAndSymmetricallyBentLeavesGiveTheTilt) {
  for (double inc : {0.0, 10.0, 45.0, 80.0, 90.0}) {
    const auto flat = angle_pca_normal(ellipse_rings(0.06, 0.03, INFINITY, tilt(inc, 33), Vec3::Zero()), Vec3::UnitZ());
    EXPECT_NEAR(flat.leaf_inclination, inc, 1e-9);
    // Symmetric bend: the mean normal is the normal at the centre.
    const auto bent = angle_pca_normal(ellipse_rings(0.06, 0.03, 0.15, tilt(inc, 33), Vec3::Zero()), Vec3::UnitZ());
    EXPECT_NEAR(bent.leaf_inclination, inc, 1e-9);
  }
}

TEST(PcaNormal, ZenithComesFromTheSampleFrame) {
  // The same flat leaf lying in the x-z plane is vertical for a z-up frame and
  // horizontal for a y-up frame (Kinect camera frames have y up).
  const auto c = ellipse_rings(0.06, 0.03, INFINITY, tilt(90, 90), Vec3::Zero());
  EXPECT_NEAR(angle_pca_normal(c, Vec3::UnitZ()).leaf_inclination, 90.0, 1e-9);
  EXPECT_NEAR(angle_pca_normal(c, Vec3::UnitY()).leaf_inclination, 0.0, 1e-9);
}
