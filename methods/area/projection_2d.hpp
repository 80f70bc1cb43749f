// area.projection_2d: leaf area as the area of the leaf's 2-D outline after
// projecting it onto the plane perpendicular to its mean normal: the
// comparison method of mvs-ornamentals II-G-1 (its ref. [14], Koma et al.:
// "project the leaf boundary onto a 2-D plane perpendicular to the average
// leaf normal, and then calculate the leaf area as the area of 2-D leaf
// shape"; Table I, rows [14]).
//
// Steps: the PCA frame of the leaf points (methods/common/pca.hpp; its third
// axis is the mean normal, as in mvs-ornamentals II-G-2); every point's
// coordinates along the first two axes; the outline is the regularized 2-D
// alpha shape of those points: the union of their Delaunay triangles (CGAL,
// Delaunay_triangulation_2) whose circumradius is at most the alpha radius,
// the classification CGAL::Alpha_shape_2 makes in REGULARIZED mode, made
// directly (Alpha_shape_2 also builds the alpha spectrum of every simplex in
// ordered maps, which this method does not need); its area by Green's
// theorem over the outline's oriented edges, 1/2 sum (x_a y_b - x_b y_a),
// summed in exact rational arithmetic (CGAL::Exact_rational), holes
// included with their sign.
//
// Outline (ours; the paper names none): an alpha shape follows a concave
// margin (a cordate notch, lobes) where a convex hull would bridge it. The
// alpha radius is alpha_spacings x the sampling spacing of the projected
// points (methods/common/sampling_spacing.hpp) unless given in metres.
// Default 3 spacings: a uniformly random sample of n points has empty discs
// of radius about sqrt(ln n / pi) spacings (1.6 at n = 4000, 2.1 at 10^6)
// that a smaller radius would cut out as holes; larger radii fill the
// margin's concavities. The sweep (tests/methods/area/projection_2d_test.cpp,
// AreaAlphaSweep, 20 000 points) shows the area -42 % at 1 spacing, -4.7 %
// at 1.5, -1.6 % at 2, then flat within 0.4 % from 2.5 to 6.
//
// What it measures: the area of the leaf's shadow on its mean plane, which
// is the one-sided leaf area only for a flat leaf. On any curved leaf the
// projection is smaller than the surface (mvs-ornamentals II-G-1: "the
// projection of a curved surface must be smaller than the area of the
// surface itself"): an ellipse bent developably (area kept) onto radius R
// casts 2 pi a b J1(k) / k, k = a / R: the 14 x 7 cm leaf at R = 0.1 m reads
// -7.1 % (its shadow -6.0 %, plus the outline's inset); a spherical cap of
// area 2 pi R h projects to pi (2 R h - h^2) (-10 % at h / R = 0.2, read
// -10.8 %). The outline runs through the outermost points, inside the
// margin by less than half a spacing: -2.1 % at 4000 points, -1.2 % at
// 20 000, -0.7 % at 50 000 on the flat leaf (tests/methods/area/
// leaf_exact_sweep_test.cpp and leaf_noise_density_sweep_test.cpp). Noise
// along the normal does not change the projection (within 0.3 %), and a
// leaf scanned from both sides (two layers of points) has the same shadow
// as one layer: one-sided, immune to the double-surface error
// (TwoLayerLeafIsCountedOnce, -1.1 %).
//
// Preconditions: at least 9 points (the spacing estimate) unless
// alpha_radius is given, not all coincident, not collinear. Deterministic.
// O(n log n) (Delaunay).
#pragma once

#include <cstddef>

#include "core/sample.hpp"
#include "methods/method.hpp"

namespace tb {

struct Projection2dOptions {
  double alpha_radius = 0.0;  // m; 0 = alpha_spacings x spacing
  double alpha_spacings = 3.0;
  [[nodiscard]] static const OptionTable<Projection2dOptions>& table();
};

struct Projection2dResult {
  double leaf_area = 0.0;          // m², area enclosed by the alpha-shape outline (exact sum)
  double outline_perimeter = 0.0;  // m, length of the outline's edges (holes included)
  double triangle_area = 0.0;      // m², the same area as a floating-point sum of the interior triangles (a check)
  double alpha_radius = 0.0;       // m, used
  double spacing = 0.0;            // m, of the projected points (0 when alpha_radius was given)
  std::size_t outline_edges = 0;
  Vec3 normal = Vec3::UnitZ();     // the mean (PCA) normal projected along
};

// Throws tb::Error on options out of range, on the preconditions above
// (naming area.projection_2d) and when the alpha shape encloses no triangle.
[[nodiscard]] Projection2dResult area_projection_2d(const PointCloud& leaf, const Projection2dOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method area_projection_2d_method();

}  // namespace tb
