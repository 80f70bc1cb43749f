// The cleanup and smoothing stages (methods/stage/filter/voxel.hpp, mls.hpp,
// mie.hpp) at 10k, 100k and 1M points, each beside PCL's equivalent in the
// same run (performance.md's cloud: an elliptic leaf 12 x 6 cm bent on a
// 10 cm arc, 0.5 mm noise, points in random order; plus 1 % outliers in a box
// 5 cm around it):
//   the floor: our spatial index (Morton copy + nanoflann tree) and one
//       k = 11 query per point, in parallel;
//   filter.statistical_outlier (k = 10, alpha = 10) vs PCL
//       StatisticalOutlierRemoval;
//   filter.radius_outlier (5 mm, 5) vs PCL RadiusOutlierRemoval;
//   filter.voxel (0.0078 m and 1 mm) vs PCL VoxelGrid;
//   smooth.mls (r = 10 mm) vs PCL MovingLeastSquares (order 2, one thread):
//       ours at 10k and 100k, PCL at 10k only (on this fixed leaf the ball's
//       points grow with n: PCL took 88 s at 100k on an idle machine,
//       performance.md, and 100x its 10k time here: minutes; at 1M a 10 mm
//       ball holds ~55000 points);
//   filter.mie (stand-in) on the leaf doubled 3 mm along its normal, 10k
//       and 100k.
// Ours run on all cores (TBB), PCL's filters are single-threaded; times are
// wall-clock (UseRealTime), the PCL cloud is built outside the timed loop.
#include <benchmark/benchmark.h>

#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/mls.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <map>

#include "core/random.hpp"
#include "methods/stage/common/morton_point_index.hpp"
#include "methods/stage/filter/mie.hpp"
#include "methods/stage/filter/radius_outlier.hpp"
#include "methods/stage/filter/statistical_outlier.hpp"
#include "methods/stage/filter/voxel.hpp"
#include "methods/stage/smooth/mls.hpp"

