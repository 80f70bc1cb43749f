// The triangular mesh of a plant's leaf surfaces, built as lettuce-kinect
// 2.4.2 builds it: the surface that area.mesh_total sums, area.projected_grid
// projects and volume.tetra_grid takes its vertices from.
//
// The paper's steps and what we implement for each ("ours" wherever the
// paper names a step but not how):
//   1. Down-sampling: "repeatedly merging neighborhood points until any two
//      points' distance is greater than or equal to PointSpacing". Ours: in
//      Morton order, a seed takes every unclaimed point within PointSpacing / 2
//      (their weighted centroid stands for them; a speed-up that joins no
//      points further apart than pairwise merging would), then rounds in which
//      each point merges with its nearest neighbour closer than PointSpacing
//      into their weighted centroid, until no two points are closer.
//      Measured consequence (tests/methods/area/mesh_total_test.cpp):
//      the margin's merged points are centroids lying inside the leaf, so
//      the mesh loses a strip of 0.54 PointSpacing (+-0.1) along every
//      margin: -4.2 % on a 5 cm disk, -13 % on narrow maize blades. Layers
//      of points closer than PointSpacing become one sheet. The Morton
//      order follows the axes, so the pose changes which points merge and
//      the area by up to +-0.5 %.
//   2. Triangles: "no point is in the minimum enclosing ball of each triangle
//      (similar to the Delaunay triangulation [41]) and all triangle edges
//      should be smaller than TriEdgeLength". Implemented literally: every
//      triangle of the down-sampled points with edges < TriEdgeLength whose
//      minimum enclosing ball holds no other point strictly inside. Exactly
//      that set is found as the union of two parts:
//        - non-obtuse triangles: the minimum enclosing ball is the ball of
//          the circumcircle, whose sphere passes through the three vertices;
//          empty, it makes the triangle a facet of the 3-D Delaunay
//          triangulation, so these are the Delaunay facets (CGAL) that pass
//          the test (with five or more cospherical points, only the
//          triangles of the one triangulation CGAL picks);
//        - obtuse triangles: the minimum enclosing ball is the diametral ball
//          of the longest edge ab, which holds the third vertex c; such a
//          triangle need not be a Delaunay facet, so each pair a, b closer
//          than TriEdgeLength is tested: when exactly one point c lies
//          strictly inside its diametral ball, abc qualifies.
//      This is the Gabriel-like reading of "minimum enclosing ball" (not an
//      alpha shape, whose facets use the smallest sphere *through* the three
//      vertices, nor ball pivoting, whose ball has a fixed radius). Its known
//      defects are the ones the paper's filters name: on four nearly
//      cocircular points both diagonal pairs pass ("redundant paired
//      triangles"), flat tetrahedra give overlapping triangles, a fin or an
//      edge shared by three triangles appears where surfaces touch.
//   3. Filters for abnormal triangles (the paper names them; criteria ours):
//        - nearly perpendicular to the surface: the angle between the
//          triangle's normal and the local surface normal (PCA of the
//          normal_neighbours nearest points) above perpendicular_deg;
//        - redundant paired triangles: all four faces of a tetrahedron kept;
//          the pair on the longer diagonal goes;
//        - overlapping triangles: two triangles on an edge folded onto each
//          other (dihedral opening below overlap_fold_deg) conflict; of the
//          conflict graph a greedy maximal independent set stays, best
//          first: Delaunay facets before other triangles, then the smaller
//          enclosing ball. (The first version removed every triangle with a
//          live partner, largest ball first; that cascades along chains of
//          conflicts and left holes: a flat disk came out 9.7 % low instead
//          of 4.4 %.)
//        - multi-connected: an edge with more than two triangles keeps the
//          pair that continues the surface most smoothly (largest opening);
//          a vertex whose triangles form several fans keeps the fan of
//          largest area;
//        - suspended (dangling): a triangle sharing no edge with another, or
//          one whose only neighbour it folds back from by more than 90°.
//   4. Small components: edge-connected components of total area below
//      min_component_area are removed.
//   5. Holes "with just three edges" get a triangle (max_hole_edges = 3;
//      0 switches it off).
//   6. Boundary smoothing: "moving each boundary point and its neighbors to
//      their weighted-average positions", range BoundarySmoothR. Ours: each
//      boundary vertex moves to the average of its boundary loop's vertices
//      within BoundarySmoothR along the loop, weights falling linearly to
//      0 at that arc distance; then each interior vertex next to the
//      boundary moves half-way to the average of its neighbours, so that the
//      triangles between follow. On a convex margin of radius rho this
//      pulls the edge in by R^2 / (12 rho) (measured within 10 %: 0.375 mm,
//      -1.5 % of the area, on a 5 cm disk; 0.625 mm, -2.5 %, on a 3 cm one):
//      the over-smoothing the paper's Figure 5d warns of at larger R. Small
//      holes (loops of 4-8 edges, left open) are boundaries too: smoothing
//      draws them together, which gives back a little area.
//
// Where it fails (measured, tests/methods/area/mesh_total_test.cpp): leaves
// lying within a few mm of each other (a lettuce head's inner leaves) put
// points inside each other's triangles' enclosing balls or merge into one sheet:
// -20 to -30 % on those leaves, -11.5 % on a day-71 lettuce; noise of 1 mm
// (sd) along the normal makes the merged cloud a slab the filters shred
// (-22 %), while <= 0.75 mm costs nothing; the paper denoises first (MIE,
// MLS, 2.4.1) and this function does not.
//
// Cost: O(n log n) in the input points for the down-sampling; everything
// after it depends on the down-sampled count m (~ one-sided area /
// (1.9 PointSpacing^2)), not on n: Delaunay O(m log m), the pair tests
// O(m k^2) with k ~ 25 points within TriEdgeLength
// (tests/bench/plant_area_bench.cpp times it).
//
// Thread safety: pure; concurrent calls are safe.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "methods/options.hpp"

