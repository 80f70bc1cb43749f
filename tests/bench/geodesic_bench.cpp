// The geodesic length and width methods (eggplant-lw 2.2) at 10k, 100k and
// 1M points: the graph build timed apart from the searches, beside a plain
// nanoflann kNN of the same k (the reference; performance.md's target is
// neighbour-search-bound work within 2x of it), with and without Morton
// ordering; the whole methods are catalogue/lw.geodesic_* (catalogue_bench.cpp).
// The shared bench leaf (0.5 mm noise, points in random order), as
// performance.md's reference figures.
#include <benchmark/benchmark.h>

#include <map>
#include <nanoflann.hpp>

#include "methods/common/key_points.hpp"
#include "methods/lw/geodesic_astar.hpp"
#include "methods/lw/geodesic_dijkstra.hpp"
#include "methods/lw/geodesic_dijkstra_smoothed.hpp"
#include "support/bench_samples.hpp"

namespace {

constexpr int kNeighbours = 8;  // GeodesicOptions{}.neighbours

// The shared bench leaf (tests/support/bench_samples.hpp): 20 x 8 cm, bent
// onto R = 0.2 m, 35 deg, 0.5 mm noise.
const tb::Sample& leaf(std::size_t n) { return tb::test::bench_leaf(n); }

std::size_t points_of(const benchmark::State& state) { return static_cast<std::size_t>(state.range(0)); }

struct Adaptor {
  const std::vector<tb::Vec3>& p;
  [[nodiscard]] std::size_t kdtree_get_point_count() const { return p.size(); }
  [[nodiscard]] double kdtree_get_pt(std::size_t i, std::size_t d) const { return p[i][static_cast<int>(d)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const {
    return false;
  }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Adaptor>, Adaptor, 3>;

// The reference: what a nanoflann user writes for "k nearest of every
// point": build the tree, query each point for k + 1 (itself included).
std::size_t plain_knn(const std::vector<tb::Vec3>& pts) {
  const Adaptor a{pts};
  Tree tree(3, a, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  std::uint32_t idx[kNeighbours + 1];
  double d2[kNeighbours + 1];
  std::size_t sum = 0;
  for (const auto& p : pts) sum += tree.knnSearch(p.data(), kNeighbours + 1, idx, d2) + idx[kNeighbours];
  return sum;
}

void BM_nanoflann_knn_reference(benchmark::State& state) {
  const auto& pts = leaf(points_of(state)).cloud.points;
  for (auto _ : state) benchmark::DoNotOptimize(plain_knn(pts));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// The same after Morton-ordering a copy (the ordering inside the loop).
void BM_nanoflann_knn_morton(benchmark::State& state) {
  const auto& pts = leaf(points_of(state)).cloud.points;
  for (auto _ : state) {
    const auto order = tb::morton_order(pts);
    std::vector<tb::Vec3> sorted(pts.size());
    for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = pts[order[i]];
    benchmark::DoNotOptimize(plain_knn(sorted));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// Our graph build as the methods do it: Morton order, kNN table, symmetric
// CSR with edge lengths.
void BM_geodesic_graph(benchmark::State& state) {
  const auto& pts = leaf(points_of(state)).cloud.points;
  std::size_t arcs = 0;
  for (auto _ : state) {
    const auto g = tb::geodesic_graph(pts, {}, tb::GeodesicSmoothing::none(), "bench");
    arcs = g.graph.arc_count();
    benchmark::DoNotOptimize(g.graph.weights.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["edges_per_point"] = static_cast<double>(arcs) / 2.0 / static_cast<double>(pts.size());
}

// The same graph without the Morton ordering: the cost it saves.
void BM_geodesic_graph_unsorted(benchmark::State& state) {
  const auto& pts = leaf(points_of(state)).cloud.points;
  for (auto _ : state) {
    const auto table = tb::nearest_neighbours(pts, kNeighbours, "bench");
    const auto g = tb::symmetric_knn_graph(table, table.k, pts);
    benchmark::DoNotOptimize(g.weights.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// With the cloud smoothing of lw.geodesic_dijkstra_smoothed switched on
// (k = 24 table, one projection pass): off by default, timed for its cost.
void BM_geodesic_graph_cloud_smoothed(benchmark::State& state) {
  const auto& pts = leaf(points_of(state)).cloud.points;
  tb::SmoothedGeodesicOptions o;
  o.smoothing_passes = 1;
  for (auto _ : state) {
    const auto g = tb::geodesic_graph(pts, o, o, "bench");
    benchmark::DoNotOptimize(g.graph.weights.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// Tip to tip (the length key points), on a prebuilt graph.
template <bool AStar, bool Morton>
void BM_search_tip_to_tip(benchmark::State& state) {
  const auto& s = leaf(points_of(state));
  tb::GeodesicGraph g;
  if (Morton) {
    g = tb::geodesic_graph(s.cloud.points, {}, tb::GeodesicSmoothing::none(), "bench");
  } else {
    g.points = s.cloud.points;
    g.graph = tb::symmetric_knn_graph(tb::nearest_neighbours(g.points, kNeighbours, "bench"), kNeighbours, g.points);
  }
  const auto from = g.vertex_near(*s.key_points.base), to = g.vertex_near(*s.key_points.tip);
  std::size_t expanded = 0;
  for (auto _ : state) {
    const auto p = AStar ? tb::astar(g.graph, g.points, from, to) : tb::dijkstra(g.graph, from, to);
    expanded = p.expanded;
    benchmark::DoNotOptimize(p.length);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["expanded_share"] = static_cast<double>(expanded) / static_cast<double>(g.points.size());
}

}  // namespace

#define TB_SIZES ->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->UseRealTime()
BENCHMARK(BM_nanoflann_knn_reference) TB_SIZES;
BENCHMARK(BM_nanoflann_knn_morton) TB_SIZES;
BENCHMARK(BM_geodesic_graph) TB_SIZES;
BENCHMARK(BM_geodesic_graph_unsorted) TB_SIZES;
BENCHMARK(BM_geodesic_graph_cloud_smoothed) TB_SIZES;
BENCHMARK(BM_search_tip_to_tip<false, true>)->Name("BM_dijkstra_tip_to_tip") TB_SIZES;
BENCHMARK(BM_search_tip_to_tip<true, true>)->Name("BM_astar_tip_to_tip") TB_SIZES;
BENCHMARK(BM_search_tip_to_tip<false, false>)->Name("BM_dijkstra_tip_to_tip_unsorted") TB_SIZES;
