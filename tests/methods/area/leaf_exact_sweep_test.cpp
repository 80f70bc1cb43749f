// The leaf area and perimeter methods side by side (area.gpt_mesh,
// perimeter.boundary_edges, area.projection_2d, area.facet_delaunay,
// area.boundary_polygon) on cases with analytic answers: grids where the
// result is exact, random samples of a flat disk and ellipse (pi a b,
// 4 a E(e)), an ellipse bent developably (area kept; its shadow
// 2 pi a b J1(k) / k, k = a / R), a spherical cap (2 pi R h; its shadow
// pi (2 R h - h^2)) and a leaf scanned from both sides (two layers 0.3 mm
// apart: the trait is one-sided). Degenerate inputs throw tb::Error, and
// the harness names the method. Each method's own cases are in its test
// (gpt_mesh_test.cpp, projection_2d_test.cpp, facet_delaunay_test.cpp,
// tests/methods/perimeter/boundary_edges_test.cpp); the sweeps over noise
// and density in leaf_noise_density_sweep_test.cpp.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "harness/run.hpp"
#include "methods/area/boundary_polygon.hpp"
#include "methods/area/facet_delaunay.hpp"
#include "methods/area/gpt_mesh.hpp"
#include "methods/area/projection_2d.hpp"
#include "methods/lw/boundary_polygon.hpp"
#include "methods/perimeter/boundary_edges.hpp"
#include "support/area_shapes.hpp"
#include "support/errors.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;
using namespace tb::test;

namespace {

constexpr double kPi = std::numbers::pi;

GptMeshOptions raw_gpt() {
  GptMeshOptions o;
  o.voxel_spacings = 0;  // the cloud as given: no down-sampling,
  o.mls_spacings = 0;    // no smoothing
  return o;
}

}  // namespace

// --- exact point sets -----------------------------------------------------

// A 2 x 1 cm grid of 1 mm pitch, tilted: the outline of projection_2d and
// the one facet's Delaunay triangulation are the rectangle itself, area
// 2e-4 m^2 and perimeter 0.06 m, to rounding (the facet's rotated hull
// points are collinear only to rounding: slivers of no area along the sides
// have long sides and are dropped, which changes nothing).
// GPT (raw: a grid needs neither down-sampling nor smoothing) meshes the
// rectangle with the right boundary, but a grid's four cocircular points
// per square make PCL's GPT lay a few overlapping triangles (412 faces where
// a triangulation has 400): a little above the area, never below; with a
// 10-spacing radius it was +70 % (the reason the default is 3).
// boundary_polygon starts at the single point of least length coordinate
// (Alg. 4), which on a rectangle need not be a corner: it cuts the corners
// within the first and last strips (4 mm: sparse-cloud widening), at most
// one strip x half the width each, 2e-5 m^2 per end.
TEST(AreaExact, TiltedGridRectangle) {
  const PointCloud c = grid(21, 11, 0.001);
  const double A = 2e-4, P = 0.06;
  const auto e = perimeter_boundary_edges(c, raw_gpt());
  EXPECT_GE(e.gpt.leaf_area, A - 1e-12);
  EXPECT_LT(e.gpt.leaf_area, 1.01 * A);
  EXPECT_EQ(e.gpt.unmeshed, 0u);
  EXPECT_NEAR(e.leaf_perimeter, P, 1e-8);  // GPT's vertices went through PCL's floats
  EXPECT_EQ(e.boundary.loop_lengths.size(), 1u);
  const auto p = area_projection_2d(c);
  EXPECT_NEAR(p.leaf_area, A, 1e-15);
  EXPECT_NEAR(p.outline_perimeter, P, 1e-12);
  EXPECT_NEAR(p.triangle_area, A, 1e-15);
  const auto f = area_facet_delaunay(c);
  EXPECT_EQ(f.facets.size(), 1u);
  EXPECT_NEAR(f.leaf_area, A, 1e-15);
  const auto bp = area_boundary_polygon(c);
  EXPECT_NEAR(bp.strip_width, 0.004, 1e-9);
  EXPECT_LE(bp.leaf_area, A + 1e-15);
  EXPECT_GE(bp.leaf_area, A - 2 * 2e-5);
}

