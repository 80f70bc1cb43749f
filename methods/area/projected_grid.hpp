// area.projected_grid: projected leaf area of a plant by grid counting
// (lettuce-kinect 2.6.2, eq. 10, Figure 8): the leaf mesh (2.4.2,
// methods/common/plant_surface_mesh.hpp) is projected onto the x-y plane; a square lattice of
// points at spacing ProjAreaPrecision covers it; the area is the number of
// lattice points inside any projected triangle times the spacing squared,
// S_PA = N_PA * Δd_PA².
//
// Trait: projected_leaf_area (the area of the plant's vertical projection).
// Overlapping leaves count once: a lattice point is counted once however
// many triangles cover it. A leaf scanned from both sides projects once
// whatever the mesh made of it.
//
// The count is a Riemann sum of the union's indicator: its error is bounded
// by the area within spacing / sqrt(2) of the union's outline, and in
// practice far smaller (alternating signs). Against CGAL's exact union of
// the projected triangles (tests/methods/area/projected_grid_test.cpp):
// a day-50 lettuce's true blades -0.005 % at 4 mm, +0.026 % at the paper's
// 1 mm, +0.007 % at 0.5 mm (the paper: < 0.2 % at 1 mm against 0.1 mm);
// 150 overlapping triangles < 0.2 % from 1 mm down. The lattice is anchored
// at the origin (points at integer multiples of the spacing; ours: the
// paper does not say): reproducible, independent of the bounding box, and
// unbiased over random placements; points on an edge count as inside.
//
// Accuracy of the whole method: that of the mesh's outline, seen from
// above. A tilted 5 cm disk -5.9 % (the mesh's strip and smoothing); ideal
// lettuce samples -7.1 % (day 28), -3.4 % (day 50), -2.1 % (day 71): the
// area the mesh loses where inner leaves touch lies under other leaves and
// does not show. The mesh includes the stem and petioles when they are in
// the points (plant_point_selection.hpp): seen from above a lettuce stem is inside
// the rosette and adds nothing; blades_only drops them.
//
// Projection direction: the catalogue entry rotates the points so that
// the sample's up (Sample::frame.up; +z in the synthetic data and in
// lettuce-kinect's turntable frame) becomes +z (ours: the paper projects
// "along z axis" in its turntable frame).
//
// Cost: the mesh's; the count is linear in the lattice points the
// triangles cover (one row span per triangle and lattice row), far below
// an exact union of the projected triangles
// (tests/bench/plant_area_bench.cpp compares the two).
//
// Preconditions: those of the mesh (plant_surface_mesh.hpp).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "methods/common/plant_point_selection.hpp"
#include "methods/common/plant_surface_mesh.hpp"
#include "methods/method.hpp"

namespace tb {

struct ProjectedGridOptions : PlantMeshOptions, PlantPointOptions {
  double proj_area_precision = 0.001;  // ProjAreaPrecision, m
  [[nodiscard]] static const OptionTable<ProjectedGridOptions>& table();
};

struct GridArea {
  std::size_t grid_points = 0;  // lattice points inside the union of the projected triangles
  double area = 0.0;            // m², grid_points x spacing²
};

// The grid count of eq. 10 on any mesh (lattice points on a triangle's edge
// count as inside). Vertical triangles (zero projected area) add nothing.
// Throws tb::Error naming `method` when spacing is not > 0 or the lattice
// over the mesh's extent would exceed 2^31 points.
[[nodiscard]] GridArea projected_grid_area(const TriangleMesh& mesh, double spacing, const std::string& method);

struct ProjectedGridResult {
  double projected_leaf_area = 0.0;  // m²
  std::size_t grid_points = 0;
  PlantMesh mesh;
};

// Rotates `points` so that `up` (the sample's zenith, Sample::frame.up; any
// length > 0) becomes +z, the direction the lattice projects along; a no-op
// when it already is. Returns a note saying which. Throws tb::Error (Input)
// on a zero or non-finite `up`.
std::string to_up_frame(std::vector<Vec3>& points, const Vec3& up);

// Throws tb::Error on options out of range, and naming area.projected_grid
// on the mesh's preconditions. Projects `points` along +z as given (the
// catalogue entry turns the sample's up onto +z first, to_up_frame).
[[nodiscard]] ProjectedGridResult area_projected_grid(std::span<const Vec3> points,
                                                      const ProjectedGridOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method area_projected_grid_method();

}  // namespace tb
