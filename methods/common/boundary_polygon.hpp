// The strip boundary polygon of corn-tof 2.4.2, Alg. 4 (t_x = 0.002 m, 3.4):
// the computation behind lw.boundary_polygon (half its perimeter, a
// strap-leaf length, and its area) and area.boundary_polygon (its area
// alone). Both methods take these options, declared once here.
//
// Alg. 4: the leaf is cut into strips of width t_x along its length,
// starting at the point of least length coordinate; each strip gives its
// points of least and greatest lateral coordinate; the polygon runs from the
// point of least length coordinate along the strip minima to the point of
// greatest length coordinate and back along the strip maxima; the length is
// half the sum of the distances between consecutive polygon points (3-D
// points: "DISTANCE", line 26), the area that of "the triangles in a
// tessellation of the boundary polygon" (2.4.2).
//
// Where the paper is silent or we depart from it (ours):
//   frame     Alg. 4 strips the scanner's x and takes extremes in z (its y is
//             vertical), in a frame it does not rotate per leaf. We use the
//             leaf's PCA frame: strips along u, extremes in v, so the result
//             does not depend on how the leaf lies.
//   closing   Alg. 4's loop (lines 25-27) stops one edge short of closing
//             the polygon; 2.4.2 says "half the boundary polygon's
//             perimeter", and we close it (the edge from the last strip
//             maximum back to the start, within the first strip).
//   empty     strips with no point are skipped (Alg. 4 would take the
//             minimum of an empty set).
//   sparse    a strip narrower than the point spacing holds few points, often
//             none near the margin, and its "extremes" lie inside the leaf:
//             the polygon then zigzags between margin and interior and its
//             perimeter explodes (3.3 m for a 0.7 m maize leaf with 4 mm
//             spacing at t_x = 2 mm). corn-tof's clouds were MLS-resampled
//             and dense; for sparser ones the strip width is raised to
//             min_strip_spacings median nearest-neighbour spacings when that
//             is wider than t_x, so that a strip's extreme falls within about
//             half a spacing of the margin (shortfall ~ s^2 / t for mean
//             spacing s, and the median spacing is about s / 2); 0 keeps t_x
//             always. Clouds of 1 point per mm^2 and denser keep t_x = 2 mm
//             at 4 spacings.
//   tessellation  the strip quads (min_i, min_i+1, max_i+1, max_i) and the
//             two end triangles; each quad's area is the norm of its vector
//             area, 1/2 |d1 x d2| over its diagonals, which on a flat leaf
//             makes the total exactly the polygon's area.
//
// Preconditions: at least 3 points, not all coincident, not collinear.
// Complexity O(n + strips).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "methods/options.hpp"

namespace tb {

struct BoundaryPolygonOptions {
  double strip_width = 0.002;       // m, t_x (corn-tof 3.4)
  double min_strip_spacings = 4.0;  // strips at least this many median spacings wide; 0 = t_x always
  [[nodiscard]] static const OptionTable<BoundaryPolygonOptions>& table();
};

struct BoundaryPolygonResult {
  double leaf_length = 0.0;     // m, half the closed polygon's 3-D perimeter
  double leaf_area = 0.0;       // m², area of the strip tessellation of the polygon
  double perimeter = 0.0;       // m, the closed polygon's 3-D perimeter
  double strip_width = 0.0;     // m, the strip width used: t_x, or wider on a sparse cloud (see above)
  std::size_t strips = 0;       // strips holding at least one point
  std::vector<Vec3> polygon;    // closed implicitly: start, strip minima, end, strip maxima reversed
  // The strips were widened beyond t_x (a sparse cloud).
  [[nodiscard]] bool widened(const BoundaryPolygonOptions& options) const { return strip_width > options.strip_width; }
};

// Precondition: `options` within their table's ranges (the methods check
// them first). Throws tb::Error naming `method` on a degenerate leaf or
// more than 1e7 strips (a misconfiguration, not a measurement).
[[nodiscard]] BoundaryPolygonResult boundary_polygon(std::span<const Vec3> points,
                                                     const BoundaryPolygonOptions& options,
                                                     const std::string& method);

}  // namespace tb
