// lw.geodesic_dijkstra (eggplant-lw 2.2): exact cases on lattice leaves
// (checked for lw.geodesic_astar alike), the bounds on sampled leaves,
// degenerate input, fragments, the options and catalogue entries of the
// three geodesic methods. A* against Dijkstra is in geodesic_astar_test.cpp,
// the noise zigzag and the choice of k in geodesic_sweep_test.cpp, the
// smoothing's building blocks in tests/methods/common/geodesic_paths_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/random.hpp"
#include "methods/lw/geodesic_astar.hpp"
#include "methods/lw/geodesic_dijkstra.hpp"
#include "methods/lw/geodesic_dijkstra_smoothed.hpp"
#include "methods/lw/geodesic_leaves.hpp"
#include "support/errors.hpp"
#include "support/ring_leaves.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;
using tb::test::lattice_leaf;
using tb::test::message_of;
using tb::test::sampled_leaf;
using tb::test::tilt;

TEST(GeodesicDijkstra, FlatLatticeLeafGivesExactAxesInAnyPose) {
  const double a = 0.06, b = 0.03, h = 0.0005;
  for (double inc : {0.0, 40.0, 85.0}) {
    const Sample leaf = lattice_leaf(a, b, h, INFINITY, tilt(inc, 25), {0.2, 0.1, 0.5});
    for (const auto& r : {lw_geodesic_dijkstra(leaf), lw_geodesic_astar(leaf)}) {
      EXPECT_NEAR(r.leaf_length, 2 * a, 1e-12) << inc;
      EXPECT_NEAR(r.leaf_width, 2 * b, 1e-12) << inc;
      // Along the midrib row (near the tips some arcs skip a lattice point).
      const Vec3 base = *leaf.key_points.base, dir = (*leaf.key_points.tip - base).normalized();
      for (const auto& p : r.length_path.points) EXPECT_NEAR((p - base - (p - base).dot(dir) * dir).norm(), 0, 1e-12);
      EXPECT_TRUE(r.key_points.length_from_sample && r.key_points.width_from_sample);
    }
  }
}

TEST(GeodesicDijkstra, BentLatticeLeafGivesTheArcNotTheChord) {
  // Bent onto an arc of radius R the midrib keeps its length 2a; the graph
  // path is a polyline of chords of the arc between lattice points; a chord
  // spanning an arc d is short of it by a relative d² / (24 R²). The arcs
  // span h, or 2h near the tips, where the 8 nearest reach two rows out: so
  // the path lies within 2a (2h)² / (24 R²) below the arc (7e-6 relative
  // here), while the straight chord 2 R sin(a / R) that lw.pca_box measures
  // is 10 % short.
  const double a = 0.06, b = 0.03, h = 0.0005, R = 0.075;
  const Sample leaf = lattice_leaf(a, b, h, R, tilt(30, 200), {0, 0, 0.3});
  for (const auto& r : {lw_geodesic_dijkstra(leaf), lw_geodesic_astar(leaf)}) {
    EXPECT_LT(r.leaf_length, 2 * a);
    EXPECT_GT(r.leaf_length, 2 * a * (1 - 4 * h * h / (24 * R * R)));
    EXPECT_GT(r.leaf_length, 1.1 * 2 * R * std::sin(a / R));
    EXPECT_NEAR(r.leaf_width, 2 * b, 1e-12);  // straight along the bending axis
  }
}

TEST(GeodesicDijkstra, FarFromTheOriginLosesNoPrecision) {
  const Sample leaf = lattice_leaf(0.05, 0.02, 0.0005, INFINITY, tilt(20, 30), {1e4, -1e4, 50});
  const auto r = lw_geodesic_dijkstra(leaf);
  EXPECT_NEAR(r.leaf_length, 0.10, 1e-8);
  EXPECT_NEAR(r.leaf_width, 0.04, 1e-8);
}