namespace tb {

// The options of the mesh, shared by the three methods built on it
// (area.mesh_total, area.projected_grid, volume.tetra_grid; their options
// structs derive from this one and include its table).
struct PlantMeshOptions {
  double point_spacing = 0.002;           // PointSpacing
  double tri_edge_length = 0.008;         // TriEdgeLength
  double boundary_smooth_radius = 0.015;  // BoundarySmoothR
  double perpendicular_deg = 70.0;
  int normal_neighbours = 16;
  double overlap_fold_deg = 30.0;
  double min_component_area = 5e-5;
  int max_hole_edges = 3;
  [[nodiscard]] static const OptionTable<PlantMeshOptions>& table();
};

// What each step did, for a measurement's details and for tests.
struct PlantMeshStats {
  std::size_t input_points = 0;
  std::size_t merged_points = 0;          // after down-sampling
  std::size_t merge_rounds = 0;           // pairwise rounds after the greedy pass
  int delaunay_dimension = -1;
  std::size_t candidates_nonobtuse = 0;   // Delaunay facets passing the ball test
  std::size_t candidates_obtuse = 0;      // from the pair test
  std::size_t removed_perpendicular = 0;
  std::size_t removed_redundant_pairs = 0;  // triangles (two per tetrahedron)
  std::size_t removed_overlapping = 0;
  std::size_t removed_multi_edge = 0;
  std::size_t removed_multi_vertex = 0;
  std::size_t removed_suspended = 0;
  std::size_t removed_orientation = 0;    // left in a non-orientable spot
  std::size_t removed_small_components = 0;  // triangles
  std::size_t components = 0;             // kept
  std::size_t holes_filled = 0;
  std::size_t boundary_loops = 0;         // after filling
  std::size_t holes_four_to_eight = 0;    // loops of 4-8 edges left open (the paper fills only 3)
  std::size_t boundary_vertices = 0;
  double area_before_smoothing = 0.0;     // m²
  [[nodiscard]] std::string text() const;  // one line, for error messages
  // The counts of text() into a measurement's details, keys "mesh_<field>"
  // ("mesh_area_before_smoothing_m2").
  void add_details(std::map<std::string, double>& details) const;
};

struct PlantMesh {
  TriangleMesh mesh;  // consistently oriented per component; only used vertices
  PlantMeshStats stats;
};

// The mesh of steps 1-6. Throws tb::Error on options out of their table's
// ranges, and naming `method` when fewer than 3 points remain after
// down-sampling or no triangle survives.
[[nodiscard]] PlantMesh plant_mesh(std::span<const Vec3> points, const PlantMeshOptions& options,
                                   const std::string& method);

// Step 2 alone, for tests: every triangle of `points` with all three edges
// shorter than `max_edge` (m, > 0) whose minimum enclosing ball holds no
// other point strictly inside; vertices ascending, triangles sorted.
// Degenerate (cospherical) configurations: a non-obtuse triangle is found
// only when it is a facet of the Delaunay triangulation CGAL builds, so of
// five or more points on one empty sphere only one triangulation's
// triangles are listed. Throws tb::Error (Usage) on max_edge <= 0 or more
// than 2^21 - 1 points.
[[nodiscard]] std::vector<std::array<std::uint32_t, 3>> min_ball_triangles(std::span<const Vec3> points,
                                                                           double max_edge);

// Step 1 alone: points no two of which are closer than `spacing` (m, > 0).
// `rounds` (optional) receives the number of pairwise rounds after the greedy pass.
[[nodiscard]] std::vector<Vec3> merge_close_points(std::span<const Vec3> points, double spacing,
                                                   std::size_t* rounds = nullptr);

}  // namespace tb
