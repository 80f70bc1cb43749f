#include "methods/common/geodesic_paths.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <fmt/format.h>
#include <limits>

#include "core/error.hpp"
#include "methods/common/pca.hpp"

namespace tb {

const OptionTable<GeodesicOptions>& GeodesicOptions::table() {
  using O = GeodesicOptions;
  static const auto t =
      OptionTable<O>()
          .option("neighbours", &O::neighbours, Range::closed(2, 64), "count",
                  "k of the symmetrised k-nearest-neighbour graph the path runs on",
                  "ours: the paper names no graph; 8 is the largest k that never jumped a fold 4 point spacings "
                  "wide; its paths are about 4 % too long (tests/methods/lw/geodesic_sweep_test.cpp, "
                  "GeodesicSensitivity)")
          .option("graph_radius", &O::graph_radius, Range::closed(0.0, 1.0), "m",
                  "> 0: join every pair of points closer than this instead of the kNN graph",
                  "ours: the radius graph is the common alternative")
          .option("fragment_share", &O::fragment_share, Range::closed(0.0, 0.5), "",
                  "largest share of points outside the graph's largest component that is ignored as fragments "
                  "(key points snapped into the largest component)",
                  "ours: the paper's leaves were cleaned by hand; real scans carry stray clusters (1 % on a real "
                  "soybean leaf, 5-6 mm off the blade, where the automatic length end landed); a leaf split into "
                  "large parts should fail loudly")
          .include(KeyPointOptions::table());
  return t;
}

const OptionTable<GeodesicSmoothing>& GeodesicSmoothing::table() {
  using O = GeodesicSmoothing;
  static const auto t =
      OptionTable<O>()
          .option("path_smoothing_vertices", &O::path_smoothing_vertices, Range::closed(0, 50), "count",
                  "half-window of the moving average over the path's vertices (0: none)",
                  "ours: 4 leaves ±1.3 % from 0 to 3 mm of noise at 1-4 points/mm² "
                  "(tests/methods/lw/geodesic_sweep_test.cpp, GeodesicZigzag)")
          .option("smoothing_passes", &O::smoothing_passes, Range::closed(0, 10), "count",
                  "passes projecting every point onto its neighbourhood's plane before the search (0: none)",
                  "ours: off; removes the noise zigzag but not the graph stretch, and shrinks the leaf at >= 2 mm "
                  "noise")
          .option("smoothing_neighbours", &O::smoothing_neighbours, Range::closed(3, 100), "count",
                  "neighbours of each local plane fit", "ours: 24 averages the normal noise down about fivefold");
  return t;
}

namespace {  // file-local helpers (internal linkage: no clash with other files' helpers)

std::string graph_name(const GeodesicOptions& o) {
  return o.graph_radius > 0.0 ? fmt::format("radius {:g} mm", o.graph_radius * 1e3)
                              : fmt::format("symmetric {}-NN", o.neighbours);
}

// Which points the key points may snap to: all, or only the largest
// component of the graph when the rest are fragments small enough to ignore.
struct Snapping {
  Components components;
  std::uint32_t main = 0;        // label of the largest component
  bool main_only = false;        // snap into `main` only
};

Snapping snapping(const GeodesicGraph& g, const GeodesicOptions& o) {
  Snapping s;
  s.components = connected_components(g.graph);
  const auto& sizes = s.components.sizes;
  s.main = static_cast<std::uint32_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  const std::size_t outside = g.graph.vertex_count() - sizes[s.main];
  s.main_only = outside > 0 && static_cast<double>(outside) <= o.fragment_share * static_cast<double>(g.graph.vertex_count());
  return s;
}

// One key-point pair: snap both to graph vertices, search, and on failure say
// which components the ends fell into.
GeodesicPath measure_path(const std::string& id, GeodesicSearch search, const char* trait, const GeodesicGraph& g,
                          const Snapping& snap, const Vec3& from, const Vec3& to, const GeodesicOptions& o,
                          bool* moved_off_fragment) {
  const auto snap_one = [&](const Vec3& p) {
    const std::uint32_t v = g.vertex_near(p);
    if (!snap.main_only || snap.components.label[v] == snap.main) return v;
    *moved_off_fragment = true;
    std::uint32_t best = v;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < g.points.size(); ++i)
      if (snap.components.label[i] == snap.main && (g.points[i] - p).squaredNorm() < best_d)
        best_d = (g.points[i] - p).squaredNorm(), best = static_cast<std::uint32_t>(i);
    return best;
  };
  const std::uint32_t s = snap_one(from), t = snap_one(to);
  const auto positions = g.vertex_positions();
  const ShortestPath path = search == GeodesicSearch::AStar ? astar(g.graph, positions, s, t) : dijkstra(g.graph, s, t);
  if (!path.reached()) {
    const Components& c = snap.components;
    fail(fmt::format("{}: the {} key points are not connected in the {} graph: the start lies in a component of {} "
                     "points, the end in one of {} ({} components over {} points); raise neighbours or set "
                     "graph_radius",
                     id, trait, graph_name(o), c.sizes[c.label[s]], c.sizes[c.label[t]], c.sizes.size(),
                     g.graph.vertex_count()));
  }
  GeodesicPath out;
  out.length = path.length;
  out.expanded = path.expanded;
  out.points.reserve(path.vertices.size());
  for (auto v : path.vertices) out.points.push_back(positions[v]);
  return out;
}

}  // namespace