// Scattered points: the path is never shorter than the straight distance
// between its ends (2a on a flat leaf once the tips are points), and on the
// kNN graph it is longer by a *constant fraction*, not by an amount that
// shrinks with the point spacing: the kNN graph looks the same at every
// density (scale-free), so its detours do too. About 4 % for k = 8. A graph
// of fixed radius r does converge as the spacing h shrinks (its paths can
// straighten over a span of r): tested below at r = 3 mm.
TEST(GeodesicDijkstra, ScatteredFlatLeafIsLongerByAConstantGraphStretch) {
  const double a = 0.06, b = 0.03;
  for (double density : {1.0, 4.0}) {
    for (std::uint64_t seed : {1u, 2u}) {
      const Sample leaf = sampled_leaf(a, b, INFINITY, density, 0.0, seed);
      const auto r = lw_geodesic_dijkstra(leaf);
      EXPECT_GE(r.leaf_length, 2 * a - 1e-12) << density;
      EXPECT_GE(r.leaf_width, 2 * b - 1e-12) << density;
      EXPECT_GT(r.leaf_length, 2 * a * 1.02) << density << ": the stretch exists at every density";
      EXPECT_LT(r.leaf_length, 2 * a * 1.06) << density;
      EXPECT_LT(r.leaf_width, 2 * b * 1.10) << density;
    }
  }
}

TEST(GeodesicDijkstra, RadiusGraphConvergesWithDensity) {
  const double a = 0.06, b = 0.03;
  GeodesicOptions o;
  o.graph_radius = 0.003;
  const auto sparse = lw_geodesic_dijkstra(sampled_leaf(a, b, INFINITY, 1.0, 0.0, 3), o);
  const auto dense = lw_geodesic_dijkstra(sampled_leaf(a, b, INFINITY, 4.0, 0.0, 3), o);
  EXPECT_GE(sparse.leaf_length, 2 * a - 1e-12);
  EXPECT_GE(dense.leaf_length, 2 * a - 1e-12);
  EXPECT_LT(dense.leaf_length - 2 * a, sparse.leaf_length - 2 * a);
  EXPECT_LT(sparse.leaf_length, 2 * a * 1.015);
  EXPECT_LT(dense.leaf_length, 2 * a * 1.003);
}

TEST(GeodesicDijkstra, ScatteredBentLeafFollowsTheArc) {
  // a / R = 0.8: the chord is 10 % short of the arc; the path follows the
  // arc with the same graph stretch as on a flat leaf (a polyline of chords
  // between surface points may cut the arc by ~h² / R², negligible here).
  const double a = 0.06, b = 0.03, R = 0.075;
  for (std::uint64_t seed : {4u, 5u}) {
    const Sample leaf = sampled_leaf(a, b, R, 2.0, 0.0, seed);
    const auto r = lw_geodesic_dijkstra(leaf);
    EXPECT_GT(r.leaf_length, 2 * a * (1 - 1e-4));
    EXPECT_LT(r.leaf_length, 2 * a * 1.06);
    EXPECT_GT(r.leaf_length, 1.1 * 2 * R * std::sin(a / R));
    EXPECT_GE(r.leaf_width, 2 * b - 1e-12);
    EXPECT_LT(r.leaf_width, 2 * b * 1.10);
  }
}

