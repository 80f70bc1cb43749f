// Ellipse2 and the grid estimate of the area two ellipses share.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "methods/common/ellipse.hpp"

using namespace tb;

TEST(Ellipse, AreaContainsAndBoundary) {
  const Ellipse2 e{{0.1, -0.2}, 0.04, 0.02, 0.5};
  EXPECT_DOUBLE_EQ(e.area(), std::numbers::pi * 0.02 * 0.01);
  EXPECT_TRUE(e.contains({0.1, -0.2}));
  EXPECT_TRUE(e.contains(Eigen::Vector2d(0.1, -0.2) + 0.0199 * Eigen::Vector2d(std::cos(0.5), std::sin(0.5))));
  EXPECT_FALSE(e.contains(Eigen::Vector2d(0.1, -0.2) + 0.0101 * Eigen::Vector2d(std::cos(0.5), std::sin(0.5)).unitOrthogonal()));
  const auto b = e.boundary(36);
  ASSERT_EQ(b.size(), 36u);
  for (const auto& p : b) {
    const Eigen::Vector2d d = Eigen::Rotation2Dd(-0.5) * (p - e.centre);
    EXPECT_NEAR(d.x() * d.x() / (0.02 * 0.02) + d.y() * d.y() / (0.01 * 0.01), 1.0, 1e-12);
  }
  EXPECT_FALSE((Ellipse2{{0, 0}, 0.0, 0.0, 0.0}).contains({0, 0}));  // degenerate: nothing inside
}

TEST(Ellipse, IntersectionArea) {
  const Ellipse2 a{{0, 0}, 0.04, 0.02, 0.3};
  // Itself: its own area, within the grid's ~1 / grid.
  EXPECT_NEAR(ellipse_intersection_area(a, a, 200), a.area(), 0.02 * a.area());
  // A circle inside another: the smaller one's area.
  const Ellipse2 big{{0, 0}, 0.1, 0.1, 0.0}, small{{0.01, 0}, 0.02, 0.02, 0.0};
  EXPECT_NEAR(ellipse_intersection_area(big, small, 200), small.area(), 0.02 * small.area());
  // Apart: nothing.
  EXPECT_EQ(ellipse_intersection_area(a, Ellipse2{{1, 1}, 0.04, 0.02, 0.0}), 0.0);
}
