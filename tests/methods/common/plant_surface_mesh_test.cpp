// The leaf mesh of lettuce-kinect 2.4.2 (methods/common/plant_surface_mesh.hpp),
// step by step: the down-sampling against a brute-force pair check, the
// minimum-enclosing-ball triangles against a brute-force enumeration of every
// triple, and the mesh the filters leave (short edges, a consistently
// oriented manifold, nothing but candidates and three-edge fills), then the
// option checks. The areas it gives are tested in
// tests/methods/area/mesh_total_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <vector>

#include "core/error.hpp"
#include "core/random.hpp"
#include "harness/run.hpp"
#include "methods/common/plant_surface_mesh.hpp"
#include "support/errors.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

// A noisy, doubly curved patch: z = 0.3 (x² - y²) / 0.05 + noise, points in
// a square of side `side` (m).
std::vector<Vec3> saddle_patch(std::size_t n, double side, double noise, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec3> p;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = rng.uniform(-side / 2, side / 2), y = rng.uniform(-side / 2, side / 2);
    p.emplace_back(x, y, 0.3 * (x * x - y * y) / 0.05 + rng.normal(0.0, noise));
  }
  return p;
}

// The minimum enclosing ball of a triangle, written out independently of
// plant_surface_mesh.cpp: the diametral ball of the longest edge when the
// opposite angle is 90° or more, else the circumscribed ball (centre in the
// plane).
std::pair<Vec3, double> enclosing_ball(const Vec3& a, const Vec3& b, const Vec3& c) {
  const std::array<Vec3, 3> v{a, b, c};
  for (int k = 0; k < 3; ++k) {
    const Vec3 &p = v[k], &q = v[(k + 1) % 3], &r = v[(k + 2) % 3];
    if ((q - p).dot(r - p) <= 0) return {0.5 * (q + r), 0.25 * (q - r).squaredNorm()};
  }
  // Barycentric circumcentre.
  const double la = (b - c).squaredNorm(), lb = (c - a).squaredNorm(), lc = (a - b).squaredNorm();
  const double wa = la * (lb + lc - la), wb = lb * (lc + la - lb), wc = lc * (la + lb - lc);
  const Vec3 o = (wa * a + wb * b + wc * c) / (wa + wb + wc);
  return {o, (o - a).squaredNorm()};
}

std::vector<std::array<std::uint32_t, 3>> brute_force_min_ball_triangles(const std::vector<Vec3>& p, double max_edge) {
  std::vector<std::array<std::uint32_t, 3>> out;
  const double e2 = max_edge * max_edge;
  const auto n = static_cast<std::uint32_t>(p.size());
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j) {
      if ((p[i] - p[j]).squaredNorm() >= e2) continue;
      for (std::uint32_t k = j + 1; k < n; ++k) {
        if ((p[i] - p[k]).squaredNorm() >= e2 || (p[j] - p[k]).squaredNorm() >= e2) continue;
        const auto [o, r2] = enclosing_ball(p[i], p[j], p[k]);
        bool empty = true;
        for (std::uint32_t m = 0; m < n && empty; ++m)
          if (m != i && m != j && m != k && (p[m] - o).squaredNorm() < r2 * (1 - 1e-9)) empty = false;
        if (empty) out.push_back({i, j, k});
      }
    }
  return out;
}

}  // namespace

// Step 1: no two merged points closer than PointSpacing (every pair checked),
// the same points whatever order the scan lists them in (Morton order first),
// and one point per 1.86 s² of surface (measured; a hexagonal packing at
// distance s would need 0.87 s², random sequential adsorption of disks of
// diameter s jams at 1.44 s²): merging centroids leaves gaps between s and
// 1.65 s.
TEST(PlantSurfaceMesh, MergedPointsAreSpacingApartInAnyInputOrder) {
  const auto pts = saddle_patch(20000, 0.06, 0.0003, 3);
  const double s = 0.002;
  std::size_t rounds = 0;
  const auto merged = merge_close_points(pts, s, &rounds);
  EXPECT_GE(rounds, 1u);
  for (std::size_t i = 0; i < merged.size(); ++i)
    for (std::size_t j = i + 1; j < merged.size(); ++j)
      ASSERT_GE((merged[i] - merged[j]).norm(), s) << i << " " << j;
  const double area = 0.06 * 0.06;  // the patch is nearly flat (slopes < 0.4)
  EXPECT_NEAR(area / static_cast<double>(merged.size()) / (s * s), 1.86, 0.1);

  auto shuffled = pts;
  Rng rng(9);
  for (std::size_t i = shuffled.size() - 1; i > 0; --i) std::swap(shuffled[i], shuffled[rng.below(i + 1)]);
  const auto again = merge_close_points(shuffled, s);
  ASSERT_EQ(again.size(), merged.size());
  auto key = [](const Vec3& v) { return std::array<double, 3>{v.x(), v.y(), v.z()}; };
  std::set<std::array<double, 3>> a, b;
  for (const auto& v : merged) a.insert(key(v));
  for (const auto& v : again) b.insert(key(v));
  EXPECT_EQ(a, b);
  EXPECT_EQ(message_of([&] { (void)merge_close_points(pts, 0.0); }),
            "merge_close_points: spacing must be > 0 m, got 0");
}

