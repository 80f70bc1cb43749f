// area.facet_delaunay (methods/area/facet_delaunay.hpp): Rodrigues'
// rotation (eq. 2-4), the method's parameters (AreaFacetSweep, mvs-
// ornamentals III-D-3, Fig. 16-18), options checked against their table,
// and the catalogue entry's details. The analytic cases it shares with the
// other leaf methods are in leaf_exact_sweep_test.cpp.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>

#include "core/random.hpp"
#include "harness/run.hpp"
#include "methods/area/facet_delaunay.hpp"
#include "support/area_shapes.hpp"
#include "support/errors.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;
using namespace tb::test;

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

TEST(AreaFacetDelaunay, RodriguesTurnsTheNormalOntoZ) {
  Rng rng(3);
  for (int k = 0; k < 20; ++k) {
    const Vec3 p = Vec3(rng.normal(0, 1), rng.normal(0, 1), rng.normal(0, 1)).normalized();
    const Eigen::Matrix3d R = rodrigues_rotation(p, Vec3::UnitZ());
    EXPECT_LT((R * p - Vec3::UnitZ()).norm(), 1e-12);
    EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  }
  EXPECT_LT((rodrigues_rotation(Vec3::UnitZ(), Vec3::UnitZ()) - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  const Eigen::Matrix3d half = rodrigues_rotation(-Vec3::UnitZ(), Vec3::UnitZ());
  EXPECT_LT((half * -Vec3::UnitZ() - Vec3::UnitZ()).norm(), 1e-12);
  EXPECT_NEAR(half.determinant(), 1.0, 1e-12);
}

// The facet method's parameters on the bent 20 000-point leaf (mvs-
// ornamentals III-D-3, Fig. 16-18):
//  - lambda (Fig. 18, [2, 10]; 3.0 best there): fewer triangles dropped as
//    it grows, so the area grows monotonically; on a clean synthetic leaf
//    there are no noise triangles to drop, so larger lambda is closer here
//    (Fig. 18's optimum at 3.0 comes from real margins' outliers);
//  - r (Fig. 16-17): fewer facets as it grows; more facets lose more area
//    at their seams than they gain in flatness: 61 facets at r = 1 cm on
//    this 14 cm leaf lose 10 %, 3 facets at 6.7 cm 4 % (the paper: accuracy
//    falls above 250 facets, on larger leaves);
//  - K: the neighbourhood of the normals; little effect on a clean leaf;
//  - the local k-means refinement (ours in detail): compact facets.
TEST(AreaFacetSweep, LambdaRadiusNeighboursRefinement) {
  const double A = kPi * kSweepA * kSweepB;
  const Sample s = sweep_leaf(20000, 0.0, 0.12);
  std::printf("[facet sweep] lambda: area %%, dropped triangles\n");
  double last = 0;
  for (double lambda : {2.0, 3.0, 5.0, 10.0}) {
    FacetDelaunayOptions o;
    o.lambda = lambda;
    const auto r = area_facet_delaunay(s.cloud, o);
    std::printf("  %4.1f: %+6.2f %zu\n", lambda, 100 * rel(r.leaf_area, A), r.dropped);
    EXPECT_GT(r.leaf_area, last) << lambda;
    EXPECT_LT(r.leaf_area, A) << lambda;
    last = r.leaf_area;
  }
  std::printf("[facet sweep] r (m): facets, area %%\n");
  std::size_t last_facets = SIZE_MAX;
  double many_facets = 0, few_facets = 0;
  for (double radius : {0.01, 0.027, 0.067, 0.18}) {
    FacetDelaunayOptions o;
    o.facet_radius = radius;
    const auto r = area_facet_delaunay(s.cloud, o);
    std::printf("  %5.3f: %4zu %+6.2f\n", radius, r.facets.size(), 100 * rel(r.leaf_area, A));
    EXPECT_LE(r.facets.size(), last_facets) << radius;
    EXPECT_GT(r.leaf_area, 0.85 * A) << radius;
    EXPECT_LT(r.leaf_area, A) << radius;
    if (radius == 0.01) many_facets = r.leaf_area;
    if (radius == 0.067) few_facets = r.leaf_area;
    last_facets = r.facets.size();
  }
  EXPECT_LT(many_facets, few_facets - 0.03 * A);
  std::printf("[facet sweep] K: facets, area %%; k-means rounds 0 vs 5\n");
  for (int k : {100, 150, 200}) {
    FacetDelaunayOptions o;
    o.neighbours = k;
    const auto r = area_facet_delaunay(s.cloud, o);
    std::printf("  K %3d: %4zu %+6.2f\n", k, r.facets.size(), 100 * rel(r.leaf_area, A));
    EXPECT_GT(r.leaf_area, 0.93 * A) << k;
  }
  for (int rounds : {0, 5}) {
    FacetDelaunayOptions o;
    o.kmeans_iterations = rounds;
    const auto r = area_facet_delaunay(s.cloud, o);
    std::printf("  k-means %d: %4zu facets %+6.2f\n", rounds, r.facets.size(), 100 * rel(r.leaf_area, A));
    EXPECT_GT(r.leaf_area, 0.93 * A) << rounds;
  }
}

TEST(AreaFacetDelaunay, BadOptionsThrowNamingTheValue) {
  const PointCloud c = grid(21, 11, 0.001);
  FacetDelaunayOptions f;
  f.lambda = 0.5;
  EXPECT_EQ(message_of([&] { (void)area_facet_delaunay(c, f); }),
            "option lambda = 0.5 is outside its valid range [1, 1000]");
  f = {};
  f.neighbours = 2;
  EXPECT_EQ(message_of([&] { (void)area_facet_delaunay(c, f); }),
            "option neighbours = 2 is outside its valid range [3, 1000]");
  f = {};
  f.normal_angle_deg = 0;  // theta: an open bound
  EXPECT_EQ(message_of([&] { (void)area_facet_delaunay(c, f); }),
            "option normal_angle_deg = 0 is outside its valid range (0, 90]");
  Sample s;
  s.cloud = c;
  const Method& m = builtin_methods().get("area.facet_delaunay");
  EXPECT_EQ(run_one(m, s, {.settings = {{"neighbours", "2"}}}).error,
            "area.facet_delaunay: option neighbours = 2 is outside its valid range [3, 1000]");
  EXPECT_EQ(run_one(m, s, {.settings = {{"normal_angle_deg", "0"}}}).error,
            "area.facet_delaunay: option normal_angle_deg = 0 is outside its valid range (0, 90]");
}

// The catalogue entry's typed extras are the free function's.
TEST(AreaFacetDelaunay, CatalogueEntryReportsTheFacetsInItsDetails) {
  const Sample s = make_ellipse_leaf(ellipse_spec(0.06, 0.03, 0.15, 6000), "leaf");
  const auto r = area_facet_delaunay(s.cloud);
  const Measurement m = builtin_methods().get("area.facet_delaunay").measure(s, {});
  EXPECT_DOUBLE_EQ(m.values.at(Trait::LeafArea), r.leaf_area);
  EXPECT_EQ(m.details.at("facets"), static_cast<double>(r.facets.size()));
  EXPECT_EQ(m.details.at("triangles"), static_cast<double>(r.triangles));
  EXPECT_EQ(m.details.at("dropped_triangles"), static_cast<double>(r.dropped));
  EXPECT_EQ(m.details.at("kmeans_rounds"), static_cast<double>(r.kmeans_rounds));
  EXPECT_GE(r.facets.size(), 1u);
}
