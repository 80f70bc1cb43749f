// mvs-ornamentals' leaf segmentation stages at 10k, 100k and 688k points
// (the paper's Maranta sample 1 after preprocessing, III-A; its Table IV:
// stem removal 31.5 s, leaf segmentation 18.0 s on its hardware), each
// beside PCL's equivalent in the same run:
//   seg.stem_don: ours (nanoflann + TBB: one radius search for both DoN
//       scales, concurrent union-find clusters) against remove_stems_don_pcl
//       (NormalEstimation at r1 and r2, DifferenceOfNormalsEstimation,
//       EuclideanClusterExtraction, KdTreeFLANN fill-back; one thread).
//   seg.overlap_curvature: ours against PCL's NormalEstimation with k = 20
//       (its curvature field is the same l3 / sum), one thread.
//   seg.region_growing: ours against PCL's NormalEstimation + RegionGrowing.
//   the floor: nanoflann kNN k = 20 over every point (performance.md: the
//       neighbour-search-bound target is within 2x of it).
// The scene: a tube stem (radius 5 mm, 0.3 m), 20 leaves (ellipses 0.12 x
// 0.05 m, tilted 20-60 deg, in a spiral up the stem) on thin petioles,
// random points with noise 0.15 x the sampling step sqrt(area / n) (0.16
// mm at 100k); the density scales with n, so the spacing, the radii and
// the noise shrink with it and every neighbourhood holds about the same
// number of points at every n.
#include <benchmark/benchmark.h>

#include <pcl/features/normal_3d.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <cmath>
#include <map>
#include <numbers>

#include "core/random.hpp"
#include "methods/common/graph.hpp"
#include "methods/stage/seg/overlap_curvature.hpp"
#include "methods/stage/seg/region_growing.hpp"
#include "methods/stage/seg/stem_don.hpp"

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<tb::Vec3> plant_scene(std::size_t n) {
  tb::Rng rng(23);
  std::vector<tb::Vec3> pts;
  pts.reserve(n);
  constexpr int kLeaves = 20;
  // Areas: stem 2 pi 0.005 x 0.3, petioles 20 x 2 pi 0.0015 x 0.06, leaves
  // 20 x pi 0.06 x 0.025: pick a part by area.
  const double stem_area = 2 * kPi * 0.005 * 0.3, petiole_area = kLeaves * 2 * kPi * 0.0015 * 0.06,
               leaf_area = kLeaves * kPi * 0.06 * 0.025, total = stem_area + petiole_area + leaf_area;
  // Noise a fixed fraction of the sampling step, so that every size is the
  // same scene at another density (a fixed noise would swamp the DoN's r1
  // = 2 spacings at 688k points).
  const double noise = 0.15 * std::sqrt(total / static_cast<double>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const double u = rng.uniform() * total;
    tb::Vec3 p;
    if (u < stem_area) {
      const double th = rng.uniform(0, 2 * kPi);
      p = tb::Vec3(0.005 * std::cos(th), 0.005 * std::sin(th), rng.uniform(0, 0.3));
    } else {
      const int leaf = static_cast<int>(rng.below(kLeaves));
      const double az = leaf * 137.5 * kPi / 180.0, height = 0.05 + 0.012 * leaf,
                   tilt = (20.0 + 40.0 * ((leaf * 7) % kLeaves) / kLeaves) * kPi / 180.0;
      const tb::Vec3 out(std::cos(az), std::sin(az), 0), side(-std::sin(az), std::cos(az), 0);
      const tb::Vec3 base = tb::Vec3(0, 0, height) + 0.005 * out;
      if (u < stem_area + petiole_area) {
        const double t = rng.uniform(0, 0.06), th = rng.uniform(0, 2 * kPi);
        const tb::Vec3 axis = (out + 0.3 * tb::Vec3::UnitZ()).normalized();
        const tb::Vec3 n1 = side, n2 = axis.cross(side);
        p = base + t * axis + 0.0015 * (std::cos(th) * n1 + std::sin(th) * n2);
      } else {
        const tb::Vec3 axis = std::cos(tilt) * out + std::sin(tilt) * tb::Vec3::UnitZ();
        const tb::Vec3 start = base + 0.06 * (out + 0.3 * tb::Vec3::UnitZ()).normalized();
        const double r = std::sqrt(rng.uniform()), th = rng.uniform(0, 2 * kPi);
        p = start + (0.06 + 0.06 * r * std::cos(th)) * axis + 0.025 * r * std::sin(th) * side;
      }
    }
    pts.push_back(p + noise * tb::Vec3(rng.normal(), rng.normal(), rng.normal()));
  }
  return pts;
}

