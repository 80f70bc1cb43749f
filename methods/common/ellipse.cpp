#include "methods/common/ellipse.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tb {

double Ellipse2::area() const noexcept { return std::numbers::pi * 0.25 * major * minor; }

bool Ellipse2::contains(const Eigen::Vector2d& p) const noexcept {
  const Eigen::Vector2d d = p - centre;
  const double c = std::cos(angle), s = std::sin(angle);
  const double u = c * d.x() + s * d.y(), v = -s * d.x() + c * d.y();
  const double a = 0.5 * major, b = 0.5 * minor;
  if (!(a > 0.0) || !(b > 0.0)) return false;
  return (u * u) / (a * a) + (v * v) / (b * b) <= 1.0;
}

std::vector<Eigen::Vector2d> Ellipse2::boundary(int count) const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(static_cast<std::size_t>(std::max(count, 0)));
  const double c = std::cos(angle), s = std::sin(angle);
  for (int k = 0; k < count; ++k) {
    const double t = 2.0 * std::numbers::pi * k / count;
    const double u = 0.5 * major * std::cos(t), v = 0.5 * minor * std::sin(t);
    out.emplace_back(centre.x() + c * u - s * v, centre.y() + s * u + c * v);
  }
  return out;
}

namespace {
// Axis-aligned bounding box of an ellipse.
void ellipse_box(const Ellipse2& e, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  const double a = 0.5 * e.major, b = 0.5 * e.minor, c = std::cos(e.angle), s = std::sin(e.angle);
  const Eigen::Vector2d half(std::sqrt(a * a * c * c + b * b * s * s), std::sqrt(a * a * s * s + b * b * c * c));
  lo = e.centre - half;
  hi = e.centre + half;
}
}  // namespace

double ellipse_intersection_area(const Ellipse2& a, const Ellipse2& b, int grid) {
  Eigen::Vector2d alo, ahi, blo, bhi;
  ellipse_box(a, alo, ahi);
  ellipse_box(b, blo, bhi);
  const Eigen::Vector2d lo = alo.cwiseMax(blo), hi = ahi.cwiseMin(bhi);
  if (!(lo.x() < hi.x()) || !(lo.y() < hi.y())) return 0.0;
  if (!(a.major > 0.0 && a.minor > 0.0 && b.major > 0.0 && b.minor > 0.0)) return 0.0;
  // Each ellipse as the quadratic form q(p) = (p - c)^T M (p - c) <= 1.
  const auto form = [](const Ellipse2& e) {
    const double c = std::cos(e.angle), s = std::sin(e.angle);
    const double ia = 4.0 / (e.major * e.major), ib = 4.0 / (e.minor * e.minor);
    return Eigen::Vector3d(ia * c * c + ib * s * s, (ia - ib) * c * s, ia * s * s + ib * c * c);
  };
  const Eigen::Vector3d ma = form(a), mb = form(b);
  const double dx = (hi.x() - lo.x()) / grid, dy = (hi.y() - lo.y()) / grid;
  std::size_t inside = 0;
  for (int i = 0; i < grid; ++i) {
    const double x = lo.x() + (i + 0.5) * dx, ua = x - a.centre.x(), ub = x - b.centre.x();
    for (int j = 0; j < grid; ++j) {
      const double y = lo.y() + (j + 0.5) * dy, va = y - a.centre.y(), vb = y - b.centre.y();
      inside += (ma[0] * ua * ua + 2 * ma[1] * ua * va + ma[2] * va * va <= 1.0) &&
                (mb[0] * ub * ub + 2 * mb[1] * ub * vb + mb[2] * vb * vb <= 1.0);
    }
  }
  return static_cast<double>(inside) * dx * dy;
}

}  // namespace tb
