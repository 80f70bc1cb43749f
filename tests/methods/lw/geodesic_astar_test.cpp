// lw.geodesic_astar (eggplant-lw 2.2): A* with the Euclidean heuristic
// against Dijkstra on sampled leaves, flat and bent, clean and noisy, with
// sample and automatic key points. Its exact lattice cases, errors, options
// and catalogue entry run beside lw.geodesic_dijkstra's
// (geodesic_dijkstra_test.cpp).
#include <gtest/gtest.h>

#include "core/random.hpp"
#include "methods/lw/geodesic_astar.hpp"
#include "methods/lw/geodesic_dijkstra.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;

TEST(GeodesicAstar, ReturnsDijkstrasLengthAndPathWithFewerExpansions) {
  // Euclidean heuristic on Euclidean edge weights: admissible and consistent,
  // so the same path, summed in the same order: equal to the last bit.
  // (eggplant-lw 2.2 reports different R² for A* and Dijkstra; with this
  // heuristic that cannot come from the search.)
  Rng rng(8);
  for (int i = 0; i < 12; ++i) {
    EllipseLeafSpec spec;
    spec.semi_length = rng.uniform(0.04, 0.10);
    spec.semi_width = spec.semi_length / rng.uniform(1.3, 2.5);
    if (i % 2) spec.bend_radius = spec.semi_length / rng.uniform(0.2, 1.2);
    spec.inclination_deg = rng.uniform(0, 80);
    spec.azimuth_deg = rng.uniform(0, 360);
    spec.noise_sd = (i % 3) * 0.0005;
    spec.points = 6000;
    spec.seed = 40 + i;
    const Sample leaf = make_ellipse_leaf(spec, "astar");
    for (bool sample_keys : {true, false}) {
      GeodesicOptions o;
      o.use_sample_key_points = sample_keys;
      const auto d = lw_geodesic_dijkstra(leaf, o);
      const auto s = lw_geodesic_astar(leaf, o);
      EXPECT_EQ(s.leaf_length, d.leaf_length) << i;
      EXPECT_EQ(s.leaf_width, d.leaf_width) << i;
      EXPECT_EQ(s.length_path.points, d.length_path.points) << i;
      EXPECT_LE(s.length_path.expanded, d.length_path.expanded) << i;
      EXPECT_LE(s.width_path.expanded, d.width_path.expanded) << i;
      // Tip to tip, Dijkstra sweeps most of the leaf; A* a band around the path.
      EXPECT_LT(s.length_path.expanded, d.length_path.expanded * 3 / 4) << i;
    }
  }
}
