#include "methods/common/graph.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <utility>

#include "core/error.hpp"
#include "methods/common/point_index.hpp"

namespace tb {
namespace {  // file-local helpers (internal linkage: no clash with other files' helpers)

// Spreads the low 21 bits of x to every third bit (Morton interleaving).
std::uint64_t spread_bits_21(std::uint64_t x) {
  x &= 0x1fffffULL;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

void check_point_count(std::size_t n, const std::string& method) {
  if (n >= std::numeric_limits<std::uint32_t>::max())
    fail(fmt::format("{}: at most {} points, got {}", method, std::numeric_limits<std::uint32_t>::max() - 1, n));
}

void check_vertex(const NeighbourhoodGraph& g, std::uint32_t v, const char* role) {
  if (v >= g.vertex_count())
    fail(fmt::format("shortest path: {} vertex {} is outside the graph of {} vertices", role, v, g.vertex_count()));
}

// CSR from per-vertex arc lists given as (source, target) pairs already
// counted into `degree`; rows sorted by target, duplicates merged (kNN and
// radius graphs have no parallel edges of different weight).
NeighbourhoodGraph csr_from_arcs(std::vector<std::size_t> degree, const std::vector<std::uint32_t>& sources,
                                 const std::vector<std::uint32_t>& heads, std::span<const Vec3> points) {
  const std::size_t n = degree.size();
  std::vector<std::size_t> start(n + 1, 0);
  for (std::size_t v = 0; v < n; ++v) start[v + 1] = start[v] + degree[v];
  std::vector<std::uint32_t> scratch(start[n]);
  auto cursor = start;
  for (std::size_t a = 0; a < sources.size(); ++a) {
    scratch[cursor[sources[a]]++] = heads[a];
    scratch[cursor[heads[a]]++] = sources[a];
  }
  NeighbourhoodGraph g;
  g.offsets.assign(n + 1, 0);
  g.targets.reserve(start[n]);
  g.weights.reserve(start[n]);
  for (std::size_t v = 0; v < n; ++v) {
    auto first = scratch.begin() + static_cast<std::ptrdiff_t>(start[v]);
    auto last = scratch.begin() + static_cast<std::ptrdiff_t>(start[v + 1]);
    std::sort(first, last);
    last = std::unique(first, last);
    for (auto it = first; it != last; ++it) {
      g.targets.push_back(*it);
      g.weights.push_back((points[v] - points[*it]).norm());
    }
    g.offsets[v + 1] = g.targets.size();
  }
  return g;
}

struct HeapEntry {
  double key;       // Dijkstra: distance; A*: distance + heuristic
  double g;         // distance from the start when pushed
  std::uint32_t v;
};
struct KeyGreater {
  bool operator()(const HeapEntry& a, const HeapEntry& b) const noexcept { return a.key > b.key; }
};

// One search for both algorithms: `heuristic(v)` is 0 for Dijkstra. A vertex
// is expanded when an entry whose g equals its best distance comes off the
// heap; a later improvement re-opens it (never happens with a consistent
// heuristic in exact arithmetic; allowed so that rounding cannot make the
// result suboptimal).
template <class Heuristic>
ShortestPath best_first(const NeighbourhoodGraph& graph, std::uint32_t start, std::uint32_t goal, Heuristic heuristic) {
  check_vertex(graph, start, "start");
  check_vertex(graph, goal, "goal");
  const std::size_t n = graph.vertex_count();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<double> dist(n, kInf);
  std::vector<std::uint32_t> parent(n, kNone);
  std::vector<HeapEntry> heap;
  heap.reserve(1024);
  const KeyGreater greater;
  dist[start] = 0.0;
  heap.push_back({heuristic(start), 0.0, start});
  ShortestPath out;
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), greater);
    const HeapEntry e = heap.back();
    heap.pop_back();
    if (e.g != dist[e.v]) continue;  // stale: a shorter way was found after the push
    ++out.expanded;
    if (e.v == goal) break;
    for (std::size_t a = graph.offsets[e.v]; a < graph.offsets[e.v + 1]; ++a) {
      const std::uint32_t u = graph.targets[a];
      const double g = e.g + graph.weights[a];
      if (g < dist[u]) {
        dist[u] = g;
        parent[u] = e.v;
        heap.push_back({g + heuristic(u), g, u});
        std::push_heap(heap.begin(), heap.end(), greater);
      }
    }
  }
  if (dist[goal] == kInf) return out;
  out.length = dist[goal];
  for (std::uint32_t v = goal; v != kNone; v = parent[v]) out.vertices.push_back(v);
  std::reverse(out.vertices.begin(), out.vertices.end());
  return out;
}

}  // namespace

