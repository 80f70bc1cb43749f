// volume.alpha_shape: the volume of the 3-D alpha shape of a plant's points
// (CGAL Alpha_shape_3, regularized: the Delaunay tetrahedra whose
// circumscribing ball is no larger than alpha, without the dangling
// lower-dimensional parts; volume = the sum of those tetrahedra). Not in
// the five papers: a common "concave hull" baseline between the points
// themselves (alpha -> 0: no volume) and the convex hull (alpha -> infinity).
//
// Trait: volume_envelope: the space the canopy encloses, down to gaps of
// about alpha. Measured (tests/methods/volume/alpha_shape_test.cpp): on a
// day-71 lettuce's samples it rises from a shell (0.3 % of the envelope at
// 2 mm) through 40 % at the default 2 cm (the gaps between neighbouring
// leaves filled, the rosette's bowl and the air around it not) and 79 % at
// 5 cm to the hull (99.9 % of it at 2 m: flat slivers on the hull's
// boundary have circumradii beyond any alpha short of 100 m). A
// single-sided leaf has no inside: noise-free it encloses nothing, with
// noise of sd sigma it encloses the slab the noise spans (4.3 sigma at
// 0.5 mm, alpha 2 cm): a noise measure, not a leaf volume. On a cubic
// lattice it is exact on either side of the cells' circumradius (0, then
// the cube); on volume samples of a ball and a cylinder it grows
// monotonically with alpha and holds 96-98 % of the hull at three sample
// spacings.
//
// alpha is given as a radius (m); CGAL's alpha is its square. alpha = 0
// asks CGAL for its "optimal" alpha: the smallest for which every point is
// on the boundary or inside and the shape is one solid component
// (find_optimal_alpha(1)); on a ball's volume samples that is 1.3 sample
// spacings and still porous (92.5 % of the hull).
//
// Cost: CGAL's Delaunay triangulation and the alpha values of every
// simplex (tests/bench/plant_area_bench.cpp compares it with PCL's
// ConcaveHull, qhull, which gives the boundary only).
//
// Preconditions: at least 4 points, not coplanar.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "methods/common/plant_point_selection.hpp"
#include "methods/method.hpp"

namespace tb {

struct AlphaShapeOptions : PlantPointOptions {
  double alpha = 0.02;  // m, a radius; 0 = CGAL's optimal alpha
  [[nodiscard]] static const OptionTable<AlphaShapeOptions>& table();
};

struct AlphaShapeResult {
  double volume = 0.0;            // m³, sum of the interior tetrahedra
  double alpha = 0.0;             // m, the radius used (the optimal one when asked for 0)
  std::size_t solid_components = 0;
  std::size_t interior_cells = 0;
};

// Throws tb::Error on alpha out of range, fewer than 4 points, a
// non-finite point or coplanar points. Measures `points` as given
// (blades_only is the catalogue entry's choice of points from a labelled
// cloud).
[[nodiscard]] AlphaShapeResult volume_alpha_shape(std::span<const Vec3> points, const AlphaShapeOptions& options = {});

// The volume at each of `alphas` (radii, m, > 0) from one triangulation: for sweeps.
[[nodiscard]] std::vector<double> alpha_shape_volumes(std::span<const Vec3> points, const std::vector<double>& alphas);

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method volume_alpha_shape_method();

}  // namespace tb