// Three points: the facet method's one facet is their triangle, and
// projection_2d with a given alpha radius the same.
TEST(AreaExact, ThreeAndFourPoints) {
  PointCloud tri;
  const Eigen::Matrix3d rot = tilt();
  tri.points = {rot * Vec3(0, 0, 0), rot * Vec3(0.01, 0, 0), rot * Vec3(0, 0.005, 0)};
  EXPECT_NEAR(area_facet_delaunay(tri).leaf_area, 2.5e-5, 1e-18);
  PointCloud square = tri;
  square.points.push_back(rot * Vec3(0.01, 0.005, 0));
  Projection2dOptions o;
  o.alpha_radius = 1.0;
  EXPECT_NEAR(area_projection_2d(square, o).leaf_area, 5e-5, 1e-18);
}

// --- flat leaves ------------------------------------------------------------

// Random uniform samples (20 000 points, spacing s = sqrt(A / n) = 0.62 mm
// on the 7 x 3.5 cm ellipse; 0.89 mm on the 5 cm disk). Every method reads
// inside the margin, so every one is low, by different amounts:
//  - projection_2d: the alpha outline runs through the outermost points, a
//    mean gap of about s / 2 inside the margin (less: the outline takes the
//    outermost), -P s / (4 A) ~ -1 %;
//  - facet_delaunay: each facet's hull is inset the same, and the facets'
//    seams and the triangles dropped with a side >= 3 x median lose more:
//    -2 to -4 %;
//  - gpt_mesh: the voxel centroids (2 spacings) sit inside the margin
//    by about a quarter voxel, the mesh through them: about -1.5 %;
//  - boundary_polygon: strip extremes short of the margin by 1 / (rho t):
//    about -1 %.
// Perimeter (boundary edges of the GPT mesh): the margin polyline zigzags
// through the outermost voxel centroids (longer) and cuts corners (shorter);
// rims of the few holes GPT leaves add to it: within 8 %.
TEST(AreaExact, FlatDiskAndEllipse) {
  struct Case {
    double a, b;
  };
  for (const Case& k : {Case{0.05, 0.05}, Case{0.07, 0.035}}) {
    const Sample s = make_ellipse_leaf(ellipse_spec(k.a, k.b, INFINITY, 20000), "flat");
    const double A = kPi * k.a * k.b, P = ellipse_perimeter(k.a, k.b);
    ASSERT_DOUBLE_EQ(s.truth.at(Trait::LeafArea), A);
    const double g = rel(area_gpt_mesh(s.cloud).leaf_area, A);
    const double e = rel(perimeter_boundary_edges(s.cloud).leaf_perimeter, P);
    const double p = rel(area_projection_2d(s.cloud).leaf_area, A);
    const double f = rel(area_facet_delaunay(s.cloud).leaf_area, A);
    const double bp = rel(area_boundary_polygon(s.cloud).leaf_area, A);
    std::printf("[area flat %.0fx%.0f mm] gpt %+.2f%%, perimeter %+.2f%%, projection %+.2f%%, facet %+.2f%%, "
                "boundary polygon %+.2f%%\n",
                2e3 * k.a, 2e3 * k.b, 100 * g, 100 * e, 100 * p, 100 * f, 100 * bp);
    EXPECT_LT(g, 0.0);
    EXPECT_GT(g, -0.02);
    EXPECT_LT(std::abs(e), 0.08);
    EXPECT_LT(p, 0.0);
    EXPECT_GT(p, -0.02);
    EXPECT_LT(f, 0.0);
    EXPECT_GT(f, -0.04);
    EXPECT_LT(bp, 0.0);
    EXPECT_GT(bp, -0.02);
  }
}

// --- curved leaves ----------------------------------------------------------

