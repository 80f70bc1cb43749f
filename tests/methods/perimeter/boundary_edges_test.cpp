// perimeter.boundary_edges (methods/perimeter/boundary_edges.hpp): the
// boundary edges and loops of hand meshes (corn-kinect counts the rim of a
// hole too), options checked against the mesh's table, and the catalogue
// entry's details. Its analytic cases beside the other leaf methods are in
// tests/methods/area/leaf_exact_sweep_test.cpp, its sweeps in
// tests/methods/area/leaf_noise_density_sweep_test.cpp and gpt_mesh_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "harness/run.hpp"
#include "methods/perimeter/boundary_edges.hpp"
#include "support/area_shapes.hpp"
#include "support/errors.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;
using namespace tb::test;

// Boundary edges and loops of hand meshes: corn-kinect's perimeter counts
// the rim of a hole too.
TEST(PerimeterBoundaryEdges, MeshBoundaryCountsMarginAndHoleRims) {
  TriangleMesh m;
  // 4 x 4 vertices, unit squares, the middle square left open.
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) m.vertices.emplace_back(i, j, 0);
  const auto v = [](int i, int j) { return static_cast<std::int32_t>(j * 4 + i); };
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      if (i == 1 && j == 1) continue;
      // Alternate orientations: the half-edge mesh must re-orient them.
      if ((i + j) % 2 == 0) {
        m.faces.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
        m.faces.push_back({v(i, j), v(i + 1, j + 1), v(i, j + 1)});
      } else {
        m.faces.push_back({v(i, j), v(i + 1, j + 1), v(i + 1, j)});
        m.faces.push_back({v(i, j), v(i, j + 1), v(i + 1, j + 1)});
      }
    }
  const MeshBoundary b = mesh_boundary(m);
  EXPECT_DOUBLE_EQ(b.length, 16.0);  // margin 12 + hole rim 4
  EXPECT_EQ(b.boundary_edges, 16u);
  ASSERT_EQ(b.loop_lengths.size(), 2u);
  EXPECT_DOUBLE_EQ(b.margin_length, 12.0);
  EXPECT_DOUBLE_EQ(b.hole_length, 4.0);
  EXPECT_EQ(b.rejected_faces, 0u);
  EXPECT_EQ(b.nonmanifold_edges, 0u);

  // A third triangle on an edge (non-manifold) and a duplicate: neither
  // edge is boundary; the faces OpenMesh cannot take are counted.
  TriangleMesh fan;
  fan.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  fan.faces = {{0, 1, 2}, {0, 3, 1}, {0, 1, 4}, {0, 1, 2}};
  const MeshBoundary f = mesh_boundary(fan);
  EXPECT_EQ(f.nonmanifold_edges, 1u);  // edge 0-1 in four faces
  EXPECT_GE(f.rejected_faces, 1u);
  // Boundary: 1-2, 2-0 are in two faces (the duplicate); 0-3, 3-1, 1-4, 4-0 in one.
  EXPECT_EQ(f.boundary_edges, 4u);
  EXPECT_NEAR(f.length, 2 * (1 + std::sqrt(2.0)), 1e-12);
}

// The options are area.gpt_mesh's, one table (greedy_projection_mesh.hpp).
TEST(PerimeterBoundaryEdges, BadOptionsThrowNamingTheValue) {
  const PointCloud c = grid(21, 11, 0.001);
  GptMeshOptions g;
  g.mu = 0.5;
  EXPECT_EQ(message_of([&] { (void)perimeter_boundary_edges(c, g); }),
            "option mu = 0.5 is outside its valid range [1, 100]");
  Sample s;
  s.cloud = c;
  const Method& m = builtin_methods().get("perimeter.boundary_edges");
  EXPECT_EQ(run_one(m, s, {.settings = {{"mu", "0.5"}}}).error,
            "perimeter.boundary_edges: option mu = 0.5 is outside its valid range [1, 100]");
  ASSERT_EQ(m.options.size(), GptMeshOptions::table().specs().size());
  for (std::size_t i = 0; i < m.options.size(); ++i)
    EXPECT_EQ(m.options[i].key, builtin_methods().get("area.gpt_mesh").options[i].key);
}

// The catalogue entry's typed extras: the boundary split, and the mesh's.
TEST(PerimeterBoundaryEdges, CatalogueEntryReportsTheBoundaryInItsDetails) {
  const Sample s = make_ellipse_leaf(ellipse_spec(0.06, 0.03, 0.15, 6000), "leaf");
  const auto r = perimeter_boundary_edges(s.cloud);
  const Measurement m = builtin_methods().get("perimeter.boundary_edges").measure(s, {});
  EXPECT_DOUBLE_EQ(m.values.at(Trait::LeafPerimeter), r.leaf_perimeter);
  EXPECT_EQ(m.details.at("boundary_loops"), static_cast<double>(r.boundary.loop_lengths.size()));
  EXPECT_EQ(m.details.at("margin_m"), r.boundary.margin_length);
  EXPECT_EQ(m.details.at("hole_rims_m"), r.boundary.hole_length);
  EXPECT_EQ(m.details.at("rejected_faces"), static_cast<double>(r.boundary.rejected_faces));
  EXPECT_EQ(m.details.at("triangles"), static_cast<double>(r.gpt.mesh.faces.size()));
  EXPECT_NEAR(m.details.at("margin_m") + m.details.at("hole_rims_m"), r.leaf_perimeter, 1e-12);
}
