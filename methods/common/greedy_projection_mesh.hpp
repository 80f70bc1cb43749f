// The greedy projection triangulation (GPT) of a leaf's points, PCL's
// pcl::GreedyProjectionTriangulation, the implementation the papers used,
// with the pre-processing both papers apply first: the mesh that
// area.gpt_mesh sums (methods/area/gpt_mesh.hpp) and whose boundary
// perimeter.boundary_edges measures (methods/perimeter/boundary_edges.hpp).
// mvs-ornamentals II-G-1 (its ref. [59]: "it is necessary to conduct both
// downsampling and smoothing before GPT", Fig. 6); corn-kinect "Measurement
// of leaf circumference and area" (point cloud simplified by the
// bounding-box method first, Fig. 6c; maximum surface angle 45 deg,
// triangle angles 10-150 deg).
//
// Steps: voxel down-sampling (corn-kinect's "bounding box" simplification:
// the centroid of each cube), MLS smoothing (PCL's MovingLeastSquares, order
// 2, one thread), normals from MLS (or, with smoothing off, from the cloud
// when it has them, else PCL's NormalEstimation over k neighbours), GPT;
// the area is the sum of the triangles' Heron areas (heron_area.hpp:
// Kahan's stable ordering; corn-kinect eq. 3-4).
//
// Where the papers are silent (ours, measured in
// tests/methods/area/gpt_mesh_test.cpp, AreaGptSweep, and
// tests/methods/area/leaf_exact_sweep_test.cpp):
//  - voxel side 2 sampling spacings of the input (sampling_spacing.hpp;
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
//    100 after down-sampling.
//  - a raw cloud (voxel_spacings = mls_spacings = 0) wants radius_spacings
//    10: a random sample has Delaunay edges beyond 3 spacings (-5 % at 3).
//
// Preconditions: at least 9 points (the spacing estimate), not all
// coincident, not collinear. Deterministic (the voxel pass sorts by cube,
// PCL's GPT, single-threaded normal estimation and MLS are). PCL prints its
// own warnings ("Not enough neighbors are considered") on some clouds:
// shown only with --verbose (core/pcl_console.hpp).
// The only source of the leaf methods that includes PCL.
#pragma once

#include <cstddef>
#include <map>
#include <string>

#include "core/geometry.hpp"
#include "methods/options.hpp"

namespace tb {

// The options of the mesh, one table for both methods that mesh with GPT.
struct GptMeshOptions {
  double search_radius = 0.0;  // m; 0 = radius_spacings x spacing
  double radius_spacings = 3.0;
  double mu = 5.0;
  int max_neighbours = 100;
  double max_surface_angle_deg = 45.0;
  double min_angle_deg = 10.0;
  double max_angle_deg = 150.0;
  int normal_neighbours = 20;
  bool use_cloud_normals = true;
  double voxel_size = 0.0;  // m; 0 = voxel_spacings x spacing
  double voxel_spacings = 2.0;
  double mls_radius = 0.0;  // m; 0 = mls_spacings x spacing
  double mls_spacings = 6.0;
  [[nodiscard]] static const OptionTable<GptMeshOptions>& table();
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
  // The counts and scales above into a measurement's details ("triangles",
  // "meshed_points", "input_points", "unmeshed_points", "voxel_m",
  // "mls_radius_m", "search_radius_m").
  void add_details(std::map<std::string, double>& details) const;
};

// Throws tb::Error on options out of their table's ranges, and naming
// `method` on the preconditions above and when GPT forms no triangle.
[[nodiscard]] GptMeshResult gpt_mesh(const PointCloud& leaf, const GptMeshOptions& options, const std::string& method);

}  // namespace tb
