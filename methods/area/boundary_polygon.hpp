// area.boundary_polygon: leaf area as the area of the strip boundary polygon
// of corn-tof 2.4.2, Alg. 4 ("the leaf area was calculated as the sum of the
// areas of the triangles in a tessellation of the boundary polygon"), t_x =
// 0.002 m (3.4). The polygon, its tessellation and its options are shared
// with lw.boundary_polygon (methods/common/boundary_polygon.hpp, which
// documents every step and choice: the leaf's PCA frame instead of the
// scanner's axes, strips widened to min_strip_spacings median spacings on
// sparse clouds, the quad tessellation); this method is that computation
// reported as leaf_area alone, under its own id, so that the area family can
// be run and scored without the strap-leaf length that lw.boundary_polygon
// also reports.
//
// What it measures: the area inside the polygon through each strip's two
// lateral extremes, tessellated in 3-D by one quad per pair of strips.
// Measured on the 14 x 7 cm ellipse (tests/methods/area_exact_test.cpp,
// area_sweep_test.cpp):
//  - Flat leaf: the polygon is inscribed in the margin, short of it by the
//    gap between a strip's extreme point and the margin (about 1 / (rho t),
//    rho the point density), by the chords at the tips and, where the cloud
//    is sparse, by strips widened to 4 median spacings: -3.2 % at 4000
//    points, -1.3 % at 20 000, -0.8 % at 50 000. On a rectangle Alg. 4's
//    single start and end points cut the corners of the end strips.
//  - Bent along its length (the strips cross the bend): the quads follow
//    the surface, area kept (R = 0.1 and 0.12 m: -1.3 %, as flat).
//  - Curved across its width, or in both directions (a cupped leaf, a
//    spherical cap): each quad is flat from one margin point to the other,
//    the chord under the dome, so the area falls to the projected area: a
//    spherical cap of area 2 pi R h gives pi (2 R h - h^2) (-0.6 % of that
//    shadow, -10.5 % of the area at h / R = 0.2).
//  - Noise along the normal tilts the quads: their corners move along the
//    normal independently, ~0.7 mm between strips 2 mm apart at 0.5 mm
//    noise, and each quad's area grows as 1 / cos of the tilt: +2.9 to
//    +3.9 % at 0.5 mm noise with 20 000 or more points (a finding; the
//    paper maps each leaf to its MLS surface first, corn-tof 2.3.4 and
//    2.4.2; neither lw.boundary_polygon nor this method smooths).
//  - A leaf scanned from both sides (two layers 0.3 mm apart) has the same
//    lateral extremes as one layer: the area is counted once, one-sided as
//    the trait wants (TwoLayerLeafIsCountedOnce: -0.9 %).
//  - Holes and concave margins are bridged: the polygon is monotone along
//    the leaf's length.
//
// Preconditions: at least 3 points, not all coincident, not collinear.
// Deterministic. Two O(n) passes plus the strip spacing estimate, as
// lw.boundary_polygon.
#pragma once

#include "core/sample.hpp"
#include "methods/common/boundary_polygon.hpp"
#include "methods/method.hpp"

namespace tb {

// The polygon's leaf_area is the measurement; the rest says how it was made.
[[nodiscard]] BoundaryPolygonResult area_boundary_polygon(const PointCloud& leaf,
                                                          const BoundaryPolygonOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method area_boundary_polygon_method();

}  // namespace tb
