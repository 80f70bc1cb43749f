#include "methods/common/line.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "methods/common/pca.hpp"

namespace tb {

double Line3::distance(const Vec3& p) const noexcept {
  const Vec3 d = p - point;
  return (d - d.dot(direction) * direction).norm();
}

Line3 pca_line(std::span<const Vec3> points, const Vec3& up, const std::string& method) {
  const PcaFrame f = pca_frame(points, method, false);
  Line3 l;
  l.point = f.centroid;
  l.direction = f.axis(0).normalized();
  if (l.direction.dot(up) < 0.0) l.direction = -l.direction;
  return l;
}

std::size_t nearest_to_line(std::span<const Vec3> points, const Line3& line) {
  if (points.empty()) return 0;
  std::size_t best = 0;
  double nearest = line.distance(points[0]);
  for (std::size_t i = 1; i < points.size(); ++i)
    if (const double d = line.distance(points[i]); d < nearest) nearest = d, best = i;
  return best;
}

double line_angle_deg(const Vec3& a, const Vec3& b) {
  const double c = std::abs(a.normalized().dot(b.normalized()));
  return std::acos(std::min(1.0, c)) * 180.0 / std::numbers::pi;
}

}  // namespace tb
