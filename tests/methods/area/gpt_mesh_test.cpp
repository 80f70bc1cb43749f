// area.gpt_mesh (methods/area/gpt_mesh.hpp): GPT's sensitivity to its
// pre-processing and parameters (AreaGptSweep, the numbers quoted in
// methods/common/greedy_projection_mesh.hpp), options checked against their
// table, and the catalogue entry's details. The analytic cases it shares
// with the other leaf methods are in leaf_exact_sweep_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "harness/run.hpp"
#include "methods/area/gpt_mesh.hpp"
#include "methods/perimeter/boundary_edges.hpp"
#include "support/area_shapes.hpp"
#include "support/errors.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;
using namespace tb::test;

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

// GPT's sensitivity, shown rather than hidden (issue: "26 % low to twice
// too high, depending on settings and noise"), on the bent leaf at 20 000
// points:
//  - pre-processing: raw (no down-sampling, no smoothing, radius 10
//    spacings: a raw random sample has Delaunay edges beyond the default 3,
//    which on it loses 5 %) the clean leaf is fine, the 0.5 mm-noise leaf
//    far too high (the mesh zigzags through the
//    noise slab, 2 mm thick against 0.6 mm spacing: measured +170 %, about
//    +300 % at 50 000 points); down-sampling alone (2 spacings) is not
//    enough (still > +20 %); with the MLS smoothing as well (defaults, what
//    mvs-ornamentals calls necessary) within 3 %;
//  - PCL's tutorial settings (radius 0.025 m, mu 2.5, 100 neighbours) on
//    the raw clean cloud leave holes wherever a point has a close nearest
//    neighbour: more than 5 % low (performance.md: 26 % low);
//  - mu and the radius after down-sampling: mu 2.5 holes (low), mu 5 close,
//    and a long radius with mu 10 lets GPT overlap triangles (high).
TEST(AreaGptSweep, PreprocessingMuNeighboursRadius) {
  const double A = kPi * kSweepA * kSweepB;
  const Sample clean = sweep_leaf(20000, 0.0, 0.12), noisy = sweep_leaf(20000, 0.0005, 0.12);
  GptMeshOptions raw;
  raw.voxel_spacings = 0;
  raw.mls_spacings = 0;
  raw.radius_spacings = 10;  // a raw random sample has Delaunay edges beyond 3 spacings
  GptMeshOptions raw3 = raw;
  raw3.radius_spacings = 3;
  GptMeshOptions voxel_only;
  voxel_only.mls_spacings = 0;
  const double raw_clean = rel(area_gpt_mesh(clean.cloud, raw).leaf_area, A);
  const double raw3_clean = rel(area_gpt_mesh(clean.cloud, raw3).leaf_area, A);
  const double raw_noisy = rel(area_gpt_mesh(noisy.cloud, raw).leaf_area, A);
  const double voxel_noisy = rel(area_gpt_mesh(noisy.cloud, voxel_only).leaf_area, A);
  const double def_noisy = rel(area_gpt_mesh(noisy.cloud).leaf_area, A);
  GptMeshOptions tutorial = raw;
  tutorial.search_radius = 0.025;
  tutorial.mu = 2.5;
  tutorial.max_neighbours = 100;
  const double tut_clean = rel(area_gpt_mesh(clean.cloud, tutorial).leaf_area, A);
  std::printf("[gpt sweep] raw clean %+.2f%% (radius 3 spacings: %+.2f%%), raw 0.5 mm noise %+.2f%%, down-sampled "
              "only %+.2f%%, down-sampled + MLS (defaults) %+.2f%%, PCL tutorial settings on the raw clean leaf "
              "%+.2f%%\n",
              100 * raw_clean, 100 * raw3_clean, 100 * raw_noisy, 100 * voxel_noisy, 100 * def_noisy, 100 * tut_clean);
  EXPECT_LT(std::abs(raw_clean), 0.02);
  EXPECT_LT(raw3_clean, raw_clean - 0.02);  // the default radius is for down-sampled clouds
  EXPECT_GT(raw_noisy, 0.5);
  EXPECT_GT(voxel_noisy, 0.2);
  EXPECT_LT(std::abs(def_noisy), 0.03);
  EXPECT_LT(tut_clean, -0.05);

  std::printf("[gpt sweep] defaults pipeline, clean / noisy: mu, neighbours, radius spacings: area %%, perimeter %%\n");
  const double P = ellipse_perimeter(kSweepA, kSweepB);
  double mu25 = 0, mu5 = 0, overlap = 0;
  for (double mu : {2.5, 5.0, 10.0})
    for (int nn : {50, 200})
      for (double rs : {3.0, 10.0}) {
        GptMeshOptions o;
        o.mu = mu;
        o.max_neighbours = nn;
        o.radius_spacings = rs;
        const auto c = perimeter_boundary_edges(clean.cloud, o);
        const auto z = perimeter_boundary_edges(noisy.cloud, o);
        std::printf("  %4.1f %3d %4.1f: %+6.2f %+7.2f | %+6.2f %+7.2f\n", mu, nn, rs, 100 * rel(c.gpt.leaf_area, A),
                    100 * rel(c.leaf_perimeter, P), 100 * rel(z.gpt.leaf_area, A), 100 * rel(z.leaf_perimeter, P));
        const double err = rel(c.gpt.leaf_area, A);
        if (mu == 2.5 && nn == 50 && rs == 3.0) mu25 = err;
        if (mu == 5.0 && nn == 50 && rs == 3.0) mu5 = err;
        if (mu == 10.0 && nn == 200 && rs == 10.0) overlap = err;
      }
  EXPECT_LT(mu25, mu5);
  EXPECT_LT(std::abs(mu5), 0.02);
  EXPECT_GT(overlap, 0.03);
}

