// lw.geodesic_dijkstra_smoothed (ours on eggplant-lw 2.2): without its
// smoothing it is lw.geodesic_dijkstra to the last bit. What the smoothing
// does to the noise zigzag and the graph stretch is measured in
// geodesic_sweep_test.cpp (GeodesicZigzag), its building blocks in
// tests/methods/common/geodesic_paths_test.cpp; errors, options and the
// catalogue entry in geodesic_dijkstra_test.cpp.
#include <gtest/gtest.h>

#include "methods/lw/geodesic_dijkstra.hpp"
#include "methods/lw/geodesic_dijkstra_smoothed.hpp"
#include "methods/lw/geodesic_leaves.hpp"

using namespace tb;
using tb::test::sampled_leaf;

TEST(GeodesicSmoothed, WithoutSmoothingItIsDijkstra) {
  const Sample leaf = sampled_leaf(0.05, 0.03, 0.1, 2.0, 0.0005, 9);
  SmoothedGeodesicOptions o;
  o.path_smoothing_vertices = 0;
  o.smoothing_passes = 0;
  const auto s = lw_geodesic_dijkstra_smoothed(leaf, o);
  const auto d = lw_geodesic_dijkstra(leaf);
  EXPECT_EQ(s.leaf_length, d.leaf_length);
  EXPECT_EQ(s.leaf_width, d.leaf_width);
}
