// A straight line in space (a stem axis, a stalk direction), the PCA line
// of a point set and the angle between two lines.
#pragma once

#include <span>
#include <string>

#include "core/geometry.hpp"

namespace tb {

// A point and a unit direction (pointing up: direction.z >= 0).
struct Line3 {
  Vec3 point = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();
  [[nodiscard]] double distance(const Vec3& p) const noexcept;
  [[nodiscard]] double along(const Vec3& p) const noexcept { return (p - point).dot(direction); }
};

// The PCA line of `points` (first principal axis through the centroid),
// oriented so that direction . up >= 0. Throws tb::Error naming `method`
// with fewer than 3 points or when all coincide.
[[nodiscard]] Line3 pca_line(std::span<const Vec3> points, const Vec3& up, const std::string& method);

// Index of the point nearest the line (the first of equals); 0 when
// `points` is empty.
[[nodiscard]] std::size_t nearest_to_line(std::span<const Vec3> points, const Line3& line);

// Angle between two lines, degrees, 0-90.
[[nodiscard]] double line_angle_deg(const Vec3& a, const Vec3& b);

}  // namespace tb
