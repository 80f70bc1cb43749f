// area.facet_delaunay: leaf area by facet over-segmentation, a rotation of
// each facet onto the XOY plane and a 2-D Delaunay triangulation per facet
// with long-sided triangles dropped: the proposed method of mvs-ornamentals
// II-G-1 a-d (eq. 2-4, Fig. 7, parameters III-D-3, Fig. 16-18, Table I).
//
// a) Facet over-segmentation (II-G-1a, after its ref. [51], Li et al.'s
//    facet over-segmentation, which our seeds do not include):
//    - features: "iterative principal component analysis" of each point's K
//      nearest neighbours gives its normal and smoothness. Ours: the PCA is
//      repeated pca_iterations times, each time without the neighbours
//      farther from the fitted plane than twice the RMS distance (a trimmed,
//      outlier-resistant plane); normal = least eigenvector, curvature =
//      lambda3 / (lambda1 + lambda2 + lambda3) (the measure the paper uses in
//      II-F), smoothness its opposite.
//    - growth: points are taken in order of decreasing smoothness (ties: by
//      position along a Morton curve); an unassigned point becomes a seed and
//      its facet takes every unassigned point that satisfies the paper's
//      three conditions: (1) closer to the seed than r, (2) normal within
//      theta of the seed's, (3) closer than sigma1 to the seed's plane. The
//      paper's "distance between candidate points and seed points" is read
//      as the distance to the seed itself, so the candidates are the points
//      of the ball of radius r about it (ours: this is what makes "r the
//      minimum distance between the centres of adjacent facets", III-D-3,
//      true). Points no seed took become seeds in turn ("it will become a
//      new seed and participate in the calculation again"). Normals have no
//      sign (PCA): the angle is between lines, 0-90 deg.
//    - refinement: "local k-means clustering ... to refine the edges". Ours:
//      kmeans_iterations rounds of assigning every point to the nearest of
//      its own facet and its growth_neighbours nearest neighbours' facets,
//      distance^2 = (|x - c| / r)^2 + (angle(n, n_f) / theta)^2 +
//      (|(x - c) . n_f| / sigma1)^2 (c, n_f the facet's centroid and PCA
//      normal, recomputed each round); it stops early when nothing moves.
//      This makes facets compact, which matters because step c triangulates
//      a facet's convex hull.
// b) Projection (II-G-1b, eq. 2-4): the facet's mean normal p by PCA is
//    turned onto q = (0, 0, 1) by Rodrigues' rotation R = I + Omega sin t +
//    Omega^2 (1 - cos t), Omega the cross-product matrix of the unit axis
//    p x q / |p x q|; z is set to 0. Ours: p is taken with p . q >= 0 (a
//    PCA normal has no sign; the smaller rotation, same plane); p = +-q uses
//    the identity (or a half turn); points are rotated about the facet's
//    centroid (a translation does not change the area).
// c) Delaunay (II-G-1c): CGAL's 2-D Delaunay triangulation of each facet.
// d) Outlier triangles (II-G-1d): s_median = median of the side lengths of
//    all the facet's triangles (three per triangle); a triangle counts only
//    when all three sides are shorter than lambda x s_median.
// Leaf area = sum over facets of their kept triangles' areas. A facet of
// fewer than 3 points, or collinear once projected, adds nothing.
//
// Defaults: the paper's (III-D-3; r is its Maranta value). The paper sets
// r at least five average point spacings. One disagreement inside the
// paper: II-G-1's overview says each facet's area is "the projected 2-D
// area computed by GPT", its step c a 2-D Delaunay triangulation; we follow
// step c (also what Fig. 7 shows).
//
// What it measures: the sum of the facets' projected areas, each facet's
// shadow on its own mean plane. On a curved surface each facet's shadow is
// smaller than its surface by up to about theta^2 / 6 (2.7 % at 23 deg);
// the gaps between neighbouring facets' hulls (about one point spacing
// wide) are lost, more of them with more facets (the paper: accuracy falls
// above 250 facets); the hulls are inset from the margin by about half a
// spacing; lambda = 3 also drops interior triangles of a random sample whose
// Delaunay edges exceed 3 x the median (lambda 2: -27 %, 5: -2.1 %, 10:
// -1.5 %). So it always reads low. Measured on the 14 x 7 cm ellipse
// (tests/methods/area/leaf_exact_sweep_test.cpp, facet_delaunay_test.cpp
// and leaf_noise_density_sweep_test.cpp; 2-4 facets at r = 0.067 m):
// flat -4.7 % at 4000 points, -2.8 % at 20 000, -1.9 % at 50 000; bent R =
// 0.12 m -6.2, -3.8, -2.7 %; 0.5 mm noise within 1 % of the clean values
// (it projects away); a spherical cap (h / R = 0.2, 7 facets) -6.1 %,
// between its shadow (-10 %) and its area. r = 0.01 m (61 facets) -10.4 %,
// 0.027 m (11 facets) -5.1 %. A leaf scanned from both sides: the two
// layers (0.3 mm apart) lie within sigma1 of each other with parallel
// normals, so a facet's ball takes both and projects them onto one plane;
// the two layers' points interleave and the area is counted once
// (TwoLayerLeafIsCountedOnce: -2.6 % flat, -3.7 % bent). Layers farther
// apart than sigma1 (25 mm), or with normals more than theta apart, would
// be counted twice.
//
// Preconditions: at least 3 points, not all coincident, not collinear.
// Deterministic (parallel steps are per point or per facet, summed in
// order). Cost: K nearest neighbours of every point (O(n K) after the k-d
// tree) dominates, then the growth, the k-means and the per-facet Delaunay
// (O(m log m) per facet of m points); the paper reports 11.4 s per leaf.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/sample.hpp"
#include "methods/method.hpp"

namespace tb {

struct FacetDelaunayOptions {
  int neighbours = 150;            // K
  double facet_radius = 0.067;     // r, m
  double normal_angle_deg = 23.0;  // theta
  double plane_distance = 0.025;   // sigma1, m
  double lambda = 3.0;             // lambda
  int pca_iterations = 3;
  int kmeans_iterations = 5;
  int growth_neighbours = 10;
  [[nodiscard]] static const OptionTable<FacetDelaunayOptions>& table();
};

struct FacetInfo {
  std::size_t points = 0;
  double area = 0.0;                // m², kept triangles
  std::size_t triangles = 0;        // of the Delaunay triangulation
  std::size_t dropped = 0;          // triangles with a side >= lambda x s_median
  double median_side = 0.0;         // m, s_median
  Vec3 centroid = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();      // PCA normal, z-up sign where possible
};

struct FacetDelaunayResult {
  double leaf_area = 0.0;                  // m², sum of the facets' kept triangle areas
  std::vector<FacetInfo> facets;           // every facet, in seed order
  std::vector<std::uint32_t> facet_of_point;  // per input point, index into facets
  std::size_t triangles = 0, dropped = 0;  // totals over facets
  int kmeans_rounds = 0;                   // rounds run (fewer than asked when nothing moved)
};

// Throws tb::Error on options out of range and on the preconditions above
// (naming area.facet_delaunay).
[[nodiscard]] FacetDelaunayResult area_facet_delaunay(const PointCloud& leaf, const FacetDelaunayOptions& options = {});

// Rodrigues' rotation (mvs-ornamentals eq. 2-4) that turns the unit vector
// p onto the unit vector q.
[[nodiscard]] Eigen::Matrix3d rodrigues_rotation(const Vec3& p, const Vec3& q);

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method area_facet_delaunay_method();

}  // namespace tb
