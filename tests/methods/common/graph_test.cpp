// methods/common/graph: neighbour tables, kNN and radius graphs against brute
// force, Dijkstra against Floyd-Warshall on small random graphs, A* against
// Dijkstra, components, Morton order, and the errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

#include "core/random.hpp"
#include "methods/common/graph.hpp"
#include "support/errors.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<Vec3> random_points(std::size_t n, std::uint64_t seed, double duplicate_share = 0.0) {
  Rng rng(seed);
  std::vector<Vec3> p;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && rng.uniform() < duplicate_share)
      p.push_back(p[rng.below(i)]);  // coincident points: distance-0 neighbours
    else
      p.push_back({rng.uniform(-0.05, 0.05), rng.uniform(-0.03, 0.03), rng.uniform(-0.002, 0.002)});
  }
  return p;
}

// All-pairs shortest path lengths, the obvious O(n³) oracle.
std::vector<std::vector<double>> floyd_warshall(std::size_t n, const std::vector<WeightedEdge>& edges) {
  std::vector<std::vector<double>> d(n, std::vector<double>(n, kInf));
  for (std::size_t i = 0; i < n; ++i) d[i][i] = 0.0;
  for (const auto& e : edges) {
    d[e.a][e.b] = std::min(d[e.a][e.b], e.weight);
    d[e.b][e.a] = std::min(d[e.b][e.a], e.weight);
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (d[i][k] + d[k][j] < d[i][j]) d[i][j] = d[i][k] + d[k][j];
  return d;
}

// The lightest arc u -> v, or infinity.
double arc_weight(const NeighbourhoodGraph& g, std::uint32_t u, std::uint32_t v) {
  double w = kInf;
  for (std::size_t a = g.offsets[u]; a < g.offsets[u + 1]; ++a)
    if (g.targets[a] == v) w = std::min(w, g.weights[a]);
  return w;
}

// A path is a chain of arcs from start to goal whose weights sum to its length.
void expect_valid_path(const NeighbourhoodGraph& g, const ShortestPath& p, std::uint32_t s, std::uint32_t t) {
  ASSERT_TRUE(p.reached());
  EXPECT_EQ(p.vertices.front(), s);
  EXPECT_EQ(p.vertices.back(), t);
  double sum = 0.0;
  for (std::size_t i = 1; i < p.vertices.size(); ++i) {
    const double w = arc_weight(g, p.vertices[i - 1], p.vertices[i]);
    ASSERT_TRUE(std::isfinite(w)) << "no arc " << p.vertices[i - 1] << "-" << p.vertices[i];
    sum += w;
  }
  EXPECT_EQ(sum, p.length);  // accumulated in the same order
}

}  // namespace

TEST(Graph, DijkstraMatchesFloydWarshallOnRandomGraphs) {
  Rng rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    const std::size_t n = 2 + rng.below(40);
    // Sparse to dense, so some graphs are disconnected; weights include 0
    // and parallel edges.
    const double density = rng.uniform(0.02, 0.3);
    std::vector<WeightedEdge> edges;
    for (std::uint32_t a = 0; a < n; ++a)
      for (std::uint32_t b = 0; b < n; ++b)
        if (a != b && rng.uniform() < density) {
          const double w = rng.uniform() < 0.05 ? 0.0 : rng.uniform(0.001, 1.0);
          edges.push_back({a, b, w});
        }
    const auto g = graph_from_edges(n, edges);
    const auto d = floyd_warshall(n, edges);
    for (std::uint32_t s = 0; s < n; ++s)
      for (std::uint32_t t = 0; t < n; ++t) {
        const auto p = dijkstra(g, s, t);
        if (!std::isfinite(d[s][t])) {
          EXPECT_FALSE(p.reached()) << trial << ": " << s << "->" << t;
          EXPECT_EQ(p.length, kInf);
          continue;
        }
        EXPECT_NEAR(p.length, d[s][t], 1e-12) << trial << ": " << s << "->" << t;
        expect_valid_path(g, p, s, t);
      }
  }
}

