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
// Steps: voxel down-sampling (corn-kinect's "bounding box" simplification:
// the centroid of each cube), MLS smoothing (PCL's MovingLeastSquares, order
// 2, one thread), normals from MLS (or, with smoothing off, from the cloud
// when it has them, else PCL's NormalEstimation over k neighbours), GPT,
// area = sum of Heron areas (area_support.hpp: Kahan's stable ordering).
//
// Where the papers are silent (ours, measured in
// tests/methods/area_sweep_test.cpp, AreaGptSweep, and area_exact_test.cpp):
//  - voxel side 2 sampling spacings of the input (area_support.hpp;
//    corn-kinect's 0.0078 has no unit, mvs-ornamentals prints none): evens
//    the sample, so GPT leaves few holes. The clean 14 x 7 cm leaf at 50 000
//    points: perimeter.boundary_edges +40 % raw, +2 % down-sampled.
//  - MLS radius 6 spacings of the down-sampled points (~5 mm at 50 000
//    points, ~10 mm at 5000): takes 0.5 mm normal noise from +110 to +300 %
//    (raw) to within 1.5 %; at 50 000 points a 2 mm radius (2.5 spacings)
//    leaves +17 %, 3 mm (4 spacings) +3.5 %, 5 mm (6 spacings) +0.2 %.
//  - GPT: search radius 3 spacings, mu 5, 100 neighbours. An even sample
//    needs no edge longer than about 2.5 spacings; with 10 spacings GPT lays
//    overlapping triangles (+70 % on a regular grid, +27 % with mu 10 and
//    200 neighbours on a down-sampled leaf). mu 2.5 (PCL's tutorial) leaves
//    holes (perimeter +11 %, +190 % noisy; -12 % area on a raw cloud with
//    the tutorial's fixed 0.025 m radius). 200 neighbours are no closer than
//    100 after down-sampling and 1.5x slower.
//  - a raw cloud (voxel_spacings = mls_spacings = 0) wants radius_spacings
//    10: a random sample has Delaunay edges beyond 3 spacings (-5 % at 3).
//
// What it measures, and how it fails (properties, not bugs; the tests show
// them): the surface area, one-sided, from slightly below: the voxel
// centroids sit about a quarter voxel inside the margin, and the mesh
// through them: -3 % at 4000 points, -1.5 % at 20 000, -1 % at 50 000 on the
// 14 x 7 cm leaf, flat or bent (the bend is followed: R = 0.1 m -1.6 %), a
// spherical cap -1.2 %. With 0.5 mm noise the same within 1 % (the MLS).
// Without the pre-processing, noise along the normal makes the mesh zigzag
// through the noise slab (radius 10 spacings): +110 % at 10 000 points,
// +170 % at 20 000, +300 % at 50 000 (mvs-ornamentals Fig. 6b's
// "crisscrossing triangle meshes"). A leaf scanned
// from both sides (two layers 0.3 mm apart, area_exact_test.cpp,
// TwoLayerLeafIsCountedOnce): the MLS fits one surface through both layers,
// so the area is one-sided (-1.5 %); raw, GPT zigzags between the layers,
// +16 % at 10 000 points a side (default radius); with a 10-spacing radius
// +57 % at 25 000 a side and +170 % with the layers 1 mm apart: neither
// once nor twice. Regular grids (cocircular points) make PCL's
// GPT lay a few overlapping triangles: +0.5 % on a square grid. Porous leaves
// lose their holes' area, as mvs-ornamentals II-G-1 says.
//
// Preconditions: at least 9 points (the spacing estimate), not all
// coincident, not collinear. Deterministic (the voxel pass sorts by cube,
// PCL's GPT, single-threaded normal estimation and MLS are). PCL prints its
// own warnings ("Not enough neighbors are considered") on some clouds.
// COST (tests/bench/area_leaf_bench.cpp, Release build at -O2; a 20 x 8 cm
// leaf bent on R = 0.2 m, 0.5 mm noise; 2 cores shared with other sessions
// at load 2-4, so wall times are good to about +-30 %; each beside its
// comparison from the same run):
//   area.gpt_mesh          10k 132 ms, 100k 1.57 s, 1M 20 s (55-85k points/s;
//                          down-sampling keeps ~30 % of the points; MLS and
//                          GPT on those dominate); a 50k leaf ~0.6 s
//   PCL NormalEstimation + GreedyProjection on the raw cloud (radius 10
//   spacings, mu 5, 100 neighbours): 10k 266 ms, 100k 6.8 s, 1M not run
//   (minutes): the pre-processing makes the method 2-4x cheaper, not dearer.
#pragma once

