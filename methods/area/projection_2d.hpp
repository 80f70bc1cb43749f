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
// directly (Alpha_shape_2's alpha-spectrum maps cost 10x more at 100k
// points, 20x at 1M); its area by Green's theorem over the outline's
// oriented edges, 1/2 sum (x_a y_b - x_b y_a), summed in exact rational
// arithmetic (CGAL::Exact_rational), holes included with their sign.
//
// Outline (ours; the paper names none): an alpha shape follows a concave
// margin (a cordate notch, lobes) where a convex hull would bridge it. The
// alpha radius is alpha_spacings x the sampling spacing of the projected
// points (area_support.hpp) unless given in metres. Default 3 spacings: a
// uniformly random sample of n points has empty discs of radius about
// sqrt(ln n / pi) spacings (1.6 at n = 4000, 2.1 at 10^6) that a smaller
// radius would cut out as holes; larger radii fill the margin's concavities.
// The sweep (tests/methods/area_sweep_test.cpp, AreaAlphaSweep, 20 000
// points) shows the area -42 % at 1 spacing, -4.7 % at 1.5, -1.6 % at 2,
// then flat within 0.4 % from 2.5 to 6.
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
// 20 000, -0.7 % at 50 000 on the flat leaf (tests: area_exact_test.cpp,
// area_sweep_test.cpp). Noise along the normal does not change the
// projection (within 0.3 %), and a leaf scanned from both sides (two layers
// of points) has the same shadow as one layer: one-sided, immune to the
// double-surface error (TwoLayerLeafIsCountedOnce, -1.1 %).
//
// Preconditions: at least 9 points (the spacing estimate) unless
// alpha_radius is given, not all coincident, not collinear. Deterministic.
// O(n log n) (Delaunay). Cost: COST below.
// COST (tests/bench/area_leaf_bench.cpp, Release build at -O2; a 20 x 8 cm
// leaf bent on R = 0.2 m, 0.5 mm noise; 2 cores shared with other sessions
// at load 2-4, so wall times are good to about +-30 %; each beside its
// comparison from the same run):
//   area.projection_2d     10k 13.9 ms, 100k 155 ms, 1M 1.85 s (with
//                          CGAL::Alpha_shape_2 it was 37 ms, 1.18 s, 33 s)
//   CGAL convex hull area of the same projected points: 0.34 ms, 5.1 ms,
//   58 ms (30-45x cheaper, but it bridges every concavity of the margin);
//   one CGAL 2-D Delaunay of them is 5.8 ms, 73 ms, 1.45 s of the cost, the
//   rest the spacing estimate and the projection.
#pragma once

#include <cstddef>

#include "core/sample.hpp"
#include "methods/method.hpp"

namespace tb {

struct Projection2dOptions {
  double alpha_radius = 0.0;    // m, radius of the alpha disc; 0 = alpha_spacings x spacing; [0, 10]
  double alpha_spacings = 3.0;  // alpha radius in sampling spacings when alpha_radius = 0; [0.5, 1000] (ours, sweep)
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

// Throws tb::Error naming area.projection_2d on the preconditions above, on
// options out of range, and when the alpha shape encloses no triangle.
[[nodiscard]] Projection2dResult area_projection_2d(const PointCloud& leaf, const Projection2dOptions& options = {});

void register_area_projection_2d(MethodCatalogue& registry);

}  // namespace tb