// The 7 x 3.5 cm ellipse bent along its midrib onto R = 0.1 m (k = a / R =
// 0.7): its area is still pi a b, its shadow on the mean plane (the normal
// at its centre) 2 pi a b J1(k) / k = 0.940 pi a b.
//  - projection_2d under-reads by that factor, plus its margin inset:
//    within 1.5 % of the shadow, and below it;
//  - gpt_mesh and boundary_polygon (strips across the bend) follow the
//    surface: as on the flat leaf;
//  - facet_delaunay projects each facet on its own plane: a facet whose
//    normals spread +-theta (23 deg) loses about theta^2 / 6 = 2.7 % at
//    most; measured -4 % with the inset, above the shadow's -6 %.
TEST(AreaExact, BentEllipseKeepsItsAreaProjectionSeesItsShadow) {
  const double a = 0.07, b = 0.035, R = 0.1, A = kPi * a * b;
  const double shadow = 2 * A * std::cyl_bessel_j(1.0, a / R) / (a / R);
  EXPECT_NEAR(shadow / A, 0.940, 0.001);
  const Sample s = make_ellipse_leaf(ellipse_spec(a, b, R, 20000), "bent");
  const double g = rel(area_gpt_mesh(s.cloud).leaf_area, A);
  const auto proj = area_projection_2d(s.cloud);
  const double p = rel(proj.leaf_area, shadow);
  const double f = rel(area_facet_delaunay(s.cloud).leaf_area, A);
  const double bp = rel(area_boundary_polygon(s.cloud).leaf_area, A);
  std::printf("[area bent R = 0.1 m] gpt %+.2f%%, projection %+.2f%% of the shadow (%+.2f%% of the area), facet "
              "%+.2f%%, boundary polygon %+.2f%%\n",
              100 * g, 100 * p, 100 * rel(proj.leaf_area, A), 100 * f, 100 * bp);
  EXPECT_GT(g, -0.02);
  EXPECT_LT(g, 0.005);
  EXPECT_LT(p, 0.0);
  EXPECT_GT(p, -0.015);
  EXPECT_LT(f, 0.0);
  EXPECT_GT(f, -0.05);
  EXPECT_GT(f * A, shadow - A);  // facets beat the single projection
  EXPECT_LT(bp, 0.0);
  EXPECT_GT(bp, -0.02);
}

// A spherical cap, R = 0.1 m, h = 0.02 m: area 2 pi R h = 0.01257 m^2,
// shadow pi (2 R h - h^2) = 0.9 x the area (rim radius 6 cm, 37 deg from
// the pole). 20 000 points.
//  - gpt_mesh follows the dome: as flat, within 2 %;
//  - projection_2d sees the shadow: within 1.5 % below it;
//  - facet_delaunay: facets of +-23 deg normal spread, each projected on
//    its own plane: between the shadow and the area;
//  - boundary_polygon: every strip's extremes lie on the rim circle, so the
//    quads span the rim's plane: the shadow, -10 %, not the dome.
TEST(AreaExact, SphericalCap) {
  const double R = 0.1, h = 0.02, A = 2 * kPi * R * h, shadow = kPi * (2 * R * h - h * h);
  const PointCloud c = spherical_cap(R, h, 20000, 5);
  const double g = rel(area_gpt_mesh(c).leaf_area, A);
  const double p = rel(area_projection_2d(c).leaf_area, shadow);
  const auto fd = area_facet_delaunay(c);
  const double f = rel(fd.leaf_area, A);
  const double bp = rel(area_boundary_polygon(c).leaf_area, shadow);
  std::printf("[area cap] gpt %+.2f%%, projection %+.2f%% of the shadow, facet %+.2f%% (%zu facets), boundary "
              "polygon %+.2f%% of the shadow\n",
              100 * g, 100 * p, 100 * f, fd.facets.size(), 100 * bp);
  EXPECT_GT(g, -0.02);
  EXPECT_LT(g, 0.005);
  EXPECT_LT(p, 0.0);
  EXPECT_GT(p, -0.015);
  EXPECT_LT(fd.leaf_area, A);
  EXPECT_GT(fd.leaf_area, shadow);
  EXPECT_LT(bp, 0.0);
  EXPECT_GT(bp, -0.02);
}

// --- trait honesty: a leaf scanned from both sides --------------------------