std::vector<std::uint32_t> morton_order(std::span<const Vec3> points) {
  check_point_count(points.size(), "morton order");
  std::vector<std::uint32_t> order(points.size());
  if (points.empty()) return order;
  Vec3 lo = points[0], hi = points[0];
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  // One scale for all axes: cubic cells, so the curve's locality is the
  // same in every direction.
  const double extent = (hi - lo).maxCoeff();
  const double scale = extent > 0.0 ? double((1u << 21) - 1) / extent : 0.0;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 q = (points[i] - lo) * scale;
    keyed[i] = {spread_bits_21(static_cast<std::uint64_t>(q.x())) |
                    spread_bits_21(static_cast<std::uint64_t>(q.y())) << 1 |
                    spread_bits_21(static_cast<std::uint64_t>(q.z())) << 2,
                static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  for (std::size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
  return order;
}

KnnTable nearest_neighbours(std::span<const Vec3> points, int k, const std::string& method) {
  if (k < 1) fail(fmt::format("{}: neighbours must be at least 1, got {}", method, k));
  check_point_count(points.size(), method);
  KnnTable table;
  table.points = points.size();
  table.k = std::min<std::size_t>(static_cast<std::size_t>(k), points.empty() ? 0 : points.size() - 1);
  if (table.k == 0) return table;
  const PointIndex index(points, 10);
  table.indices.resize(points.size() * table.k);
  // k + 1: the query point finds itself (or a point coincident with it).
  const std::size_t want = table.k + 1;
  std::vector<std::uint32_t> found(want);
  std::vector<double> d2(want);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::size_t got = index.knn(points[i], want, found.data(), d2.data());
    std::uint32_t* row = table.indices.data() + i * table.k;
    std::size_t c = 0;
    for (std::size_t r = 0; r < got && c < table.k; ++r)
      if (found[r] != i) row[c++] = found[r];
  }
  return table;
}

NeighbourhoodGraph symmetric_knn_graph(const KnnTable& table, std::size_t k, std::span<const Vec3> points) {
  if (k > table.k) fail(fmt::format("knn graph: asked for {} neighbours of a table with {}", k, table.k));
  if (points.size() != table.size())
    fail(fmt::format("knn graph: {} points for a table of {} rows", points.size(), table.size()));
  const std::size_t n = table.size();
  // Row i is i's own k nearest plus every j that has i among its k nearest
  // without being among i's ("reverse-only" arcs). Finding those by a scan
  // of row j (k entries, near in memory once the points are Morton-ordered)
  // needs no sort of a 2 n k arc list: this build is about a third of the
  // kNN queries' time at 1M points instead of as long as them.
  const auto among_first_k = [&](std::size_t row, std::uint32_t v) {
    const std::uint32_t* r = table.indices.data() + row * table.k;
    return std::find(r, r + k, v) != r + k;
  };
  // Pass 1: count the reverse-only arcs into each row; pass 2: list them
  // (grouped by row, in a scratch array of their number only); pass 3: write
  // the rows in order, own neighbours then reverse-only, sorted, with
  // lengths. Sequential appends touch the output's pages once.
  std::vector<std::uint32_t> reverse_start(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto row = table.row(i);
    for (std::size_t c = 0; c < k; ++c)
      if (!among_first_k(row[c], static_cast<std::uint32_t>(i))) ++reverse_start[row[c] + 1];
  }
  for (std::size_t v = 0; v < n; ++v) reverse_start[v + 1] += reverse_start[v];
  std::vector<std::uint32_t> reverse(reverse_start[n]);
  {
    std::vector<std::uint32_t> cursor(reverse_start.begin(), reverse_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const auto row = table.row(i);
      for (std::size_t c = 0; c < k; ++c)
        if (!among_first_k(row[c], static_cast<std::uint32_t>(i))) reverse[cursor[row[c]]++] = static_cast<std::uint32_t>(i);
    }
  }
  NeighbourhoodGraph g;
  g.offsets.resize(n + 1);
  g.offsets[0] = 0;
  g.targets.reserve(n * k + reverse.size());
  g.weights.reserve(n * k + reverse.size());
  for (std::size_t v = 0; v < n; ++v) {
    const auto row = table.row(v);
    const std::size_t begin = g.targets.size();
    for (std::size_t c = 0; c < k; ++c) g.targets.push_back(row[c]);
    for (std::size_t r = reverse_start[v]; r < reverse_start[v + 1]; ++r) g.targets.push_back(reverse[r]);
    std::sort(g.targets.begin() + static_cast<std::ptrdiff_t>(begin), g.targets.end());
    for (std::size_t a = begin; a < g.targets.size(); ++a) g.weights.push_back((points[v] - points[g.targets[a]]).norm());
    g.offsets[v + 1] = g.targets.size();
  }
  return g;
}

NeighbourhoodGraph radius_graph(std::span<const Vec3> points, double radius, const std::string& method) {
  if (!(radius > 0.0) || !std::isfinite(radius))
    fail(fmt::format("{}: graph radius must be a positive finite length, got {}", method, radius));
  check_point_count(points.size(), method);
  const std::size_t n = points.size();
  std::vector<std::size_t> degree(n, 0);
  std::vector<std::uint32_t> sources, heads;
  if (n > 1) {
    const PointIndex index(points, 10);
    std::vector<Neighbour> found;
    for (std::size_t i = 0; i < n; ++i) {
      index.within(points[i], radius * radius, found, /*sorted=*/false);
      // Each pair once (j > i), both arcs added by csr_from_arcs: the graph
      // is symmetric whatever the rounding of the two searches.
      for (const auto& [j, d2] : found)
        if (j > i) {
          sources.push_back(static_cast<std::uint32_t>(i));
          heads.push_back(j);
          ++degree[i];
          ++degree[j];
        }
    }
  }
  return csr_from_arcs(std::move(degree), sources, heads, points);
}

NeighbourhoodGraph neighbourhood_graph(std::span<const Vec3> points, const NeighbourhoodGraphOptions& options,
                                       const std::string& method) {
  if (options.radius < 0.0 || !std::isfinite(options.radius))
    fail(fmt::format("{}: graph radius must be >= 0, got {}", method, options.radius));
  if (options.radius > 0.0) return radius_graph(points, options.radius, method);
  const auto table = nearest_neighbours(points, options.neighbours, method);
  return symmetric_knn_graph(table, table.k, points);
}

NeighbourhoodGraph graph_from_edges(std::size_t vertex_count, std::span<const WeightedEdge> edges) {
  check_point_count(vertex_count, "graph");
  std::vector<std::size_t> degree(vertex_count, 0);
  for (const auto& e : edges) {
    if (e.a >= vertex_count || e.b >= vertex_count)
      fail(fmt::format("graph: edge {}-{} has an endpoint outside {} vertices", e.a, e.b, vertex_count));
    if (!(e.weight >= 0.0) || !std::isfinite(e.weight))
      fail(fmt::format("graph: edge {}-{} has weight {}, not a finite length >= 0", e.a, e.b, e.weight));
    if (e.a != e.b) ++degree[e.a], ++degree[e.b];
  }
  NeighbourhoodGraph g;
  g.offsets.assign(vertex_count + 1, 0);
  for (std::size_t v = 0; v < vertex_count; ++v) g.offsets[v + 1] = g.offsets[v] + degree[v];
  std::vector<std::pair<std::uint32_t, double>> arcs(g.offsets.back());
  auto cursor = g.offsets;
  for (const auto& e : edges) {
    if (e.a == e.b) continue;
    arcs[cursor[e.a]++] = {e.b, e.weight};
    arcs[cursor[e.b]++] = {e.a, e.weight};
  }
  for (std::size_t v = 0; v < vertex_count; ++v)
    std::sort(arcs.begin() + static_cast<std::ptrdiff_t>(g.offsets[v]),
              arcs.begin() + static_cast<std::ptrdiff_t>(g.offsets[v + 1]));
  g.targets.reserve(arcs.size());
  g.weights.reserve(arcs.size());
  for (const auto& [t, w] : arcs) g.targets.push_back(t), g.weights.push_back(w);
  return g;
}

Components connected_components(const NeighbourhoodGraph& graph) {
  const std::size_t n = graph.vertex_count();
  constexpr std::uint32_t kUnset = std::numeric_limits<std::uint32_t>::max();
  Components c;
  c.label.assign(n, kUnset);
  std::vector<std::uint32_t> stack;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (c.label[seed] != kUnset) continue;
    const auto id = static_cast<std::uint32_t>(c.sizes.size());
    std::size_t size = 0;
    c.label[seed] = id;
    stack.push_back(static_cast<std::uint32_t>(seed));
    while (!stack.empty()) {
      const std::uint32_t v = stack.back();
      stack.pop_back();
      ++size;
      for (std::size_t a = graph.offsets[v]; a < graph.offsets[v + 1]; ++a)
        if (c.label[graph.targets[a]] == kUnset) {
          c.label[graph.targets[a]] = id;
          stack.push_back(graph.targets[a]);
        }
    }
    c.sizes.push_back(size);
  }
  return c;
}

ShortestPath dijkstra(const NeighbourhoodGraph& graph, std::uint32_t start, std::uint32_t goal) {
  return best_first(graph, start, goal, [](std::uint32_t) { return 0.0; });
}

ShortestPath astar(const NeighbourhoodGraph& graph, std::span<const Vec3> points, std::uint32_t start,
                   std::uint32_t goal) {
  if (points.size() != graph.vertex_count())
    fail(fmt::format("astar: {} positions for a graph of {} vertices", points.size(), graph.vertex_count()));
  check_vertex(graph, goal, "goal");
  // Shrunk by a relative 1e-12, far above rounding (~1e-16 per term) and far
  // below any length that matters: a path's summed, rounded edge lengths can
  // then never fall below the heuristic, so A* stays exact in floating point.
  constexpr double kShrink = 1.0 - 1e-12;
  const Vec3 target = points[goal];
  return best_first(graph, start, goal,
                              [&](std::uint32_t v) { return kShrink * (points[v] - target).norm(); });
}

double polyline_length(std::span<const Vec3> points, std::span<const std::uint32_t> path) {
  double sum = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) sum += (points[path[i]] - points[path[i - 1]]).norm();
  return sum;
}

}  // namespace tb