const std::vector<tb::Vec3>& scene(const benchmark::State& state) {
  static std::map<std::int64_t, std::vector<tb::Vec3>> cache;
  auto it = cache.find(state.range(0));
  if (it == cache.end()) it = cache.emplace(state.range(0), plant_scene(static_cast<std::size_t>(state.range(0)))).first;
  return it->second;
}

// The canopy (leaf points after ours) for the segmentation benchmarks.
const std::vector<tb::Vec3>& canopy(const benchmark::State& state) {
  static std::map<std::int64_t, std::vector<tb::Vec3>> cache;
  auto it = cache.find(state.range(0));
  if (it == cache.end()) {
    const auto& pts = scene(state);
    const auto r = tb::remove_stems_don(pts);
    std::vector<tb::Vec3> leaf;
    for (auto i : r.leaf) leaf.push_back(pts[i]);
    const auto ov = tb::remove_overlap_curvature(leaf);
    std::vector<tb::Vec3> kept;
    for (auto i : ov.kept) kept.push_back(leaf[i]);
    it = cache.emplace(state.range(0), std::move(kept)).first;
  }
  return it->second;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const std::vector<tb::Vec3>& pts) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : pts)
    c->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  return c;
}

void BM_stem_don_ours(benchmark::State& state) {
  const auto& pts = scene(state);
  for (auto _ : state) benchmark::DoNotOptimize(tb::remove_stems_don(pts).stem.size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_stem_don_pcl(benchmark::State& state) {
  const auto& pts = scene(state);
  for (auto _ : state) benchmark::DoNotOptimize(tb::remove_stems_don_pcl(pts).stem.size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_knn20_nanoflann(benchmark::State& state) {
  const auto& pts = scene(state);
  for (auto _ : state) benchmark::DoNotOptimize(tb::nearest_neighbours(pts, 20, "bench").indices.size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_overlap_curvature_ours(benchmark::State& state) {
  const auto& pts = scene(state);
  for (auto _ : state) benchmark::DoNotOptimize(tb::remove_overlap_curvature(pts).overlap.size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_pcl_normals_k20(benchmark::State& state) {
  const auto cloud = to_pcl(scene(state));
  for (auto _ : state) {
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>(false));
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(cloud);
    ne.setSearchMethod(tree);
    ne.setKSearch(20);
    pcl::PointCloud<pcl::Normal> normals;
    ne.compute(normals);
    std::size_t high = 0;
    for (const auto& nv : normals) high += 3 * nv.curvature > 0.3f;
    benchmark::DoNotOptimize(high);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_region_growing_ours(benchmark::State& state) {
  const auto& pts = canopy(state);
  for (auto _ : state) benchmark::DoNotOptimize(tb::grow_leaf_regions(pts).regions.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pts.size()));
  state.counters["points"] = static_cast<double>(pts.size());
}

void BM_region_growing_pcl(benchmark::State& state) {
  const auto& pts = canopy(state);
  for (auto _ : state) benchmark::DoNotOptimize(tb::grow_leaf_regions_pcl(pts).regions.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pts.size()));
  state.counters["points"] = static_cast<double>(pts.size());
}

}  // namespace

BENCHMARK(BM_stem_don_ours)->Arg(10'000)->Arg(100'000)->Arg(688'374)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_stem_don_pcl)->Arg(10'000)->Arg(100'000)->Arg(688'374)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_knn20_nanoflann)->Arg(10'000)->Arg(100'000)->Arg(688'374)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_overlap_curvature_ours)->Arg(10'000)->Arg(100'000)->Arg(688'374)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_pcl_normals_k20)->Arg(10'000)->Arg(100'000)->Arg(688'374)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_region_growing_ours)->Arg(10'000)->Arg(100'000)->Arg(688'374)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_region_growing_pcl)->Arg(10'000)->Arg(100'000)->Arg(688'374)->Unit(benchmark::kMillisecond);
