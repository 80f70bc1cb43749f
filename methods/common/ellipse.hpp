// A 2-D ellipse (centre, full axes, orientation) and the area two of them
// share: the cross-sections of corn-tof's slice-ellipse stem model (2.2)
// and corn-kinect's stalk ellipse.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace tb {

// An ellipse in a plane: centre, full axis lengths (major >= minor) and the
// direction of the major axis (radians from the first coordinate axis).
struct Ellipse2 {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // m
  double major = 0.0;  // m, full axis
  double minor = 0.0;  // m, full axis
  double angle = 0.0;  // rad, major axis from +x
  [[nodiscard]] double area() const noexcept;
  // Inside or on the boundary.
  [[nodiscard]] bool contains(const Eigen::Vector2d& p) const noexcept;
  // `count` points on the boundary, evenly spaced in the parameter.
  [[nodiscard]] std::vector<Eigen::Vector2d> boundary(int count) const;
};

// Area of the intersection of two ellipses, m², by the midpoint rule on a
// grid of `grid` x `grid` cells over the intersection of their bounding
// boxes (relative error ~ 1 / grid for smooth boundaries).
[[nodiscard]] double ellipse_intersection_area(const Ellipse2& a, const Ellipse2& b, int grid = 96);

}  // namespace tb
