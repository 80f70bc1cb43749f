// heron_area (methods/common/heron_area.hpp): Heron's formula in Kahan's
// ordering, exact where the plain form cancels.
#include <gtest/gtest.h>

#include <cmath>

#include "methods/common/heron_area.hpp"

using namespace tb;

TEST(HeronArea, IsStableOnSlivers) {
  EXPECT_DOUBLE_EQ(heron_area(3, 4, 5), 6.0);
  EXPECT_DOUBLE_EQ(heron_area(5, 3, 4), 6.0);
  // A needle with exactly representable sides 1, 1/2 + 2^-40, 1/2 (height
  // ~1e-6): the half-perimeter sum rounds in the plain form, not in
  // Kahan's. Reference in long double.
  const double b = 0.5 + std::ldexp(1.0, -40);
  const long double hp = (1.0L + b + 0.5L) / 2;
  const long double ref = std::sqrt(hp * (hp - 1.0L) * (hp - b) * (hp - 0.5L));
  EXPECT_NEAR(heron_area(1.0, b, 0.5), static_cast<double>(ref), 1e-12 * static_cast<double>(ref));
  // From points, the sides' own rounding (eps a^2 / h relative) is the limit.
  EXPECT_NEAR(heron_area(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1e-3, 0)), 0.5e-3, 1e-10 * 0.5e-3);
  EXPECT_EQ(heron_area(1, 1, 2.0000001), 0.0);  // violates the triangle inequality
  const Vec3 p(0.1, 0.2, 0.3), q(0.4, -0.1, 0.2), r(-0.2, 0.3, 0.5);
  EXPECT_NEAR(heron_area(p, q, r), 0.5 * (q - p).cross(r - p).norm(), 1e-15);
}