TEST(GeodesicDijkstra, DegenerateLeavesGiveClearErrors) {
  Sample two;
  two.cloud.points = {{0, 0, 0}, {0.01, 0, 0}};
  EXPECT_EQ(message_of([&] { (void)lw_geodesic_dijkstra(two); }), "lw.geodesic_dijkstra: need at least 3 points, got 2");
  Sample none;
  EXPECT_EQ(message_of([&] { (void)lw_geodesic_astar(none); }), "lw.geodesic_astar: need at least 3 points, got 0");
  Sample same;
  same.cloud.points.assign(50, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(message_of([&] { (void)lw_geodesic_dijkstra(same); }), "lw.geodesic_dijkstra: all 50 points coincide");
  Sample line;
  for (int i = 0; i < 20; ++i) line.cloud.points.push_back(Vec3(1, 2, 3) * (0.01 * i));
  EXPECT_NE(message_of([&] { (void)lw_geodesic_dijkstra_smoothed(line); })
                .find("lw.geodesic_dijkstra_smoothed: the 20 points are collinear"),
            std::string::npos);
}

TEST(GeodesicDijkstra, DisconnectedKeyPointsNameTheComponents) {
  // Two patches 5 cm apart (a leaf and a stray fragment): the 8-NN graph
  // cannot join them, and the error says how the points split.
  Sample leaf;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) leaf.cloud.points.push_back({0.001 * i, 0.001 * j, 0});
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) leaf.cloud.points.push_back({0.06 + 0.001 * i, 0.001 * j, 0});
  leaf.key_points.base = Vec3(0, 0, 0);
  leaf.key_points.tip = Vec3(0.071, 0.011, 0);
  leaf.key_points.width_left = Vec3(0, 0, 0);
  leaf.key_points.width_right = Vec3(0.009, 0.009, 0);
  const std::string tail =
      " key points are not connected in the symmetric 8-NN graph: the start lies in a component of 100 points, "
      "the end in one of 144 (2 components over 244 points); raise neighbours or set graph_radius";
  EXPECT_EQ(message_of([&] { (void)lw_geodesic_dijkstra(leaf); }), "lw.geodesic_dijkstra: the leaf_length" + tail);
  EXPECT_EQ(message_of([&] { (void)lw_geodesic_astar(leaf); }), "lw.geodesic_astar: the leaf_length" + tail);
  // A radius graph wide enough to bridge the gap joins them.
  GeodesicOptions o;
  o.graph_radius = 0.052;
  EXPECT_NEAR(lw_geodesic_dijkstra(leaf, o).leaf_length, (Vec3(0.071, 0.011, 0)).norm(), 0.005);
}

TEST(GeodesicDijkstra, SmallFragmentsOffTheLeafAreIgnored) {
  // A segmented scan with a stray cluster (1 % of the points) 6 mm beyond the
  // tip: the automatic length end (greatest u) lands on it. Up to
  // fragment_share of the points may be fragments: the key points are then
  // snapped into the largest component and the report says so.
  EllipseLeafSpec spec;
  spec.points = 5600;  // 12 x 6 cm at 1 point/mm²
  Sample leaf = make_ellipse_leaf(spec, "fragment");
  Rng rng(3);
  for (int i = 0; i < 57; ++i)
    leaf.cloud.points.push_back(Vec3(0.066 + rng.uniform(0, 0.002), rng.uniform(-0.002, 0.002), 0));
  const auto& method = builtin_methods().get("lw.geodesic_dijkstra");
  MethodCall automatic;
  automatic.settings["use_sample_key_points"] = "false";
  const auto out = method.measure(leaf, automatic);
  EXPECT_GT(out.values.at(Trait::LeafLength), 0.12 * 0.98);
  EXPECT_LT(out.values.at(Trait::LeafLength), 0.12 * 1.08);
  EXPECT_EQ(out.notes.back(), "key points: snapped into the largest graph component (fragments ignored)");
  // Sample key points on the blade: nothing to move, nothing to say.
  EXPECT_EQ(method.measure(leaf, {}).notes.size(), 2u);
  // With no fragments allowed, the disconnection is the error it is.
  automatic.settings["fragment_share"] = "0";
  EXPECT_NE(message_of([&] { (void)method.measure(leaf, automatic); })
                .find("lw.geodesic_dijkstra: the leaf_length key points are not connected in the symmetric 8-NN graph: "
                      "the start lies in a component of 5600 points, the end in one of 57 (2 components"),
            std::string::npos);
}