TEST(Graph, AstarMatchesDijkstraExactlyAndExpandsNoMore) {
  // On point graphs the Euclidean heuristic is consistent: the same path,
  // the same summed length to the last bit, never more vertices expanded.
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto pts = random_points(3000, seed, seed % 2 ? 0.02 : 0.0);
    for (int k : {4, 8, 16}) {
      const auto table = nearest_neighbours(pts, k, "test");
      const auto g = symmetric_knn_graph(table, table.k, pts);
      Rng rng(seed * 100 + k);
      for (int q = 0; q < 20; ++q) {
        const auto s = static_cast<std::uint32_t>(rng.below(pts.size()));
        const auto t = static_cast<std::uint32_t>(rng.below(pts.size()));
        const auto dj = dijkstra(g, s, t);
        const auto as = astar(g, pts, s, t);
        ASSERT_EQ(dj.reached(), as.reached());
        if (!dj.reached()) continue;
        EXPECT_EQ(as.length, dj.length) << seed << " k" << k << " " << s << "->" << t;
        EXPECT_LE(as.expanded, dj.expanded);
        expect_valid_path(g, as, s, t);
      }
    }
  }
}

TEST(Graph, AstarMatchesFloydWarshallOnSmallPointGraphs) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto pts = random_points(50, seed);
    const auto table = nearest_neighbours(pts, 3, "test");
    const auto g = symmetric_knn_graph(table, table.k, pts);
    std::vector<WeightedEdge> edges;
    for (std::uint32_t v = 0; v < g.vertex_count(); ++v)
      for (std::size_t a = g.offsets[v]; a < g.offsets[v + 1]; ++a) edges.push_back({v, g.targets[a], g.weights[a]});
    const auto d = floyd_warshall(pts.size(), edges);
    for (std::uint32_t s = 0; s < pts.size(); ++s)
      for (std::uint32_t t = 0; t < pts.size(); ++t) {
        const auto p = astar(g, pts, s, t);
        if (std::isfinite(d[s][t]))
          EXPECT_NEAR(p.length, d[s][t], 1e-15);
        else
          EXPECT_FALSE(p.reached());
      }
  }
}

TEST(Graph, NearestNeighboursMatchBruteForce) {
  const auto pts = random_points(600, 5, 0.05);
  const auto table = nearest_neighbours(pts, 10, "test");
  ASSERT_EQ(table.k, 10u);
  ASSERT_EQ(table.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    std::vector<double> all;
    for (std::size_t j = 0; j < pts.size(); ++j)
      if (j != i) all.push_back((pts[j] - pts[i]).squaredNorm());
    std::sort(all.begin(), all.end());
    const auto row = table.row(i);
    std::set<std::uint32_t> distinct(row.begin(), row.end());
    EXPECT_EQ(distinct.size(), row.size()) << i;
    for (std::size_t c = 0; c < row.size(); ++c) {
      EXPECT_NE(row[c], i);
      // Ties make the indices ambiguous, never the distances.
      EXPECT_DOUBLE_EQ((pts[row[c]] - pts[i]).squaredNorm(), all[c]) << i << " col " << c;
    }
  }
}

TEST(Graph, SymmetricKnnGraphIsTheUnionOfNeighbourLists) {
  const auto pts = random_points(400, 9, 0.02);
  const auto table = nearest_neighbours(pts, 12, "test");
  for (std::size_t k : {1u, 5u, 12u}) {
    const auto g = symmetric_knn_graph(table, k, pts);
    std::set<std::pair<std::uint32_t, std::uint32_t>> expected;
    for (std::uint32_t i = 0; i < pts.size(); ++i)
      for (std::size_t c = 0; c < k; ++c) {
        expected.insert({i, table.row(i)[c]});
        expected.insert({table.row(i)[c], i});
      }
    std::set<std::pair<std::uint32_t, std::uint32_t>> got;
    for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
      for (std::size_t a = g.offsets[v]; a < g.offsets[v + 1]; ++a) {
        if (a > g.offsets[v]) {
          EXPECT_LT(g.targets[a - 1], g.targets[a]);  // sorted, no duplicates
        }
        EXPECT_EQ(g.weights[a], (pts[v] - pts[g.targets[a]]).norm());
        got.insert({v, g.targets[a]});
      }
    }
    EXPECT_EQ(got, expected) << "k = " << k;
  }
}

TEST(Graph, RadiusGraphMatchesBruteForce) {
  const auto pts = random_points(500, 21);
  const double r = 0.006;
  const auto g = radius_graph(pts, r, "test");
  std::size_t expected = 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = 0; j < pts.size(); ++j)
      if (i != j && (pts[i] - pts[j]).squaredNorm() < r * r) {
        ++expected;
        EXPECT_TRUE(std::isfinite(arc_weight(g, std::uint32_t(i), std::uint32_t(j)))) << i << "-" << j;
      }
  EXPECT_EQ(g.arc_count(), expected);
  EXPECT_GT(expected, pts.size());  // the test means something
}

