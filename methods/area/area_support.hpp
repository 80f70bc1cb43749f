// Small pieces the leaf-area methods share (methods/area/*): the sampling
// spacing of a cloud, from which the methods scale their neighbourhoods and
// outlines when the paper gives no absolute value, and the triangle area by
// Heron's formula (corn-kinect eq. 3), in its numerically stable form.
// No PCL or CGAL here: this header is included by every area method.
#pragma once

#include <span>
#include <string>

#include "core/geometry.hpp"

namespace tb {

// Characteristic point spacing s = 1 / sqrt(rho) of a surface sample, m:
// rho is the median over (up to `probes`, evenly strided) points of the local
// density k / (pi r_k^2), r_k the distance to the k-th nearest neighbour
// (k = 8), i.e. the density of a locally flat sample. A square grid of pitch
// h gives s ~ h; a uniform random sample of n points on area A gives
// s ~ sqrt(A / n) (its mean nearest-neighbour distance is s / 2). Ours: the
// papers give their parameters in metres for their own clouds; methods that
// must adapt to a cloud's density scale them by s. The median ignores the
// sparser margin and stray points. Throws tb::Error naming `method` with
// fewer than 9 points or when every probe's neighbours coincide with it.
// O(n log n) (one k-d tree), plus `probes` queries.
[[nodiscard]] double sampling_spacing(std::span<const Vec3> points, const std::string& method,
                                      std::size_t probes = 4096);

// Area of the triangle with sides a, b, c by Heron's formula (corn-kinect
// eq. 3: sqrt(p (p - a)(p - b)(p - c)), p the half perimeter), evaluated in
// Kahan's ordering (sides sorted a >= b >= c, brackets kept): the same value
// without the cancellation that makes the plain form return 0 or NaN on
// slivers. Sides that violate the triangle inequality by rounding give 0.
[[nodiscard]] double heron_area(double a, double b, double c) noexcept;

// heron_area of the triangle (p, q, r).
[[nodiscard]] double heron_area(const Vec3& p, const Vec3& q, const Vec3& r) noexcept;

}  // namespace tb
