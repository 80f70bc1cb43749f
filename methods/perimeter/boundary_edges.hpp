// perimeter.boundary_edges: leaf perimeter as the total length of the mesh
// edges that belong to one triangle only (corn-kinect, "Measurement of leaf
// circumference and area", Fig. 14-15: the sides d1..d4 of the boundary
// triangles that no other triangle shares), on the mesh of area.gpt_mesh
// (methods/common/greedy_projection_mesh.hpp: the same options and
// defaults, down-sampling and MLS smoothing included, as corn-kinect
// simplified its cloud before meshing).
//
// The edges are counted on GPT's face list as given: an edge that exactly
// one triangle has is boundary (GPT occasionally emits a duplicate triangle
// or a third one on an edge; such edges are not). That is leaf_perimeter.
// The faces also go into an OpenMesh half-edge mesh
// (OpenMesh::TriMesh_ArrayKernelT, faces re-oriented to agree with their
// neighbours first), whose boundary half-edges, followed from one to the
// next, give the closed boundary loops. corn-kinect counts every edge in one
// triangle: the margin, and also the rim of every hole the triangulation
// leaves inside the leaf. Both are in leaf_perimeter, as the paper defines
// it; the result also splits them (ours): the longest loop is taken as the
// margin and the rest (leaf_perimeter - margin) as hole rims, so that a test
// can show how much the holes add. A face OpenMesh could not take (it would
// make a complex vertex or edge, or a patch it cannot re-link) is tested
// for beforehand with OpenMesh's own conditions, counted and left out, so
// OpenMesh never prints to its (process-wide) error stream; such faces cut
// the loops there, so the split is a diagnostic, not part of the trait.
//
// What it measures: the length of the polyline through the outermost mesh
// vertices, which zigzags between them (longer) and cuts the margin's
// curvature (shorter), plus the rims of GPT's holes. Measured on the
// 14 x 7 cm ellipse (perimeter 0.339 m;
// tests/methods/area/leaf_noise_density_sweep_test.cpp): clean -0.5 %
// at 4000 points, +1.7 % at 20 000, +2.1 % at 50 000; 0.5 mm noise +0.3,
// +2.2, +4.8 %; bent R = 0.12 m the same within 3 %: within 6 % everywhere,
// growing with density as GPT leaves more small holes. Without the
// pre-processing (raw cloud) GPT on a random sample leaves a hole wherever
// a point has a close nearest neighbour (edges are limited to mu x that
// distance): +40 % on a clean 50 000-point leaf, and noise makes it
// hundreds of per cent (the mesh zigzags through the noise slab, each fold a
// hole). A leaf scanned from both sides (two layers 0.3 mm apart): the MLS
// merges them, one margin (+1.1 %); raw, GPT meshes two interleaved layers
// and their rims.
//
// Preconditions: those of area.gpt_mesh. Deterministic. Cost: the GPT
// mesh's; the boundary pass is O(F log F) in the faces (a sort of the edge
// keys) plus the half-edge mesh.
#pragma once

#include <cstddef>
#include <vector>

#include "core/sample.hpp"
#include "methods/common/greedy_projection_mesh.hpp"
#include "methods/method.hpp"

namespace tb {

struct MeshBoundary {
  double length = 0.0;               // m, total length of the edges in exactly one face (corn-kinect)
  std::vector<double> loop_lengths;  // m, each closed boundary loop of the half-edge mesh, longest first
  double margin_length = 0.0;        // m, the longest loop (ours: taken as the leaf margin)
  double hole_length = 0.0;          // m, length - margin_length: the hole rims
  std::size_t boundary_edges = 0;    // edges in exactly one face
  std::size_t nonmanifold_edges = 0; // edges in three or more faces
  std::size_t rejected_faces = 0;    // faces OpenMesh refused (non-manifold there), or with a repeated vertex
};

// Boundary of any triangle mesh (indices must be valid; degenerate faces
// with a repeated vertex are skipped and counted as rejected).
[[nodiscard]] MeshBoundary mesh_boundary(const TriangleMesh& mesh);

struct BoundaryEdgesResult {
  double leaf_perimeter = 0.0;  // m, = boundary.length (corn-kinect)
  MeshBoundary boundary;
  GptMeshResult gpt;            // the mesh it was measured on
};

// Throws tb::Error on options out of range, and naming
// perimeter.boundary_edges on the mesh's preconditions.
[[nodiscard]] BoundaryEdgesResult perimeter_boundary_edges(const PointCloud& leaf, const GptMeshOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method perimeter_boundary_edges_method();

}  // namespace tb