// A filled-in struct is checked against the options' table (the range a
// --set value meets); what a user reads names the method.
TEST(AreaGptMesh, BadOptionsThrowNamingTheValue) {
  const PointCloud c = grid(21, 11, 0.001);
  GptMeshOptions g;
  g.mu = 0.5;
  EXPECT_EQ(message_of([&] { (void)area_gpt_mesh(c, g); }), "option mu = 0.5 is outside its valid range [1, 100]");
  g = {};
  g.max_neighbours = 5;
  EXPECT_EQ(message_of([&] { (void)area_gpt_mesh(c, g); }),
            "option max_neighbours = 5 is outside its valid range [10, 2000]");
  g = {};
  g.mls_spacings = -1;
  EXPECT_EQ(message_of([&] { (void)area_gpt_mesh(c, g); }),
            "option mls_spacings = -1 is outside its valid range [0, 100]");
  Sample s;
  s.cloud = c;
  EXPECT_EQ(run_one(builtin_methods().get("area.gpt_mesh"), s, {.settings = {{"mu", "0.5"}}}).error,
            "area.gpt_mesh: option mu = 0.5 is outside its valid range [1, 100]");
}

// The catalogue entry's typed extras are the free function's.
TEST(AreaGptMesh, CatalogueEntryReportsTheMeshInItsDetails) {
  const Sample s = make_ellipse_leaf(ellipse_spec(0.06, 0.03, 0.15, 6000), "leaf");
  const auto r = area_gpt_mesh(s.cloud);
  const Measurement m = builtin_methods().get("area.gpt_mesh").measure(s, {});
  EXPECT_DOUBLE_EQ(m.values.at(Trait::LeafArea), r.leaf_area);
  EXPECT_EQ(m.details.at("triangles"), static_cast<double>(r.mesh.faces.size()));
  EXPECT_EQ(m.details.at("meshed_points"), static_cast<double>(r.mesh.vertices.size()));
  EXPECT_EQ(m.details.at("input_points"), 6000.0);
  EXPECT_EQ(m.details.at("unmeshed_points"), static_cast<double>(r.unmeshed));
  EXPECT_EQ(m.details.at("voxel_m"), r.voxel);
  EXPECT_EQ(m.details.at("mls_radius_m"), r.mls_radius);
  EXPECT_EQ(m.details.at("search_radius_m"), r.search_radius);
  EXPECT_GT(r.voxel, 0.0);
  ASSERT_EQ(m.notes.size(), 1u);
  EXPECT_EQ(m.notes[0], "gpt: normals estimated");  // voxel centroids have no sensor normals
}
