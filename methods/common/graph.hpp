// Neighbourhood graphs over a point cloud and shortest paths on them: the
// machinery of the geodesic length and width methods of eggplant-lw 2.2
// (Dijkstra [50] and A* [49] between key points on the leaf points).
//
// The paper does not say how its points are joined into a graph; ours is the
// symmetrised k-nearest-neighbour graph (an edge when either point is among
// the other's k nearest) or the radius graph, edge weight the Euclidean
// distance, stored as CSR. Neighbours come from the project's k-d tree
// (methods/common/point_index.hpp, nanoflann, leaf size 10).
// Building costs one kNN query per point, O(n log n); a query is Dijkstra or
// A* with a binary heap, O((V + E) log V) with E <= 2 k V, and stops at the
// goal. eggplant-lw 2.2 quotes Dijkstra as O(n²): that is the array-scan
// version, not a property of the problem.
//
// Locality: a k-d tree query touches points that are close in space; in a
// cloud stored in scan or random order they are far apart in memory.
// Ordering the points along a Morton (Z-order) curve first (morton_order)
// makes the kNN queries and a tip-to-tip search several times faster on
// large clouds (performance.md; tests/bench/geodesic_bench.cpp times it);
// the geodesic methods do it on a copy, callers here work on whatever order
// they pass.
//
// Thread safety: every function is pure; concurrent calls on shared const
// inputs are safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace tb {

// The k nearest neighbours of every point, itself excluded, nearest first.
// Row i is indices[i * k, (i + 1) * k). Coincident points are neighbours at
// distance 0 (so "itself excluded" means by index, not by position).
struct KnnTable {
  std::size_t points = 0;              // n, rows
  std::size_t k = 0;                   // columns; min(requested k, n - 1)
  std::vector<std::uint32_t> indices;  // n * k
  [[nodiscard]] std::size_t size() const noexcept { return points; }
  [[nodiscard]] std::span<const std::uint32_t> row(std::size_t i) const {
    return {indices.data() + i * k, k};
  }
};

// An undirected weighted graph in compressed sparse row form: the arcs of
// vertex v are targets/weights[offsets[v], offsets[v + 1]), sorted by
// target; every edge is stored as two arcs, one per direction.
struct NeighbourhoodGraph {
  std::vector<std::size_t> offsets{0};  // vertex_count() + 1
  std::vector<std::uint32_t> targets;   // arc heads
  std::vector<double> weights;          // arc lengths, m (Euclidean), >= 0

  [[nodiscard]] std::size_t vertex_count() const noexcept { return offsets.size() - 1; }
  [[nodiscard]] std::size_t arc_count() const noexcept { return targets.size(); }  // 2 * edges
  [[nodiscard]] std::size_t degree(std::size_t v) const { return offsets[v + 1] - offsets[v]; }
};

// Which graph to build; ours (eggplant-lw 2.2 is silent on it).
struct NeighbourhoodGraphOptions {
  // k of the symmetrised kNN graph; used when radius == 0. 1 or more.
  int neighbours = 8;
  // m; > 0 builds the radius graph (every pair closer than radius) instead.
  double radius = 0.0;
};

// A permutation that orders the points along a Morton (Z-order) curve over
// their bounding box (21 bits per axis): order[i] is the index of the point
// that goes i-th. Ties keep input order, so the result is deterministic.
[[nodiscard]] std::vector<std::uint32_t> morton_order(std::span<const Vec3> points);

// k nearest neighbours of every point (PointIndex, leaf size 10). Throws
// tb::Error naming `method` when k < 1 or there are more than 2^32 - 1 points.
[[nodiscard]] KnnTable nearest_neighbours(std::span<const Vec3> points, int k, const std::string& method);

// The symmetrised kNN graph from the first `k` columns of `table` (k <=
// table.k): an edge {i, j} when j is among i's k nearest or i among j's.
// Weights are distances between `points` (the points the table was built
// on, or moved copies of them: the smoothed geodesic method reuses the
// neighbours of the raw cloud for its smoothed one).
[[nodiscard]] NeighbourhoodGraph symmetric_knn_graph(const KnnTable& table, std::size_t k,
                                                     std::span<const Vec3> points);

// The graph of every pair of points closer than `radius` (m, > 0).
[[nodiscard]] NeighbourhoodGraph radius_graph(std::span<const Vec3> points, double radius, const std::string& method);

// kNN or radius graph as `options` say; throws tb::Error naming `method` on
// options out of range.
[[nodiscard]] NeighbourhoodGraph neighbourhood_graph(std::span<const Vec3> points,
                                                     const NeighbourhoodGraphOptions& options,
                                                     const std::string& method);

struct WeightedEdge {
  std::uint32_t a = 0, b = 0;
  double weight = 0.0;  // >= 0
};

// A graph from an explicit edge list (tests, oracles). Parallel edges are
// kept (the search takes the lighter one); self loops are dropped. Throws
// tb::Error on an endpoint >= vertex_count or a negative or non-finite weight.
[[nodiscard]] NeighbourhoodGraph graph_from_edges(std::size_t vertex_count, std::span<const WeightedEdge> edges);

// The connected component of every vertex (labels 0, 1, ... in order of
// their smallest vertex) and the size of each.
struct Components {
  std::vector<std::uint32_t> label;  // per vertex
  std::vector<std::size_t> sizes;    // per component
};
[[nodiscard]] Components connected_components(const NeighbourhoodGraph& graph);

struct ShortestPath {
  // Sum of the arc weights along the path, m; +infinity when the goal is
  // not reachable from the start.
  double length = std::numeric_limits<double>::infinity();
  // Vertices from start to goal inclusive; empty when unreachable.
  std::vector<std::uint32_t> vertices;
  // Vertices taken off the heap and expanded (the goal included): the work
  // done, and the number A* is compared by.
  std::size_t expanded = 0;
  [[nodiscard]] bool reached() const noexcept { return !vertices.empty(); }
};

// Dijkstra [50] with a binary heap (lazy deletion), stopping when the goal
// is taken off the heap. O((V + E) log V).
[[nodiscard]] ShortestPath dijkstra(const NeighbourhoodGraph& graph, std::uint32_t start, std::uint32_t goal);

// A* [49] with the Euclidean distance to the goal as heuristic, `points` the
// positions of the vertices. On a graph whose weights are the Euclidean
// distances between those positions the heuristic is admissible and
// consistent (triangle inequality), so the path is a shortest one: the same
// length as Dijkstra's, with no more vertices expanded. (eggplant-lw 2.2
// calls A* "depth-first" and reports a different R² from Dijkstra's; with
// this heuristic the two cannot differ in length.) Throws tb::Error when
// points.size() != graph.vertex_count().
[[nodiscard]] ShortestPath astar(const NeighbourhoodGraph& graph, std::span<const Vec3> points, std::uint32_t start,
                                 std::uint32_t goal);

// Length of the polyline through `points` at `path`, m.
[[nodiscard]] double polyline_length(std::span<const Vec3> points, std::span<const std::uint32_t> path);

}  // namespace tb
