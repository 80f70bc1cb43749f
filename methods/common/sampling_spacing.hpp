// The sampling spacing of a surface sample: the scale from which the leaf
// area methods (area.gpt_mesh, area.projection_2d, area.facet_delaunay,
// perimeter.boundary_edges) derive their neighbourhoods and outlines when
// the paper gives no absolute value. No PCL or CGAL here.
#pragma once

#include <cstddef>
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

}  // namespace tb
