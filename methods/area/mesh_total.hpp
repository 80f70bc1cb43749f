// area.mesh_total: total leaf area of a plant as the summed area of the
// triangles of its leaf-surface mesh (lettuce-kinect 2.6.2: "total leaf area
// was simply calculated by summating the area of all triangles in the mesh";
// the mesh is that of 2.4.2, methods/common/plant_surface_mesh.hpp).
//
// Trait: total_leaf_area, one-sided. What it measures is the area of the
// surface the points describe: one sheet per leaf when each leaf is one
// layer of points. A leaf seen from both sides as two layers (multi-view
// scans without lettuce-kinect's MIE, 2.4.1): layers within PointSpacing
// (<= 1 mm apart at the default 2 mm) are merged into one sheet by the
// down-sampling and counted once; from 3 mm apart both are meshed, 1.86 A
// at 3 mm, 1.98 A at 6 mm (A the one-sided area). The stem and petioles,
// when in the points, add their surface (a lettuce's stem: about 1 % of
// its leaf area); blades_only leaves them out.
//
// Accuracy (tests/methods/area/mesh_total_test.cpp, defaults, ideal
// samples at ~ 1 point per mm²): always low, by two mechanisms measured
// apart: the down-sampling strip along every margin (0.54 PointSpacing
// wide) and the boundary smoothing (R² / (12 rho) on a margin of radius
// rho). Flat 5 cm disk -5.9 % (-4.2 % strip, -1.5 % smoothing); 20 x 8 cm
// ellipse -4.8 %, the same tilted or bent developably (within the +-0.5 %
// jitter of the down-sampling's pose dependence); dieffenbachia -4.2 %,
// maize V3 -14 % (narrow blades: the strip is 1.3 mm there); lettuce
// -12.9 % (day 28), -13.3 % (day 50), -11.5 % (day 71), most of it on the
// inner leaves that lie within a few mm of each other (20-30 % each).
// Noise along the normal up to 0.75 mm (sd) changes nothing, 1 mm costs
// 22 %; on the lettuce-kinect preset's simulated Kinect scans, noisy and
// double-layered, it is high instead: +78 % (day 28), +15 % (day 42), +1 %
// (day 70), because this method does not denoise (the paper's MIE and MLS
// come first).
//
// Cost: that of the mesh (plant_surface_mesh.hpp); the sum is linear in
// its triangles.
//
// Preconditions: at least 3 points that are not collinear and not so sparse
// that no triangle has its edges below TriEdgeLength.
#pragma once

#include <span>

#include "core/geometry.hpp"
#include "methods/common/plant_point_selection.hpp"
#include "methods/common/plant_surface_mesh.hpp"
#include "methods/method.hpp"

namespace tb {

// The mesh's options, and which points of a labelled cloud it meshes.
struct MeshTotalOptions : PlantMeshOptions, PlantPointOptions {
  [[nodiscard]] static const OptionTable<MeshTotalOptions>& table();
};

struct MeshTotalResult {
  double total_leaf_area = 0.0;  // m², sum of triangle areas
  PlantMesh mesh;                // the mesh and what each step did
};

// Throws tb::Error on options out of range, and naming area.mesh_total on
// the mesh's preconditions. Measures `points` as given (blades_only is the
// catalogue entry's choice of points from a labelled cloud).
[[nodiscard]] MeshTotalResult area_mesh_total(std::span<const Vec3> points, const MeshTotalOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method area_mesh_total_method();

}  // namespace tb
