#include "methods/common/boundary_polygon.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "core/error.hpp"
#include "methods/common/pca.hpp"
#include "methods/common/slab_polyline.hpp"

namespace tb {

const OptionTable<BoundaryPolygonOptions>& BoundaryPolygonOptions::table() {
  using O = BoundaryPolygonOptions;
  static const auto t =
      OptionTable<O>()
          .option("strip_width", &O::strip_width, Range::closed(1e-5, 1.0), "m",
                  "t_x: width of the strips along the leaf's length", "corn-tof 2.4.2, Alg. 4; t_x = 0.002 m in 3.4")
          .option("min_strip_spacings", &O::min_strip_spacings, Range::closed(0.0, 100.0), "",
                  "strips at least this many median nearest-neighbour spacings wide (sparse clouds); 0 = t_x always",
                  "ours: corn-tof's clouds were MLS-resampled and dense; narrower strips zigzag into the leaf");
  return t;
}

namespace {
// More strips than this is a misconfiguration (0.1 um strips on a 1 m leaf),
// not a measurement; refused rather than allocated.
constexpr double kMaxStrips = 1e7;
}  // namespace

BoundaryPolygonResult boundary_polygon(std::span<const Vec3> pts, const BoundaryPolygonOptions& options,
                                       const std::string& method) {
  const PcaFrame frame = pca_frame(pts, method);
  double strip_width = options.strip_width;
  if (options.min_strip_spacings > 0.0)
    strip_width = std::max(strip_width, options.min_strip_spacings * median_neighbour_spacing(pts, frame, method));
  const Vec3 u = frame.axis(0), v = frame.axis(1);
  const std::size_t n = pts.size();
  // Coordinates are recomputed in each pass rather than stored: two arrays
  // of n doubles cost more in fresh pages than the dot products.
  const auto along = [&](std::size_t i) { return (pts[i] - frame.centroid).dot(u); };
  const auto across = [&](std::size_t i) { return (pts[i] - frame.centroid).dot(v); };
  std::size_t first = 0, last = 0;  // Alg. 4 lines 1-2: MINIMUM-X, MAXIMUM-X
  double u_first = along(0), u_last = u_first;
  for (std::size_t i = 1; i < n; ++i) {
    const double a = along(i);
    if (a < u_first) u_first = a, first = i;
    if (a > u_last) u_last = a, last = i;
  }
  const double u0 = u_first, extent = u_last - u0;
  const double strip_count = std::floor(extent / strip_width) + 1.0;
  if (strip_count > kMaxStrips)
    fail(fmt::format("{}: strip_width {} m gives {:.3g} strips over the leaf's {:.4g} m (at most {:.0g})", method,
                     strip_width, strip_count, extent, kMaxStrips));
  const auto strips = static_cast<std::size_t>(strip_count);
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> lo(strips, kNone), hi(strips, kNone);
  std::vector<double> lo_v(strips), hi_v(strips);
  for (std::size_t i = 0; i < n; ++i) {
    // Strip i covers [u0 + t i, u0 + t (i + 1)) (Alg. 4 line 10); the last
    // point falls in the last strip.
    const auto s = std::min(strips - 1, static_cast<std::size_t>(std::max(0.0, along(i) - u0) / strip_width));
    const double b = across(i);
    if (lo[s] == kNone || b < lo_v[s]) lo[s] = i, lo_v[s] = b;  // line 14: MINIMUM-Z
    if (hi[s] == kNone || b > hi_v[s]) hi[s] = i, hi_v[s] = b;  // line 16: MAXIMUM-Z
  }
  std::vector<std::size_t> bottom, top;
  for (std::size_t s = 0; s < strips; ++s)
    if (lo[s] != kNone) bottom.push_back(lo[s]), top.push_back(hi[s]);

  BoundaryPolygonResult r;
  r.strip_width = strip_width;
  r.strips = bottom.size();
  // Start, strip minima in order, end, strip maxima back (Alg. 4 lines 4-23).
  r.polygon.push_back(pts[first]);
  for (auto i : bottom) r.polygon.push_back(pts[i]);
  r.polygon.push_back(pts[last]);
  for (auto it = top.rbegin(); it != top.rend(); ++it) r.polygon.push_back(pts[*it]);
  for (std::size_t i = 0; i < r.polygon.size(); ++i)
    r.perimeter += (r.polygon[(i + 1) % r.polygon.size()] - r.polygon[i]).norm();
  r.leaf_length = 0.5 * r.perimeter;

  const auto tri = [](const Vec3& a, const Vec3& b, const Vec3& c) { return 0.5 * (b - a).cross(c - a).norm(); };
  const auto P = [&](std::size_t i) -> const Vec3& { return pts[i]; };
  const std::size_t k = bottom.size();
  r.leaf_area = tri(pts[first], P(bottom.front()), P(top.front())) + tri(P(bottom.back()), pts[last], P(top.back()));
  for (std::size_t s = 0; s + 1 < k; ++s)
    r.leaf_area += 0.5 * (P(top[s + 1]) - P(bottom[s])).cross(P(top[s]) - P(bottom[s + 1])).norm();
  return r;
}

}  // namespace tb
