// Shortest paths over the leaf points between the length key points
// (p_lstart, p_lend) and between the width key points (p_wstart, p_wend):
// the computation behind lw.geodesic_dijkstra, lw.geodesic_astar
// (eggplant-lw 2.2) and our lw.geodesic_dijkstra_smoothed, with the options
// they share, declared once here.
//
// The paper: "the starting point and the end point of the measurement must be
// provided to find the line connecting two points according to the shortest
// path principle, such as A* [49], Dijkstra [50]"; A* with the Euclidean
// distance as heuristic; key points as for the cross-section method
// (methods/common/key_points.hpp); "the points obtained by A*, Dijkstra
// method are all on the original point cloud". It does not say how the points
// are joined: ours is the symmetrised kNN graph, k = 8, or a radius graph
// (methods/common/graph.hpp; k justified by tests/methods/lw/geodesic_sweep_test.cpp,
// GeodesicSensitivity). Key points that are not leaf points (sample truth
// lies on the true surface) are snapped to the nearest point.
//
// What it measures: the length of a polyline of chords between leaf points.
// It is never below the straight distance between the snapped ends; on a
// leaf bent along its midrib it follows the arc (the leaf_length truth), not
// the chord. Two biases, both properties of the method (performance.md; the
// paper notes "fluctuations between adjacent point p_i and p_i+1"), measured
// in tests/methods/lw/geodesic_sweep_test.cpp (GeodesicZigzag) and reported,
// not hidden:
//   - graph stretch: a kNN graph over scattered points has no straight
//     paths; with k = 8 its shortest paths are about 4 % longer than the
//     geodesic at every density (the kNN graph is scale-free: density does
//     not cure it; a fixed-radius graph does, at many more edges);
//   - noise zigzag: noise along the normal makes the path climb up and down;
//     at 0.5 mm the path is 9-11 % too long (stretch included) at 1-4
//     points/mm², more on denser clouds (the excess grows with noise / point
//     spacing), levelling off near 12 %.
// Key points are snapped to the nearest point; on a sampled leaf that point
// lies a little inside the true tip, which shortens every length method by
// a few tenths of a per cent.
//
// The smoothing (ours, lw.geodesic_dijkstra_smoothed only, never a silent
// change to the paper's methods) replaces every vertex of the path by the
// mean of its path neighbours, and can project the cloud onto local planes
// first (GeodesicSmoothing below; lw/geodesic_dijkstra_smoothed.hpp says
// what each does to the biases).
//
// Complexity: Morton-ordering a copy of the points, one kNN query per point,
// O(n log n); each search a binary-heap Dijkstra or A* that stops at the
// goal, O((V + E) log V). (eggplant-lw 2.2 quotes Dijkstra as O(n²).) Tip
// to tip, Dijkstra expands nearly every vertex; A* a band around the path
// (GeodesicAstar.ReturnsDijkstrasLengthAndPathWithFewerExpansions: under
// three quarters of Dijkstra's).
//
// Preconditions: at least 3 points, not all coincident, not collinear (the
// PCA frame of the automatic key points needs a plane); the key points of
// each trait connected in the graph, else an error naming both components'
// sizes. Small fragments off the leaf are ignored (fragment_share).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/sample.hpp"
#include "methods/common/graph.hpp"
#include "methods/common/key_points.hpp"
#include "methods/method.hpp"

