// The area of a triangle from its sides by Heron's formula (corn-kinect
// eq. 3), in its numerically stable form: what area.gpt_mesh sums over its
// mesh (corn-kinect eq. 4).
#pragma once

#include "core/geometry.hpp"

namespace tb {

// Area of the triangle with sides a, b, c by Heron's formula (corn-kinect
// eq. 3: sqrt(p (p - a)(p - b)(p - c)), p the half perimeter), evaluated in
// Kahan's ordering (sides sorted a >= b >= c, brackets kept): the same value
// without the cancellation that makes the plain form return 0 or NaN on
// slivers. Sides that violate the triangle inequality by rounding give 0.
[[nodiscard]] double heron_area(double a, double b, double c) noexcept;

// heron_area of the triangle (p, q, r).
[[nodiscard]] double heron_area(const Vec3& p, const Vec3& q, const Vec3& r) noexcept;

}  // namespace tb