namespace {

struct Cloud {
  tb::PointCloud cloud;
  pcl::PointCloud<pcl::PointXYZ>::Ptr pcl;
};

// performance.md's leaf: an ellipse with semi-axes 6 x 3 cm, uniform by
// area, its midrib (x) bent onto an arc of radius 10 cm, Gaussian noise
// along the surface normal; random order.
std::vector<tb::Vec3> bent_leaf(std::size_t n, double noise, double lift, tb::Rng& rng) {
  constexpr double a = 0.06, b = 0.03, bend = 0.1;
  std::vector<tb::Vec3> pts;
  while (pts.size() < n) {
    const double u = rng.uniform(-a, a), v = rng.uniform(-b, b);
    if ((u / a) * (u / a) + (v / b) * (v / b) > 1.0) continue;
    const double phi = u / bend, h = lift + rng.normal(0.0, noise);
    const tb::Vec3 normal(-std::sin(phi), 0.0, std::cos(phi));
    pts.push_back(tb::Vec3(bend * std::sin(phi), v, bend * (1.0 - std::cos(phi))) + h * normal);
  }
  return pts;
}

const Cloud& leaf(std::size_t n, bool doubled = false) {
  static std::map<std::pair<std::size_t, bool>, Cloud> cache;
  const auto key = std::pair{n, doubled};
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  tb::Rng rng(17);
  Cloud c;
  if (doubled) {
    // Two layers 3 mm apart along the normal, as if the other side's view
    // scattered inside the leaf.
    c.cloud.points = bent_leaf(n / 2, 0.0005, 0.0, rng);
    const auto other = bent_leaf(n - n / 2, 0.0005, 0.003, rng);
    c.cloud.points.insert(c.cloud.points.end(), other.begin(), other.end());
  } else {
    c.cloud.points = bent_leaf(n - n / 100, 0.0005, 0.0, rng);
    tb::Vec3 lo = c.cloud.points[0], hi = lo;
    for (const auto& p : c.cloud.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    for (std::size_t i = c.cloud.size(); i < n; ++i)
      c.cloud.points.emplace_back(rng.uniform(lo.x() - 0.05, hi.x() + 0.05), rng.uniform(lo.y() - 0.05, hi.y() + 0.05),
                                  rng.uniform(lo.z() - 0.05, hi.z() + 0.05));
  }
  c.pcl.reset(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : c.cloud.points) c.pcl->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  return cache.emplace(key, std::move(c)).first->second;
}

std::size_t size_of(const benchmark::State& state) { return static_cast<std::size_t>(state.range(0)); }

void BM_knn_floor(benchmark::State& state) {
  const auto& c = leaf(size_of(state)).cloud;
  for (auto _ : state) {
    const tb::MortonPointIndex index(c.points, 16);
    std::vector<double> out(c.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, c.size(), 1024), [&](const auto& r) {
      std::uint32_t pos[11];
      double d2[11];
      for (std::size_t p = r.begin(); p != r.end(); ++p) {
        index.knn(index.sorted()[p], 11, pos, d2);
        out[p] = d2[10];
      }
    });
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_sor_ours(benchmark::State& state) {
  const auto& c = leaf(size_of(state)).cloud;
  for (auto _ : state) benchmark::DoNotOptimize(tb::statistical_outlier_keep(c.points, 10, 10.0).size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_sor_pcl(benchmark::State& state) {
  const auto& c = leaf(size_of(state));
  for (auto _ : state) {
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
    sor.setInputCloud(c.pcl);
    sor.setMeanK(10);
    sor.setStddevMulThresh(10.0);
    pcl::Indices kept;
    sor.filter(kept);
    benchmark::DoNotOptimize(kept.size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_ror_ours(benchmark::State& state) {
  const auto& c = leaf(size_of(state)).cloud;
  for (auto _ : state) benchmark::DoNotOptimize(tb::radius_outlier_keep(c.points, 0.005, 5).size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_ror_pcl(benchmark::State& state) {
  const auto& c = leaf(size_of(state));
  for (auto _ : state) {
    pcl::RadiusOutlierRemoval<pcl::PointXYZ> ror;
    ror.setInputCloud(c.pcl);
    ror.setRadiusSearch(0.005);
    ror.setMinNeighborsInRadius(5);
    pcl::Indices kept;
    ror.filter(kept);
    benchmark::DoNotOptimize(kept.size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_voxel_ours(benchmark::State& state) {
  const auto& c = leaf(size_of(state)).cloud;
  const double spacing = static_cast<double>(state.range(1)) * 1e-4;
  for (auto _ : state) benchmark::DoNotOptimize(tb::voxel_filter(c, spacing).cloud.size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_voxel_pcl(benchmark::State& state) {
  const auto& c = leaf(size_of(state));
  const float spacing = static_cast<float>(state.range(1)) * 1e-4f;
  for (auto _ : state) {
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(c.pcl);
    grid.setLeafSize(spacing, spacing, spacing);
    pcl::PointCloud<pcl::PointXYZ> out;
    grid.filter(out);
    benchmark::DoNotOptimize(out.size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_mls_ours(benchmark::State& state) {
  const auto& c = leaf(size_of(state)).cloud;
  tb::MlsOptions o;
  o.radius = 0.01;
  for (auto _ : state) benchmark::DoNotOptimize(tb::mls_smooth(c, o).cloud.size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_mls_pcl(benchmark::State& state) {
  const auto& c = leaf(size_of(state));
  for (auto _ : state) {
    pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ> mls;
    mls.setInputCloud(c.pcl);
    mls.setSearchRadius(0.01);
    mls.setPolynomialOrder(2);
    mls.setComputeNormals(false);
    pcl::PointCloud<pcl::PointXYZ> out;
    mls.process(out);
    benchmark::DoNotOptimize(out.size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_mie_ours(benchmark::State& state) {
  const auto& c = leaf(size_of(state), true).cloud;
  std::size_t moved = 0;
  for (auto _ : state) {
    const auto r = tb::mie_collapse(c.points);
    moved = r.moved_points;
    benchmark::DoNotOptimize(r.points.data());
  }
  state.counters["moved"] = static_cast<double>(moved);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

}  // namespace

BENCHMARK(BM_knn_floor)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_sor_ours)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_sor_pcl)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ror_ours)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ror_pcl)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_voxel_ours)->ArgsProduct({{10'000, 100'000, 1'000'000}, {78, 10}})->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_voxel_pcl)->ArgsProduct({{10'000, 100'000, 1'000'000}, {78, 10}})->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_mls_ours)->Arg(10'000)->Arg(100'000)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_mls_pcl)->Arg(10'000)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_mie_ours)->Arg(10'000)->Arg(100'000)->UseRealTime()->Unit(benchmark::kMillisecond);