TEST(GeodesicDijkstra, OptionsOutOfRangeAreRefused) {
  const Sample leaf = make_ellipse_leaf({}, "leaf");
  GeodesicOptions o;
  o.neighbours = 100;
  EXPECT_EQ(message_of([&] { (void)lw_geodesic_astar(leaf, o); }),
            "option neighbours = 100 is outside its valid range [2, 64]");
  o = {};
  o.graph_radius = -0.001;
  EXPECT_EQ(message_of([&] { (void)lw_geodesic_dijkstra(leaf, o); }),
            "option graph_radius = -0.001 is outside its valid range [0, 1]");
  o = {};
  o.fragment_share = 0.6;
  EXPECT_EQ(message_of([&] { (void)lw_geodesic_dijkstra(leaf, o); }),
            "option fragment_share = 0.6 is outside its valid range [0, 0.5]");
  SmoothedGeodesicOptions so;
  so.path_smoothing_vertices = 51;
  EXPECT_EQ(message_of([&] { (void)lw_geodesic_dijkstra_smoothed(leaf, so); }),
            "option path_smoothing_vertices = 51 is outside its valid range [0, 50]");
  so = {};
  so.smoothing_neighbours = 2;
  EXPECT_EQ(message_of([&] { (void)lw_geodesic_dijkstra_smoothed(leaf, so); }),
            "option smoothing_neighbours = 2 is outside its valid range [3, 100]");

  const auto& reg = builtin_methods();
  const auto refused = [&](const char* id, const char* key, const char* value) {
    MethodCall call;
    call.settings[key] = value;
    // The harness names the method (with_owner), as a run shows it.
    return with_owner(id, message_of([&] { (void)reg.get(id).measure(leaf, call); }));
  };
  EXPECT_EQ(refused("lw.geodesic_dijkstra", "neighbours", "1"),
            "lw.geodesic_dijkstra: option neighbours = 1 is outside its valid range [2, 64]");
  EXPECT_EQ(refused("lw.geodesic_astar", "graph_radius", "2"),
            "lw.geodesic_astar: option graph_radius = 2 is outside its valid range [0, 1]");
  EXPECT_EQ(refused("lw.geodesic_dijkstra_smoothed", "smoothing_passes", "11"),
            "lw.geodesic_dijkstra_smoothed: option smoothing_passes = 11 is outside its valid range [0, 10]");
  EXPECT_NE(refused("lw.geodesic_dijkstra", "smoothing_passes", "1").find("unknown option 'smoothing_passes'"),
            std::string::npos);
}

TEST(GeodesicDijkstra, RegisteredMethodsMeasureSamplesAndSayHow) {
  const auto& reg = builtin_methods();
  const Sample leaf = make_ellipse_leaf({}, "leaf");  // 12 x 6 cm, 4000 points
  for (const char* id : {"lw.geodesic_dijkstra", "lw.geodesic_astar", "lw.geodesic_dijkstra_smoothed"}) {
    const Method& m = reg.get(id);
    EXPECT_EQ(m.traits, (std::vector<Trait>{Trait::LeafLength, Trait::LeafWidth})) << id;
    EXPECT_EQ(m.citation.paper, "eggplant-lw") << id;
    const auto out = m.measure(leaf, {});
    EXPECT_GT(out.values.at(Trait::LeafLength), 0.12 * 0.98) << id;
    EXPECT_LT(out.values.at(Trait::LeafLength), 0.12 * 1.08) << id;
    EXPECT_GT(out.values.at(Trait::LeafWidth), 0.06 * 0.98) << id;
    EXPECT_LT(out.values.at(Trait::LeafWidth), 0.06 * 1.10) << id;
    ASSERT_GE(out.notes.size(), 2u);
    EXPECT_EQ(out.notes[0], "key points: from the sample");
    EXPECT_EQ(out.notes[1], "graph: symmetric 8-NN");
    MethodCall automatic;
    automatic.settings["use_sample_key_points"] = "false";
    automatic.settings["neighbours"] = "10";
    const auto auto_out = m.measure(leaf, automatic);
    EXPECT_EQ(auto_out.notes[0], "key points: automatic (PCA box extremes, eggplant-lw 2.2)");
    EXPECT_EQ(auto_out.notes[1], "graph: symmetric 10-NN");
    EXPECT_GT(auto_out.values.at(Trait::LeafLength), 0.12 * 0.95) << id;
  }
  const auto smoothed = reg.get("lw.geodesic_dijkstra_smoothed").measure(leaf, {});
  EXPECT_EQ(smoothed.notes.back(), "ours: path smoothed by a moving average over 9 vertices");
  MethodCall radius;
  radius.settings["graph_radius"] = "0.004";
  EXPECT_EQ(reg.get("lw.geodesic_astar").measure(leaf, radius).notes[1], "graph: radius 4 mm");
}
