// area.gpt_mesh: leaf area as the area of a greedy projection triangulation
// (GPT) of the leaf points, PCL's pcl::GreedyProjectionTriangulation, the
// implementation the papers used: mvs-ornamentals II-G-1 (its ref. [59],
// the GPT method it compares against in Table I, "usually larger than the
// ground truth"; "it is necessary to conduct both downsampling and smoothing
// before GPT", Fig. 6) and corn-kinect "Measurement of leaf circumference and
// area" (point cloud simplified by the bounding-box method first, Fig. 6c;
// maximum surface angle 45 deg, triangle angles 10-150 deg; area = sum of
// the triangles' areas by Heron's formula, eq. 3-4).
//
// The mesh, its steps (voxel down-sampling, MLS smoothing, normals, GPT)
// and the choices where the papers are silent are those of
// methods/common/greedy_projection_mesh.hpp, which perimeter.boundary_edges
// shares; this method reports its area.
//
// What it measures, and how it fails (properties, not bugs; the tests show
// them: tests/methods/area/gpt_mesh_test.cpp and
// tests/methods/area/leaf_exact_sweep_test.cpp): the surface area,
// one-sided, from slightly below: the voxel centroids sit about a quarter
// voxel inside the margin, and the mesh through them: -3 % at 4000 points,
// -1.5 % at 20 000, -1 % at 50 000 on the 14 x 7 cm leaf, flat or bent (the
// bend is followed: R = 0.1 m -1.6 %), a spherical cap -1.2 %. With 0.5 mm
// noise the same within 1 % (the MLS). Without the pre-processing, noise
// along the normal makes the mesh zigzag through the noise slab (radius 10
// spacings): +110 % at 10 000 points, +170 % at 20 000, +300 % at 50 000
// (mvs-ornamentals Fig. 6b's "crisscrossing triangle meshes"). A leaf
// scanned from both sides (two layers 0.3 mm apart,
// TwoLayerLeafIsCountedOnce): the MLS fits one surface through both layers,
// so the area is one-sided (-1.5 %); raw, GPT zigzags between the layers,
// +16 % at 10 000 points a side (default radius); with a 10-spacing radius
// +57 % at 25 000 a side and +170 % with the layers 1 mm apart: neither
// once nor twice. Regular grids (cocircular points) make PCL's GPT lay a
// few overlapping triangles: +0.5 % on a square grid. Porous leaves lose
// their holes' area, as mvs-ornamentals II-G-1 says.
//
// Preconditions: those of the mesh (at least 9 points, not all coincident,
// not collinear). Deterministic.
#pragma once

#include "core/sample.hpp"
#include "methods/common/greedy_projection_mesh.hpp"
#include "methods/method.hpp"

namespace tb {

// Throws tb::Error on options out of range, and naming area.gpt_mesh on the
// preconditions above and when GPT forms no triangle.
[[nodiscard]] GptMeshResult area_gpt_mesh(const PointCloud& leaf, const GptMeshOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method area_gpt_mesh_method();

}  // namespace tb