// Two layers 0.3 mm apart, 10 000 points each, flat and bent. The trait is
// one-sided (pi a b).
//  - gpt_mesh (defaults): the MLS smoothing (6 spacings, ~5 mm) fits one
//    surface through both layers and projects them onto it: one-sided,
//    within 3 %. Raw (no down-sampling, no smoothing) it zigzags between the
//    layers: above one-sided (+16 % here; with a 10-spacing radius +57 % at
//    25 000 a side, +170 % 1 mm apart), neither once nor twice;
//  - projection_2d: one shadow, one-sided;
//  - facet_delaunay: both layers fall in the same facets (within sigma1 and
//    theta of the seed) and are projected onto one plane: one-sided;
//  - boundary_polygon: the lateral extremes of two layers are those of one:
//    one-sided.
// None of them counts the leaf twice at this gap.
TEST(AreaExact, TwoLayerLeafIsCountedOnce) {
  const double a = 0.07, b = 0.035, A = kPi * a * b, gap = 0.0003;
  for (double R : {double(INFINITY), 0.12}) {
    const PointCloud c = two_layers(ellipse_spec(a, b, R, 10000), gap);
    const double shadow = std::isfinite(R) ? 2 * A * std::cyl_bessel_j(1.0, a / R) / (a / R) : A;
    const double g = rel(area_gpt_mesh(c).leaf_area, A);
    const double graw = rel(area_gpt_mesh(c, raw_gpt()).leaf_area, A);
    const double p = rel(area_projection_2d(c).leaf_area, shadow);
    const double f = rel(area_facet_delaunay(c).leaf_area, A);
    const double bp = rel(area_boundary_polygon(c).leaf_area, A);
    const double e = rel(perimeter_boundary_edges(c).leaf_perimeter, ellipse_perimeter(a, b));
    std::printf("[area two layers, R %g] gpt %+.2f%% (raw %+.2f%%), perimeter %+.2f%%, projection %+.2f%% of the "
                "shadow, facet %+.2f%%, boundary polygon %+.2f%%\n",
                R, 100 * g, 100 * graw, 100 * e, 100 * p, 100 * f, 100 * bp);
    EXPECT_LT(std::abs(g), 0.03) << R;
    EXPECT_GT(graw, 0.10) << R;
    EXPECT_LT(std::abs(e), 0.10) << R;
    EXPECT_LT(p, 0.0) << R;
    EXPECT_GT(p, -0.02) << R;
    EXPECT_LT(f, 0.0) << R;
    EXPECT_GT(f, -0.05) << R;
    EXPECT_LT(std::abs(bp), 0.02) << R;
  }
}

// --- errors -----------------------------------------------------------------

namespace {

struct Named {
  std::string id;
  std::function<void(const PointCloud&)> run;
};

std::vector<Named> every_method() {
  return {
      {"area.gpt_mesh", [](const PointCloud& c) { (void)area_gpt_mesh(c); }},
      {"perimeter.boundary_edges", [](const PointCloud& c) { (void)perimeter_boundary_edges(c); }},
      {"area.projection_2d", [](const PointCloud& c) { (void)area_projection_2d(c); }},
      {"area.facet_delaunay", [](const PointCloud& c) { (void)area_facet_delaunay(c); }},
      {"area.boundary_polygon", [](const PointCloud& c) { (void)area_boundary_polygon(c); }},
  };
}

bool names(const std::string& message, const std::string& id) { return message.rfind(id + ": ", 0) == 0; }

}  // namespace