TEST(Graph, ComponentsLabelAndCount) {
  const std::vector<WeightedEdge> edges = {{0, 1, 1.0}, {1, 2, 1.0}, {3, 4, 0.5}, {6, 6, 1.0}};
  const auto g = graph_from_edges(7, edges);
  const auto c = connected_components(g);
  EXPECT_EQ(c.sizes, (std::vector<std::size_t>{3, 2, 1, 1}));
  EXPECT_EQ(c.label, (std::vector<std::uint32_t>{0, 0, 0, 1, 1, 2, 3}));
  EXPECT_EQ(g.arc_count(), 6u);  // the self loop is dropped
  EXPECT_FALSE(dijkstra(g, 0, 4).reached());
  EXPECT_EQ(dijkstra(g, 5, 5).length, 0.0);
  EXPECT_EQ(dijkstra(g, 5, 5).vertices, (std::vector<std::uint32_t>{5}));
}

TEST(Graph, MortonOrderIsADeterministicLocalPermutation) {
  const auto pts = random_points(5000, 3);
  const auto order = morton_order(pts);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i);
  EXPECT_EQ(order, morton_order(pts));
  // Consecutive points along the curve are far closer than in input order.
  double along = 0.0, input = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    along += (pts[order[i]] - pts[order[i - 1]]).norm();
    input += (pts[i] - pts[i - 1]).norm();
  }
  EXPECT_LT(along, input / 10);
  EXPECT_TRUE(morton_order(std::vector<Vec3>{}).empty());
  EXPECT_EQ(morton_order(std::vector<Vec3>(3, Vec3(1, 2, 3))), (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(Graph, TinyInputs) {
  EXPECT_EQ(nearest_neighbours(std::vector<Vec3>{}, 8, "test").k, 0u);
  const std::vector<Vec3> one = {Vec3(1, 2, 3)};
  const auto t1 = nearest_neighbours(one, 8, "test");
  EXPECT_EQ(t1.k, 0u);
  EXPECT_EQ(t1.size(), 1u);
  EXPECT_EQ(symmetric_knn_graph(t1, 0, one).vertex_count(), 1u);
  const std::vector<Vec3> three = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(3, 0, 0)};
  const auto t3 = nearest_neighbours(three, 8, "test");
  EXPECT_EQ(t3.k, 2u);  // min(k, n - 1)
  const auto g = symmetric_knn_graph(t3, 2, three);
  EXPECT_EQ(dijkstra(g, 0, 2).length, 3.0);
  EXPECT_EQ(astar(g, three, 0, 2).length, 3.0);
}

TEST(Graph, ErrorsNameTheProblem) {
  const auto g = graph_from_edges(3, std::vector<WeightedEdge>{{0, 1, 1.0}});
  EXPECT_EQ(message_of([&] { (void)dijkstra(g, 0, 3); }),
            "shortest path: goal vertex 3 is outside the graph of 3 vertices");
  EXPECT_EQ(message_of([&] { (void)dijkstra(g, 7, 0); }),
            "shortest path: start vertex 7 is outside the graph of 3 vertices");
  EXPECT_EQ(message_of([&] { (void)graph_from_edges(2, std::vector<WeightedEdge>{{0, 2, 1.0}}); }),
            "graph: edge 0-2 has an endpoint outside 2 vertices");
  EXPECT_EQ(message_of([&] { (void)graph_from_edges(2, std::vector<WeightedEdge>{{0, 1, -1.0}}); }),
            "graph: edge 0-1 has weight -1, not a finite length >= 0");
  const std::vector<Vec3> pts = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  EXPECT_EQ(message_of([&] { (void)nearest_neighbours(pts, 0, "lw.x"); }), "lw.x: neighbours must be at least 1, got 0");
  EXPECT_EQ(message_of([&] { (void)radius_graph(pts, 0.0, "lw.x"); }),
            "lw.x: graph radius must be a positive finite length, got 0");
  EXPECT_EQ(message_of([&] { (void)astar(g, pts, 0, 1); }), "astar: 2 positions for a graph of 3 vertices");
  const auto t = nearest_neighbours(pts, 1, "test");
  EXPECT_EQ(message_of([&] { (void)symmetric_knn_graph(t, 2, pts); }),
            "knn graph: asked for 2 neighbours of a table with 1");
}
