// Lines in space: distance and position along, the PCA line, the nearest
// point, the angle between two lines.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "methods/common/line.hpp"
#include "support/errors.hpp"

using namespace tb;
using tb::test::message_of;

TEST(Line, DistanceAlongAndPcaLine) {
  const Line3 z{Vec3(1, 0, 0), Vec3::UnitZ()};
  EXPECT_DOUBLE_EQ(z.distance(Vec3(1, 2, 5)), 2.0);
  EXPECT_DOUBLE_EQ(z.along(Vec3(1, 2, 5)), 5.0);
  const std::vector<Vec3> pts{{0, 0, 0.3}, {0, 0, 0.2}, {0, 0, 0.1}, {0, 0, 0.0}};
  const Line3 l = pca_line(pts, Vec3::UnitZ(), "test");
  EXPECT_NEAR(l.direction.z(), 1.0, 1e-12);  // oriented up
  EXPECT_NEAR(l.point.z(), 0.15, 1e-12);
  EXPECT_NEAR(pca_line(pts, -Vec3::UnitZ(), "test").direction.z(), -1.0, 1e-12);
  EXPECT_NE(message_of([] { (void)pca_line(std::vector<Vec3>(2, Vec3::Zero()), Vec3::UnitZ(), "lw.x"); }).rfind("lw.x", 0),
            std::string::npos);
}

TEST(Line, NearestPointAndAngle) {
  const Line3 z{Vec3::Zero(), Vec3::UnitZ()};
  const std::vector<Vec3> pts{{0.03, 0, 0.1}, {0.01, 0, 0.2}, {0, 0.01, 0.3}, {0.02, 0, 0.1}};
  EXPECT_EQ(nearest_to_line(pts, z), 1u);  // (0, 0.01) is as near: the first wins
  EXPECT_EQ(nearest_to_line({}, z), 0u);
  EXPECT_NEAR(line_angle_deg(Vec3(1, 0, 1), Vec3(0, 0, -1)), 45.0, 1e-12);
  EXPECT_NEAR(line_angle_deg(Vec3(1, 0, 0), Vec3(0, 0, 2)), 90.0, 1e-12);
}