#include <cstddef>

#include "core/sample.hpp"
#include "methods/method.hpp"

namespace tb {

struct GptMeshOptions {
  double search_radius = 0.0;          // m, GPT's largest edge; 0 = radius_spacings x spacing; [0, 10]
  double radius_spacings = 3.0;        // search radius in sampling spacings when search_radius = 0; [1, 1000] (ours, sweep)
  double mu = 5.0;                     // edges shorter than mu x the nearest-neighbour distance; [1, 100] (ours, sweep)
  int max_neighbours = 100;            // nearest neighbours GPT considers; [10, 2000] (ours, sweep)
  double max_surface_angle_deg = 45.0; // largest normal deviation of a neighbour, deg; [1, 180] (corn-kinect)
  double min_angle_deg = 10.0;         // smallest triangle angle, deg; [0, 60] (corn-kinect)
  double max_angle_deg = 150.0;        // largest triangle angle, deg; [60, 180] (corn-kinect)
  int normal_neighbours = 20;          // k of PCL's NormalEstimation; [3, 1000] (ours)
  bool use_cloud_normals = true;       // take the cloud's normals when it has them
  double voxel_size = 0.0;             // m, voxel down-sampling first; 0 = voxel_spacings x spacing; [0, 1]
  double voxel_spacings = 2.0;         // voxel side in input sampling spacings when voxel_size = 0; 0 = off; [0, 100] (ours)
  double mls_radius = 0.0;             // m, MLS smoothing (order 2) after down-sampling; 0 = mls_spacings x spacing; [0, 1]
  double mls_spacings = 6.0;           // MLS radius in down-sampled spacings when mls_radius = 0; 0 = off; [0, 100] (ours)
};

struct GptMeshResult {
  double leaf_area = 0.0;       // m², sum of the triangles' Heron areas
  TriangleMesh mesh;            // the GPT mesh, world frame: vertices = the points triangulated
  std::size_t unmeshed = 0;     // vertices in no triangle (isolated points, holes' centres)
  std::size_t input_points = 0; // points of the leaf before down-sampling
  double voxel = 0.0;           // m, voxel side used (0: no down-sampling)
  double search_radius = 0.0;   // m, the radius used
  double spacing = 0.0;         // m, sampling spacing of the down-sampled points (0 when no radius needed it)
  double mls_radius = 0.0;      // m, MLS radius used (0: no smoothing)
  bool cloud_normals = false;   // normals taken from the cloud (else estimated)
};

// Throws tb::Error naming area.gpt_mesh on the preconditions above, on
// options out of range, and when GPT forms no triangle.
[[nodiscard]] GptMeshResult area_gpt_mesh(const PointCloud& leaf, const GptMeshOptions& options = {});

// The same, with messages naming `method` (perimeter.boundary_edges meshes
// with it too).
[[nodiscard]] GptMeshResult gpt_mesh(const PointCloud& leaf, const GptMeshOptions& options, const std::string& method);

// Describes the options once for every method that meshes with GPT.
void bind_gpt_options(OptionBinder<GptMeshOptions>& binder);

void register_area_gpt_mesh(MethodCatalogue& registry);

}  // namespace tb