GeodesicResult geodesic_leaf_paths(const Sample& leaf, GeodesicSearch search, const GeodesicOptions& o,
                                   const GeodesicSmoothing& smoothing, const std::string& id) {
  const PcaFrame frame = pca_frame(leaf.cloud.points, id);  // fewer than 3, coincident, collinear: refused here
  GeodesicResult r;
  r.key_points = leaf_key_points(leaf, frame, o.use_sample_key_points);
  const GeodesicGraph g = geodesic_graph(leaf.cloud.points, o, smoothing, id);
  r.graph_edges = g.graph.arc_count() / 2;
  const Snapping snap = snapping(g, o);
  r.length_path = measure_path(id, search, "leaf_length", g, snap, r.key_points.length_start, r.key_points.length_end,
                               o, &r.moved_off_fragment);
  r.width_path = measure_path(id, search, "leaf_width", g, snap, r.key_points.width_start, r.key_points.width_end, o,
                              &r.moved_off_fragment);
  if (smoothing.path_smoothing_vertices > 0)
    for (GeodesicPath* path : {&r.length_path, &r.width_path}) {
      path->points = moving_average(path->points, smoothing.path_smoothing_vertices);
      double sum = 0.0;
      for (std::size_t i = 1; i < path->points.size(); ++i) sum += (path->points[i] - path->points[i - 1]).norm();
      path->length = sum;
    }
  r.leaf_length = r.length_path.length;
  r.leaf_width = r.width_path.length;
  return r;
}

Measurement geodesic_measurement(const GeodesicResult& r, const GeodesicOptions& o) {
  Measurement out;
  out.values[Trait::LeafLength] = r.leaf_length;
  out.values[Trait::LeafWidth] = r.leaf_width;
  out.details["graph_edges"] = static_cast<double>(r.graph_edges);
  out.details["length_expanded"] = static_cast<double>(r.length_path.expanded);
  out.details["width_expanded"] = static_cast<double>(r.width_path.expanded);
  out.notes.push_back(r.key_points.note());
  out.notes.push_back("graph: " + graph_name(o));
  if (r.moved_off_fragment)
    out.notes.push_back("key points: snapped into the largest graph component (fragments ignored)");
  return out;
}

std::uint32_t GeodesicGraph::vertex_near(const Vec3& p) const {
  // Snapped to the nearest *measured* point: the key point names one, and
  // the smoothed cloud keeps the vertex ids of the measured one.
  return static_cast<std::uint32_t>(nearest_point(points, p));
}

