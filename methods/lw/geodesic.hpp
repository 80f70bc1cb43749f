// lw.geodesic_dijkstra, lw.geodesic_astar (eggplant-lw 2.2) and our
// lw.geodesic_dijkstra_smoothed: leaf length and width as the shortest path
// over the leaf points between the length key points (p_lstart, p_lend) and
// between the width key points (p_wstart, p_wend).
//
// The paper: "the starting point and the end point of the measurement must be
// provided to find the line connecting two points according to the shortest
// path principle, such as A* [49], Dijkstra [50]"; A* with the Euclidean
// distance as heuristic; key points as for the cross-section method
// (methods/common/key_points.hpp); "the points obtained by A*, Dijkstra
// method are all on the original point cloud". It does not say how the points
// are joined: ours is the symmetrised kNN graph, k = 8, or a radius graph
// (methods/common/graph.hpp; k justified by tests/methods/geodesic_zigzag_test.cpp,
// GeodesicSensitivity). Key points that are not leaf points (sample truth
// lies on the true surface) are snapped to the nearest point.
//
// What it measures: the length of a polyline of chords between leaf points.
// It is never below the straight distance between the snapped ends; on a
// leaf bent along its midrib it follows the arc (the leaf_length truth), not
// the chord. Two biases, both properties of the method (performance.md; the
// paper notes "fluctuations between adjacent point p_i and p_i+1"), measured
// in tests/methods/geodesic_zigzag_test.cpp (GeodesicZigzag) and reported, not
// hidden:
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
// lw.geodesic_dijkstra_smoothed (ours, never a silent change to the paper's
// method) replaces every vertex of the Dijkstra path by the mean of its 9
// path neighbours (path_smoothing_vertices = 4), which removes both biases:
// within ±1.3 % of the truth from 0 to 3 mm of noise. It can also project
// the cloud onto local planes first (smoothing_passes; off by default):
// that removes the noise zigzag but not the graph stretch, and from 2 mm of
// noise at 1 point/mm² its tilted plane fits shrink the leaf (GeodesicZigzag
// prints all four). The moving average would also flatten real surface
// waves shorter than its window (about 9 point spacings).
//
// Cost: Morton-ordering a copy of the points, one kNN query per point,
// O(n log n); each search a binary-heap Dijkstra or A* that stops at the
// goal, O((V + E) log V). (eggplant-lw 2.2 quotes Dijkstra as O(n²).)
// Measured (tests/bench/geodesic_bench.cpp, 2 vCPUs): the whole method 17 ms
// at 10k points, 0.21 s at 100k, 3.1 s at 1M, the graph build 1.3-1.6x a
// Morton-ordered plain nanoflann kNN of the same k and faster than one in
// random order. Tip to tip, Dijkstra expands nearly every vertex; A*
// expands 40-80 % of them (fewer on clean leaves) but costs more per vertex,
// so on noisy clouds it is no faster.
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

// Options of lw.geodesic_dijkstra and lw.geodesic_astar.
struct GeodesicOptions {
  // k of the symmetrised kNN graph, 2-64; ours (the paper names no graph):
  // 8 is the largest k that never jumped the gap of a leaf folded back on
  // itself 4 point spacings apart (2 mm at 4 points/mm²; 10 does), while 3
  // and fewer disconnect leaves and 4 stretches paths by 16 %
  // (GeodesicSensitivity).
  int neighbours = 8;
  // m, 0-1; > 0 replaces the kNN graph by the radius graph; ours.
  double graph_radius = 0.0;
  // 0-0.5; ours: when the points outside the graph's largest component are
  // at most this share of all points, they are taken for fragments (stray
  // clusters of a segmentation) and the key points are snapped into the
  // largest component; above it, key points in different components are an
  // error. 0.05: a real soybean leaf of ../shared/data/real carries 1 % in two
  // clusters 5-6 mm off the blade, on which the automatic length end landed,
  // while a leaf split into large parts should fail loudly, not be measured
  // in part.
  double fragment_share = 0.05;
  // Key points from the sample when it has them, else eggplant-lw 2.2's
  // automatic rule (methods/common/key_points.hpp).
  bool use_sample_key_points = true;
};

// Options of lw.geodesic_dijkstra_smoothed (ours): the graph options above,
// the cloud smoothing before the search and the path smoothing after it.
struct SmoothedGeodesicOptions : GeodesicOptions {
  // Half-window of the moving average over the path's vertices, 0-50 (0:
  // none); ours: 4 leaves ±1.3 % over 0-3 mm noise at 1-4 points/mm²; 2
  // leaves up to 2.5 % too long, 8 up to 1.9 % too short.
  int path_smoothing_vertices = 4;
  // Cloud projection passes before the graph is built, 0-10 (0: none); ours:
  // off, since the path smoothing alone is more robust (see above).
  int smoothing_passes = 0;
  // Neighbours (besides the point) of each local plane fit, 3-100; ours: 24
  // averages 0.5 mm noise down to about 0.1 mm at 1-4 points/mm².
  int smoothing_neighbours = 24;
};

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

[[nodiscard]] GeodesicResult lw_geodesic_dijkstra(const Sample& leaf, const GeodesicOptions& options = {});
[[nodiscard]] GeodesicResult lw_geodesic_astar(const Sample& leaf, const GeodesicOptions& options = {});
[[nodiscard]] GeodesicResult lw_geodesic_dijkstra_smoothed(const Sample& leaf,
                                                           const SmoothedGeodesicOptions& options = {});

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

// Throws tb::Error naming `method` on options out of range. The graph
// options of `options` apply; its cloud smoothing too (smoothing_passes > 0);
// its path smoothing is the search's business.
[[nodiscard]] GeodesicGraph geodesic_graph(std::span<const Vec3> points, const SmoothedGeodesicOptions& options,
                                           const std::string& method);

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

void register_lw_geodesic_methods(MethodCatalogue& registry);

}  // namespace tb
