// Constructed leaves shared by seg.overlap_curvature's and
// seg.region_growing's tests: rectangles on a jittered grid with noise along
// their normal, and two leaves that touch.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/organ.hpp"
#include "core/random.hpp"
#include "core/sample.hpp"

namespace tb::test {

// A rectangle in the plane through `origin` spanned by unit u, v, sampled
// on a jittered grid of step h with Gaussian noise along u x v.
inline void rectangle(PointCloud& c, Rng& rng, const Vec3& origin, const Vec3& u, const Vec3& v, double lu,
                      double lv, double h, double noise, int label) {
  const Vec3 n = u.cross(v).normalized();
  for (int i = 0; i < static_cast<int>(lu / h); ++i)
    for (int j = 0; j < static_cast<int>(lv / h); ++j) {
      const double a = (i + 0.5 + rng.uniform(-0.3, 0.3)) * h, b = (j + 0.5 + rng.uniform(-0.3, 0.3)) * h;
      c.points.push_back(origin + a * u + b * v + noise * rng.normal() * n);
      c.labels.push_back(label);
    }
}

// Two leaves that touch: leaf 1 horizontal (0.12 x 0.06 m), leaf 2 (0.10 x
// 0.03 m) rising at `angle_deg` from a line across the middle of leaf 1,
// its lower edge resting on it (Fig. 5 (b1): leaves connecting with each
// other), 1.5 mm jittered grid, 0.1 mm noise.
inline PointCloud touching_leaves(std::uint64_t seed, double angle_deg = 40.0) {
  Rng rng(seed);
  PointCloud c;
  const double h = 0.0015, a = angle_deg * std::numbers::pi / 180.0;
  rectangle(c, rng, Vec3(0, 0, 0), Vec3::UnitX(), Vec3::UnitY(), 0.12, 0.06, h, 0.0001, organ::leaf(1));
  rectangle(c, rng, Vec3(0.07, 0.015, 0.0), Vec3(std::cos(a), 0, std::sin(a)), Vec3::UnitY(), 0.10, 0.03, h, 0.0001,
            organ::leaf(2));
  return c;
}

}  // namespace tb::test