TEST(AreaExact, DegenerateInputsThrowNamingTheMethod) {
  PointCloud two, collinear, coincident, empty;
  two.points = {{0, 0, 0}, {0.01, 0, 0}};
  for (int i = 0; i < 100; ++i) collinear.points.emplace_back(0.001 * i, 0.002 * i, -0.0005 * i);
  coincident.points.assign(50, Vec3(0.1, 0.2, 0.3));
  // The free function's message names the method (the shared PCA frame is
  // told whose it is), and so does what a user reads: run_one, the
  // harness's call of the catalogue entry.
  for (const auto& m : every_method()) {
    for (const PointCloud* c : {&empty, &two, &collinear, &coincident}) {
      const std::string msg = message_of([&] { m.run(*c); });
      EXPECT_TRUE(names(msg, m.id)) << m.id << " on " << c->size() << " points: " << msg;
      Sample s;
      s.cloud = *c;
      const MethodOutcome run = run_one(builtin_methods().get(m.id), s, {});
      EXPECT_FALSE(run.ok) << m.id;
      EXPECT_TRUE(names(run.error, m.id)) << m.id << " on " << c->size() << " points: " << run.error;
    }
  }
  // Too few for a spacing estimate (GPT, projection without a radius).
  PointCloud five = grid(5, 1, 0.001);
  five.points.push_back(Vec3(0.3, -0.19, 1.1));
  EXPECT_EQ(message_of([&] { (void)area_gpt_mesh(five); }),
            "area.gpt_mesh: need at least 9 points to estimate the point spacing, got 6");
  EXPECT_EQ(message_of([&] { (void)area_projection_2d(five); }),
            "area.projection_2d: need at least 9 points to estimate the point spacing, got 6");
  EXPECT_EQ(message_of([&] { (void)perimeter_boundary_edges(five); }),
            "perimeter.boundary_edges: need at least 9 points to estimate the point spacing, got 6");
  // Voxels larger than the leaf leave one point.
  GptMeshOptions huge;
  huge.voxel_size = 0.5;
  EXPECT_EQ(message_of([&] { (void)area_gpt_mesh(grid(20, 20, 0.001), huge); }),
            "area.gpt_mesh: voxel down-sampling (0.5 m) left 1 of 400 points, fewer than 9");
}

// area.boundary_polygon's options are lw.boundary_polygon's
// (methods/lw/boundary_polygon.hpp).
TEST(AreaExact, BoundaryPolygonBadOptionsThrowNamingTheMethodAndValue) {
  const PointCloud c = grid(21, 11, 0.001);
  BoundaryPolygonOptions b;
  b.strip_width = 0;
  EXPECT_EQ(message_of([&] { (void)area_boundary_polygon(c, b); }),
            "option strip_width = 0 is outside its valid range [1e-05, 1]");
  b = {};
  b.min_strip_spacings = -1;
  EXPECT_EQ(message_of([&] { (void)area_boundary_polygon(c, b); }),
            "option min_strip_spacings = -1 is outside its valid range [0, 100]");
}

// --- registration -----------------------------------------------------------

// The five leaf-level ids of methods.md are registered with their traits,
// and the registry's adapter gives the free function's value.
TEST(AreaExact, RegistryAdaptersMatchTheFreeFunctions) {
  const auto& reg = builtin_methods();
  const Sample s = make_ellipse_leaf(ellipse_spec(0.06, 0.03, 0.15, 6000), "leaf");
  struct Expect {
    const char* id;
    Trait trait;
    double value;
  };
  const std::vector<Expect> expected = {
      {"area.gpt_mesh", Trait::LeafArea, area_gpt_mesh(s.cloud).leaf_area},
      {"perimeter.boundary_edges", Trait::LeafPerimeter, perimeter_boundary_edges(s.cloud).leaf_perimeter},
      {"area.projection_2d", Trait::LeafArea, area_projection_2d(s.cloud).leaf_area},
      {"area.facet_delaunay", Trait::LeafArea, area_facet_delaunay(s.cloud).leaf_area},
      {"area.boundary_polygon", Trait::LeafArea, lw_boundary_polygon(s.cloud).leaf_area},
  };
  for (const auto& e : expected) {
    const Method* m = reg.find(e.id);
    ASSERT_NE(m, nullptr) << e.id;
    EXPECT_EQ(m->level, Level::Leaf) << e.id;
    ASSERT_EQ(m->traits, std::vector<Trait>{e.trait}) << e.id;
    EXPECT_FALSE(m->citation.section.empty()) << e.id;
    EXPECT_TRUE(m->deterministic) << e.id;
    const Measurement out = m->measure(s, MethodCall{});
    EXPECT_DOUBLE_EQ(out.values.at(e.trait), e.value) << e.id;
    // Same sample, same value (deterministic, also under TBB).
    EXPECT_DOUBLE_EQ(m->measure(s, MethodCall{}).values.at(e.trait), e.value) << e.id;
  }
  MethodCall bad;
  bad.settings["lambda"] = "0.5";
  EXPECT_THROW((void)reg.get("area.facet_delaunay").measure(s, bad), Error);
}