// Step 2 is the paper's definition taken literally: every triangle with all
// edges < TriEdgeLength whose minimum enclosing ball holds no other point.
// Against every triple of 160 points on a noisy saddle (so that the 3-D
// Delaunay path, the obtuse pair test and the non-Delaunay obtuse triangles
// all occur), and on a flat set (the 2-D Delaunay path).
TEST(PlantSurfaceMesh, MinBallTrianglesAreExactlyTheBruteForceSet) {
  for (const double noise : {0.0, 0.0008}) {
    auto pts = saddle_patch(160, 0.03, noise, 5);
    if (noise == 0.0)
      for (auto& p : pts) p.z() = 0.0;  // flat: CGAL sees dimension 2
    const auto fast = min_ball_triangles(pts, 0.008);
    auto slow = brute_force_min_ball_triangles(pts, 0.008);
    std::sort(slow.begin(), slow.end());
    EXPECT_GT(slow.size(), 150u) << noise;
    EXPECT_EQ(fast, slow) << "noise " << noise;
  }
  EXPECT_TRUE(min_ball_triangles(std::vector<Vec3>{Vec3::Zero(), Vec3::UnitX()}, 0.01).empty());
}

// After the filters: every edge shorter than TriEdgeLength, no edge with more
// than two triangles, every directed edge once (one orientation per
// component), no triangle twice; and every triangle is a step-2 candidate
// (empty minimum enclosing ball among the merged points) except the
// three-edge fills.
TEST(PlantSurfaceMesh, FilteredMeshIsAnOrientedManifoldOfCandidates) {
  EllipseLeafSpec e;
  e.semi_length = 0.08;
  e.semi_width = 0.04;
  e.bend_radius = 0.08;
  e.inclination_deg = 30;
  e.points = 30000;
  e.noise_sd = 0.0005;
  const auto leaf = make_ellipse_leaf(e, "leaf");
  PlantMeshOptions o;
  o.boundary_smooth_radius = 0;  // smoothing moves vertices off the merged points
  const auto pm = plant_mesh(leaf.cloud.points, o, "test");
  const auto& m = pm.mesh;
  ASSERT_GT(m.faces.size(), 1000u);
  std::map<std::pair<int, int>, int> directed, undirected;
  std::set<std::array<int, 3>> seen;
  for (const auto& f : m.faces) {
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      EXPECT_LT((m.vertices[a] - m.vertices[b]).norm(), o.tri_edge_length);
      ++directed[{a, b}];
      ++undirected[{std::min(a, b), std::max(a, b)}];
    }
    auto s = f;
    std::sort(s.begin(), s.end());
    EXPECT_TRUE(seen.insert(s).second);
  }
  for (const auto& [e2, n] : directed) EXPECT_EQ(n, 1);
  for (const auto& [e2, n] : undirected) EXPECT_LE(n, 2);

  const auto merged = merge_close_points(leaf.cloud.points, o.point_spacing);
  std::size_t not_candidates = 0;
  for (const auto& f : m.faces) {
    const auto [c, r2] = enclosing_ball(m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]);
    for (const auto& p : merged)
      if ((p - c).squaredNorm() < r2 * (1 - 1e-9) && (p - m.vertices[f[0]]).squaredNorm() > 0 &&
          (p - m.vertices[f[1]]).squaredNorm() > 0 && (p - m.vertices[f[2]]).squaredNorm() > 0) {
        ++not_candidates;
        break;
      }
  }
  EXPECT_LE(not_candidates, pm.stats.holes_filled);
  EXPECT_EQ(pm.stats.merged_points, merged.size());
  EXPECT_EQ(pm.stats.components, 1u);
}

// The options' table checks a filled-in struct (plant_mesh does, first);
// what a user reads for a --set value names the method.
TEST(PlantSurfaceMesh, OptionsOutOfRangeNameTheFieldAndTheValue) {
  auto err = [](auto set) {
    PlantMeshOptions o;
    set(o);
    return message_of([&] { PlantMeshOptions::table().check(o); });
  };
  EXPECT_EQ(err([](auto& o) { o.point_spacing = 0; }),
            "option point_spacing = 0 is outside its valid range [1e-05, 0.05]");
  EXPECT_EQ(err([](auto& o) { o.tri_edge_length = 0.5; }),
            "option tri_edge_length = 0.5 is outside its valid range [1e-05, 0.2]");
  EXPECT_EQ(err([](auto& o) { o.boundary_smooth_radius = -1; }),
            "option boundary_smooth_radius = -1 is outside its valid range [0, 0.2]");
  EXPECT_EQ(err([](auto& o) { o.perpendicular_deg = 91; }),
            "option perpendicular_deg = 91 is outside its valid range [0, 90]");
  EXPECT_EQ(err([](auto& o) { o.normal_neighbours = 2; }),
            "option normal_neighbours = 2 is outside its valid range [5, 100]");
  EXPECT_EQ(err([](auto& o) { o.overlap_fold_deg = std::nan(""); }),
            "option overlap_fold_deg = nan is outside its valid range [0, 90]");
  EXPECT_EQ(err([](auto& o) { o.min_component_area = 2; }),
            "option min_component_area = 2 is outside its valid range [0, 1]");
  EXPECT_EQ(err([](auto& o) { o.max_hole_edges = 4; }), "option max_hole_edges = 4 is outside its valid range [0, 3]");
  EXPECT_EQ(err([](auto&) {}), "no error");
  PlantMeshOptions bad;
  bad.point_spacing = 0;
  const std::vector<Vec3> three = {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  EXPECT_EQ(message_of([&] { (void)plant_mesh(three, bad, "area.mesh_total"); }),
            "option point_spacing = 0 is outside its valid range [1e-05, 0.05]");
  Sample s;
  s.cloud.points = three;
  EXPECT_EQ(run_one(builtin_methods().get("area.mesh_total"), s, {.settings = {{"point_spacing", "0"}}}).error,
            "area.mesh_total: option point_spacing = 0 is outside its valid range [1e-05, 0.05]");
}