GeodesicGraph geodesic_graph(std::span<const Vec3> points, const GeodesicOptions& o, const GeodesicSmoothing& smoothing,
                             const std::string& method) {
  GeodesicOptions::table().check(o);
  GeodesicSmoothing::table().check(smoothing);
  GeodesicGraph g;
  // A Morton-ordered copy: neighbours in space become neighbours in memory,
  // for the k-d tree queries and for the searches (performance.md: 3x at 1M).
  const auto order = morton_order(points);
  g.points.resize(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) g.points[i] = points[order[i]];
  if (smoothing.smoothing_passes == 0) {
    g.graph = neighbourhood_graph(g.points, {o.neighbours, o.graph_radius}, method);
    return g;
  }
  // One kNN table for both the smoothing and the graph: the projection moves
  // points along the normal by about the noise, which barely changes who is
  // whose neighbour.
  const int k_table =
      o.graph_radius > 0.0 ? smoothing.smoothing_neighbours : std::max(o.neighbours, smoothing.smoothing_neighbours);
  const KnnTable table = nearest_neighbours(g.points, k_table, method);
  g.smoothed = project_onto_local_planes(g.points, table,
                                         std::min<std::size_t>(smoothing.smoothing_neighbours, table.k),
                                         smoothing.smoothing_passes);
  g.graph = o.graph_radius > 0.0
                ? radius_graph(g.smoothed, o.graph_radius, method)
                : symmetric_knn_graph(table, std::min<std::size_t>(o.neighbours, table.k), g.smoothed);
  return g;
}

std::vector<Vec3> project_onto_local_planes(std::span<const Vec3> points, const KnnTable& table, std::size_t k,
                                            int passes) {
  if (k > table.k) fail(fmt::format("local plane projection: asked for {} neighbours of a table with {}", k, table.k));
  if (points.size() != table.size())
    fail(fmt::format("local plane projection: {} points for a table of {} rows", points.size(), table.size()));
  std::vector<Vec3> current(points.begin(), points.end()), next(points.size());
  for (int pass = 0; pass < passes; ++pass) {
    for (std::size_t i = 0; i < current.size(); ++i) {
      // Offsets from the point itself: the covariance keeps its precision on
      // a leaf far from the origin.
      const Vec3 p = current[i];
      const auto row = table.row(i);
      Vec3 mean = Vec3::Zero();
      for (std::size_t c = 0; c < k; ++c) mean += current[row[c]] - p;
      mean /= static_cast<double>(k + 1);  // the point itself contributes the offset 0
      Eigen::Matrix3d cov = mean * mean.transpose();
      for (std::size_t c = 0; c < k; ++c) {
        const Vec3 d = current[row[c]] - p - mean;
        cov.noalias() += d * d.transpose();
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
      eig.computeDirect(cov);
      const Vec3 lambda = eig.eigenvalues();  // ascending
      if (!(lambda(1) > 1e-12 * lambda(2))) {
        next[i] = p;  // no plane: coincident or collinear neighbours
        continue;
      }
      const Vec3 n = eig.eigenvectors().col(0);
      next[i] = p + mean.dot(n) * n;  // onto the plane through p + mean with normal n
    }
    std::swap(current, next);
  }
  return current;
}

std::vector<Vec3> moving_average(std::span<const Vec3> polyline, int half_window) {
  std::vector<Vec3> out(polyline.begin(), polyline.end());
  const auto n = static_cast<std::ptrdiff_t>(polyline.size());
  // Offsets from the vertex itself, not running sums: no precision lost on a
  // leaf far from the origin. O(n w) with w <= 50.
  for (std::ptrdiff_t i = 1; i + 1 < n; ++i) {
    const std::ptrdiff_t w = std::min<std::ptrdiff_t>({half_window, i, n - 1 - i});
    if (w == 0) continue;
    Vec3 sum = Vec3::Zero();
    for (std::ptrdiff_t j = i - w; j <= i + w; ++j) sum += polyline[j] - polyline[i];
    out[i] = polyline[i] + sum / static_cast<double>(2 * w + 1);
  }
  return out;
}

}  // namespace tb
