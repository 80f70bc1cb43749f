// Heron's formula in Kahan's stable ordering (see heron_area.hpp).
#include "methods/common/heron_area.hpp"

#include <cmath>
#include <utility>

namespace tb {

double heron_area(double a, double b, double c) noexcept {
  // Kahan, "Miscalculating area and angles of a needle-like triangle" (2014).
  if (a < b) std::swap(a, b);
  if (a < c) std::swap(a, c);
  if (b < c) std::swap(b, c);
  const double q = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return q > 0.0 ? 0.25 * std::sqrt(q) : 0.0;
}

double heron_area(const Vec3& p, const Vec3& q, const Vec3& r) noexcept {
  return heron_area((q - p).norm(), (r - q).norm(), (p - r).norm());
}

}  // namespace tb
