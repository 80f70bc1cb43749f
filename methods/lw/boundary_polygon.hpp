// lw.boundary_polygon: leaf length as half the perimeter of a strip boundary
// polygon, leaf area as the polygon's area (corn-tof 2.4.2, Alg. 4; t_x =
// 0.002 m, 3.4). The polygon, its tessellation and where we depart from
// Alg. 4 (the leaf's PCA frame, the closing edge, strips widened on sparse
// clouds) are in methods/common/boundary_polygon.hpp, shared with
// area.boundary_polygon.
//
// What it measures: half the perimeter is the length of a strap leaf
// (maize), whose two long sides are each about the midrib long. On a broad
// leaf it is not: for an ellipse with semi-axes a, b half the perimeter is
// about pi (a + b) / 2, not 2a (1.31 x 2a at b = a / 2). The polygon area is
// the leaf area of a flat leaf, and follows bending along u (strips across
// the bend) but not across v. The polygon's perimeter also picks up the
// zigzag of the strip extremes falling short of the margin by about one
// point spacing, so on a sparse cloud it grows.
//
// Preconditions: at least 3 points, not all coincident, not collinear.
// Complexity O(n + strips).
#pragma once

#include "core/sample.hpp"
#include "methods/common/boundary_polygon.hpp"
#include "methods/method.hpp"

namespace tb {

[[nodiscard]] BoundaryPolygonResult lw_boundary_polygon(const PointCloud& leaf,
                                                        const BoundaryPolygonOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method lw_boundary_polygon_method();

}  // namespace tb
