// The parts the plane-family length and width methods (lw.cross_section,
// lw.cutting_plane, lw.boundary_polygon, lw.chord) share, timed apart at
// 10k, 100k and 1M points: the median point spacing that sets the default
// slab (grid over the PCA plane, 2048 queries) and one slab cut at a fixed
// half-width. The methods themselves: catalogue/lw.* (catalogue_bench.cpp,
// the same leaf); pca_bench.cpp's PCL covariance is the two-pass floor
// every method here pays for its PCA frame.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <map>

#include "methods/common/pca.hpp"
#include "methods/common/slab_polyline.hpp"
#include "methods/lw/boundary_polygon.hpp"
#include "methods/lw/chord.hpp"
#include "methods/lw/cross_section.hpp"
#include "methods/lw/cutting_plane.hpp"
#include "support/bench_samples.hpp"

namespace {

// The shared bench leaf (tests/support/bench_samples.hpp): 20 x 8 cm, bent
// onto R = 0.2 m, 35 deg, 0.5 mm noise.
const tb::Sample& leaf(std::size_t n) { return tb::test::bench_leaf(n); }

const tb::Sample& sample_of(const benchmark::State& state) { return leaf(static_cast<std::size_t>(state.range(0))); }

// The default slab's scale: grid over the PCA (u, v) plane, 2048 queries.
void BM_median_neighbour_spacing(benchmark::State& state) {
  const auto& s = sample_of(state);
  const auto frame = tb::pca_frame(s.cloud.points, "bench");
  for (auto _ : state) benchmark::DoNotOptimize(tb::median_neighbour_spacing(s.cloud.points, frame, "bench"));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// One cut (the length plane of lw.cross_section) at the half-width the
// method would choose, computed outside the timed loop.
void BM_slab_polyline(benchmark::State& state) {
  const auto& s = sample_of(state);
  const auto frame = tb::pca_frame(s.cloud.points, "bench");
  const double h = tb::median_neighbour_spacing(s.cloud.points, frame, "bench");
  const tb::Vec3 a = *s.key_points.base, b = *s.key_points.tip;
  const tb::Vec3 n = (b - a).cross(frame.axis(2));
  for (auto _ : state)
    benchmark::DoNotOptimize(
        tb::slab_polyline(s.cloud.points, a, b, n, {h, 0.0, true, frame.axis(2)}, "bench", "length").length);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

}  // namespace

BENCHMARK(BM_median_neighbour_spacing)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_slab_polyline)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