namespace tb {

// The graph and key-point options of every geodesic method (ours: the paper
// names no graph). The table says why each default.
struct GeodesicOptions : KeyPointOptions {
  int neighbours = 8;            // k of the symmetrised kNN graph
  double graph_radius = 0.0;     // m; > 0 replaces the kNN graph by the radius graph
  // When the points outside the graph's largest component are at most this
  // share of all points, they are taken for fragments (stray clusters of a
  // segmentation) and the key points are snapped into the largest
  // component; above it, key points in different components are an error.
  double fragment_share = 0.05;
  [[nodiscard]] static const OptionTable<GeodesicOptions>& table();
};

// The smoothing around the search (ours): lw.geodesic_dijkstra_smoothed's
// own options. The paper's methods search with none().
struct GeodesicSmoothing {
  int path_smoothing_vertices = 4;  // half-window of the moving average over the path's vertices; 0: none
  int smoothing_passes = 0;         // cloud projection passes before the graph is built; 0: none
  int smoothing_neighbours = 24;    // neighbours (besides the point) of each local plane fit
  [[nodiscard]] static const OptionTable<GeodesicSmoothing>& table();
  // No smoothing at all: the paper's methods.
  [[nodiscard]] static GeodesicSmoothing none() { return {.path_smoothing_vertices = 0, .smoothing_passes = 0}; }
};

// Which search finds the path.
enum class GeodesicSearch { Dijkstra, AStar };

// One shortest path of a geodesic method.
struct GeodesicPath {
  double length = 0.0;          // m, sum of the chords along `points`
  std::vector<Vec3> points;     // the polyline from start to end (smoothed positions for the smoothed variant)
  std::size_t expanded = 0;     // vertices the search expanded (work done; A* <= Dijkstra)
};

struct GeodesicResult {
  double leaf_length = 0.0;     // m, = length_path.length
  double leaf_width = 0.0;      // m, = width_path.length
  GeodesicPath length_path;     // p_lstart -> p_lend
  GeodesicPath width_path;      // p_wstart -> p_wend
  LeafKeyPoints key_points;     // before snapping, with where they came from
  std::size_t graph_edges = 0;  // undirected edges of the neighbourhood graph
  // A key point's nearest point lay on a fragment (see fragment_share) and
  // it was snapped into the largest component instead.
  bool moved_off_fragment = false;
};

// Both paths of a leaf. Precondition: `options` and `smoothing` within
// their tables' ranges (the methods check them first). Throws tb::Error
// naming `method` on a degenerate leaf or key points the graph does not
// connect.
[[nodiscard]] GeodesicResult geodesic_leaf_paths(const Sample& leaf, GeodesicSearch search,
                                                 const GeodesicOptions& options, const GeodesicSmoothing& smoothing,
                                                 const std::string& method);

// What the three methods report: the traits, the key points' and the
// graph's notes, the graph's size and the searches' work as details.
[[nodiscard]] Measurement geodesic_measurement(const GeodesicResult& result, const GeodesicOptions& options);

// The graph a geodesic method searches, built once per leaf (the benchmarks
// time it apart from the searches): the points in Morton order, their
// smoothed copy when the options smooth the cloud, and the neighbourhood
// graph over those positions.
struct GeodesicGraph {
  std::vector<Vec3> points;      // the leaf points, Morton-ordered
  std::vector<Vec3> smoothed;    // their local-plane projections; empty without cloud smoothing
  NeighbourhoodGraph graph;      // vertex i is points[i]
  // Where vertex i lies: smoothed[i] when the cloud was smoothed, else points[i].
  [[nodiscard]] std::span<const Vec3> vertex_positions() const {
    return smoothed.empty() ? std::span<const Vec3>(points) : std::span<const Vec3>(smoothed);
  }
  // The vertex of the measured point nearest to p (how key points are snapped).
  [[nodiscard]] std::uint32_t vertex_near(const Vec3& p) const;
};

// The graph options of `options` apply; the cloud smoothing of `smoothing`
// too (smoothing_passes > 0); its path smoothing is the search's business.
// Throws tb::Error on options out of range (their tables' messages), or
// naming `method` on too many points.
[[nodiscard]] GeodesicGraph geodesic_graph(std::span<const Vec3> points, const GeodesicOptions& options,
                                           const GeodesicSmoothing& smoothing, const std::string& method);

// Ours: every point projected onto the least-squares plane of itself and its
// first `k` neighbours in `table` (a first-order moving least squares
// projection, O(n k)); `passes` times, each pass from the previous positions
// with the same neighbours. A point whose neighbourhood spans no plane
// (coincident or collinear neighbours) stays where it is.
[[nodiscard]] std::vector<Vec3> project_onto_local_planes(std::span<const Vec3> points, const KnnTable& table,
                                                          std::size_t k, int passes = 1);

// Ours: every inner vertex of the polyline replaced by the mean of itself and
// up to `half_window` vertices on each side (the window shrinks
// symmetrically near the ends, which stay fixed).
[[nodiscard]] std::vector<Vec3> moving_average(std::span<const Vec3> polyline, int half_window);

}  // namespace tb
