// volume.tetra_grid: plant volume by tetrahedra and grid counting
// (lettuce-kinect 2.6.3, eq. 11, Figure 10). The vertices of the leaf mesh
// (2.4.2, methods/common/plant_surface_mesh.hpp) are joined into tetrahedra
// whose six edges are all shorter than TetraEdgeLength; a cubic lattice at
// spacing VolumePrecision covers them; the volume is the number of lattice points inside any
// tetrahedron times the spacing cubed, V = N_V * Δd_V³.
//
// Which tetrahedra (option `tetrahedra`):
//   1 = every four vertices pairwise closer than TetraEdgeLength (default:
//       the paper's reading). It builds "overlapped tetrahedrons ... rather
//       than using a subdivision method ... to involve all points" (Figure
//       10a: P1P2P3P4 and P1P2P3P5 both kept), and its grid counting exists
//       because the union of such overlapping tetrahedra has no simple
//       volume. There are ~ 200 such 4-cliques per mesh vertex.
//   0 = the Delaunay tetrahedra of the vertices with all edges shorter than
//       TetraEdgeLength (ours): a subdivision, so a subset of the paper's
//       union, with ~ 2 tetrahedra per vertex instead of ~ 200. On ideal
//       lettuce samples the paper's set gives 20-30 % more volume
//       (tests/methods/volume/tetra_grid_test.cpp). The measurements below
//       marked "(Delaunay set)" use 0.

// Trait: volume_tissue, as declared by the paper, which fits this volume
// against the water the cut leaves displace (2.7) and calls it the
// plant's volume. What it measures is neither tissue nor envelope: the
// union of short tetrahedra on points that lie on the leaf surfaces is a
// shell along them, as thick as the points' spread across the surface
// (noise, two layers of a leaf seen from both sides) and the curvature,
// plus the gaps between surfaces closer than TetraEdgeLength (a lettuce
// head's stacked leaves). Measured (tests/methods/volume/tetra_grid_test.cpp,
// Delaunay set): an exactly flat leaf has no volume (coplanar: an error);
// bent onto an arc of radius 10 cm, 0.025 mm thick (0.053 mm at 5 cm);
// 0.24 mm with 0.5 mm noise; two layers 3-6 mm apart fill 0.9 of the gap,
// 10 mm apart nothing; the leaf's tissue (0.3-0.6 mm for lettuce) is not seen by any sensor. On
// ideal lettuce samples it is 1.27 (day 28), 1.81 (day 50), 1.68 (day 71)
// times volume_tissue; on a simulated Kinect scan (day 70) 5.3 times.
// That ratio depends on the plant's geometry and the sensor; the paper's
// fitted models absorb it, a tissue estimate it is not. volume_envelope
// (convex hull) is 20-30 times larger.
//
// The grid (tetra_grid_test.cpp): exact on a cube tiled by lattice
// vertices; equal to a naive point-in-every-tetrahedron count for both
// sets; against the exact union of the Delaunay set (its tetrahedra do not
// overlap) -2.7 % at 4 mm, +0.003 % at the paper's 0.5 mm (its Figure 9b:
// < 0.2 %). A point is inside when the four orientations with it put in
// place of each vertex share the tetrahedron's sign; this keeps slivers
// (flat tetrahedra of nearly coplanar vertices, frequent on leaves) as
// thin as they are. (Orienting each face alone flipped slivers' faces at
// random and turned them into wedges: a flat tilted leaf measured 0.04 mm
// thick instead of 2e-8 mm.)
//
// Cost: the mesh's, then each tetrahedron rasterized column by column over
// its footprint (tests/bench/plant_area_bench.cpp times both sets and a
// naive point-in-every-tetrahedron count).
//
// Preconditions: at least 4 mesh vertices, not coplanar.
#pragma once

#include <cstddef>
#include <span>
#include <string>

#include "core/geometry.hpp"
#include "methods/common/plant_point_selection.hpp"
#include "methods/common/plant_surface_mesh.hpp"
#include "methods/method.hpp"

namespace tb {

enum class TetraSet { Delaunay = 0, AllCliques = 1 };

struct TetraGridOptions : PlantMeshOptions, PlantPointOptions {
  double tetra_edge_length = 0.008;   // TetraEdgeLength, m
  double volume_precision = 0.0005;   // VolumePrecision, m
  int tetrahedra = 1;                 // a TetraSet: which tetrahedra (above)
  double max_tetrahedra = 2e8;
  [[nodiscard]] static const OptionTable<TetraGridOptions>& table();
};

struct TetraUnion {
  std::size_t tetrahedra = 0;   // built (edges all below the limit)
  std::size_t grid_points = 0;  // lattice points inside any of them
  double volume = 0.0;          // m³, grid_points x spacing³
};

// The tetrahedra and the grid count on given vertices (eq. 11). Lattice
// points on a tetrahedron's faces count as inside; the lattice is anchored
// at the origin. Throws tb::Error naming `method` on fewer than 4 vertices,
// coplanar vertices, a lattice too large for the sparse grid (over 2^26
// blocks of 8³ points over the vertices' extent), or more than
// max_tetrahedra cliques.
[[nodiscard]] TetraUnion tetra_union_grid(std::span<const Vec3> vertices, double max_edge, double spacing,
                                          TetraSet which, double max_tetrahedra, const std::string& method);

struct TetraGridResult {
  double volume = 0.0;  // m³
  TetraUnion grid;
  PlantMesh mesh;
};

// Throws tb::Error on options out of range, and naming volume.tetra_grid
// on the preconditions of the mesh and of tetra_union_grid.
[[nodiscard]] TetraGridResult volume_tetra_grid(std::span<const Vec3> points, const TetraGridOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method volume_tetra_grid_method();

}  // namespace tb
