// The simulated sensors' cost: rays per second of the Embree caster, one
// Kinect v2 view and one SR4000 view of a ~200k-triangle canopy, an MVS
// scan and an ideal sampling of it. The lettuce-kinect preset's budget
// (63 plants x 18 views in under 3 minutes on 2 cores, files included)
// asks for about 0.1 s per Kinect view. Everything here runs on TBB's
// threads, so the timings are wall-clock (UseRealTime) and the rates per
// wall second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "core/random.hpp"
#include "synthetic/raycast.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/sensor_depth_camera.hpp"
#include "synthetic/sensor_ideal.hpp"
#include "synthetic/sensor_mvs.hpp"
#include "synthetic/sensor_targets.hpp"
#include "synthetic/sensor_turntable.hpp"

namespace {

const tb::Scene& canopy() {
  static const tb::Scene scene = [] {
    tb::CanopySpec spec;
    spec.leaves = 200;
    spec.triangles_per_leaf = 1000;
    return tb::canopy_scene(spec);
  }();
  return scene;
}

// The same canopy without its 4 m x 2.5 m backdrop, for the samplers (the
// backdrop alone would be 10 million ideal points).
const tb::Scene& canopy_alone() {
  static const tb::Scene scene = [] {
    tb::CanopySpec spec;
    spec.backdrop_distance = 0;
    return tb::canopy_scene(spec);
  }();
  return scene;
}

const tb::RayCaster& caster() {
  static const tb::RayCaster c(canopy());
  return c;
}

// The lettuce-kinect set-up's first view (camera 0.75 m from the plant,
// 45 deg down).
Eigen::Isometry3d kinect_pose() {
  const auto rig = tb::find_preset("lettuce-kinect").rig;
  return tb::turntable_camera_pose(rig, 0);
}

void BM_raycast_build(benchmark::State& state) {
  for (auto _ : state) {
    tb::RayCaster c(canopy());
    benchmark::DoNotOptimize(c.face_count());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(canopy().mesh.faces.size()));
}

// Camera rays of one Kinect frame cast as a batch (rays per second).
void BM_raycast_camera_rays(benchmark::State& state) {
  const auto K = tb::kinect_v2().intrinsics;
  const auto pose = kinect_pose();
  std::vector<tb::Ray> rays;
  for (int j = 0; j < K.height; ++j)
    for (int i = 0; i < K.width; ++i) {
      tb::Ray r;
      r.origin = pose.translation();
      r.direction = (pose.linear() * K.direction(i + 0.5, j + 0.5)).normalized();
      rays.push_back(r);
    }
  std::vector<tb::RayHit> hits(rays.size());
  for (auto _ : state) {
    caster().intersect(rays, hits);
    benchmark::DoNotOptimize(hits.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rays.size()));
}

// Random incoherent rays through the canopy's bounding region.
void BM_raycast_random_rays(benchmark::State& state) {
  tb::Rng rng(7);
  std::vector<tb::Ray> rays(200000);
  for (auto& r : rays) {
    r.origin = tb::Vec3(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(0.1, 0.4));
    r.direction = tb::Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
  }
  std::vector<tb::RayHit> hits(rays.size());
  for (auto _ : state) {
    caster().intersect(rays, hits);
    benchmark::DoNotOptimize(hits.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rays.size()));
}

void BM_kinect_v2_view(benchmark::State& state) {
  const auto camera = tb::kinect_v2();
  const auto pose = kinect_pose();
  tb::DepthCaptureOptions o;
  o.flying_pixels = state.range(0) != 0;
  std::size_t points = 0;
  for (auto _ : state) {
    const auto frame = tb::capture_depth(caster(), camera, pose, o);
    points = frame.cloud.size();
    benchmark::DoNotOptimize(frame.depth_mm.data());
  }
  state.counters["points"] = static_cast<double>(points);
  state.SetItemsProcessed(state.iterations() * camera.intrinsics.pixel_count());
}

void BM_sr4000_view(benchmark::State& state) {
  const auto camera = tb::sr4000();
  const auto pose = tb::turntable_camera_pose(tb::find_preset("corn-tof-v3").rig, 0);
  std::size_t points = 0;
  for (auto _ : state) {
    const auto frame = tb::capture_depth(caster(), camera, pose);
    points = frame.cloud.size();
    benchmark::DoNotOptimize(frame.depth_mm.data());
  }
  state.counters["points"] = static_cast<double>(points);
  state.SetItemsProcessed(state.iterations() * camera.intrinsics.pixel_count());
}

void BM_mvs_scan(benchmark::State& state) {
  tb::MvsOptions o;
  o.target = tb::Vec3(0, 0, 0.25);
  std::size_t points = 0;
  for (auto _ : state) {
    const auto cloud = tb::scan_mvs(caster(), o);
    points = cloud.size();
    benchmark::DoNotOptimize(cloud.points.data());
  }
  state.counters["points"] = static_cast<double>(points);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(points));
}

void BM_ideal_sampling(benchmark::State& state) {
  tb::IdealOptions o;
  std::size_t points = 0;
  for (auto _ : state) {
    const auto cloud = tb::sample_ideal(canopy_alone(), o);
    points = cloud.size();
    benchmark::DoNotOptimize(cloud.points.data());
  }
  state.counters["points"] = static_cast<double>(points);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(points));
}

// A whole lettuce-kinect turntable scan (18 views) of the canopy.
void BM_lettuce_turntable_scan(benchmark::State& state) {
  const auto rig = tb::find_preset("lettuce-kinect").rig;
  for (auto _ : state) {
    const auto scan = tb::scan_turntable(canopy(), rig);
    benchmark::DoNotOptimize(scan.merged.points.data());
  }
  state.SetItemsProcessed(state.iterations() * rig.views);
}

}  // namespace

BENCHMARK(BM_raycast_build)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_raycast_camera_rays)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_raycast_random_rays)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_kinect_v2_view)->Arg(1)->Arg(0)->ArgName("flying")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_sr4000_view)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_mvs_scan)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ideal_sampling)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_lettuce_turntable_scan)->Unit(benchmark::kMillisecond)->UseRealTime();
