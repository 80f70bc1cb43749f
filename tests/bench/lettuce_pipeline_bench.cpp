// The whole lettuce-kinect pipeline (run --pipeline lettuce-kinect) on a full
// synthetic lettuce scan: 18 raw Kinect v2 views merged by the turntable
// poses, HSI plant segmentation, the MIE stand-in, MLS (MlsRadius 0.01 m),
// the pot cone, then the three heights, total and projected leaf area and
// the volume with the paper's overlapping tetrahedra. The paper took 3.7 to
// 37 minutes per plant, "dominated by denoising and volume" (lettuce-kinect
// 3.5; performance.md); the target is 20x faster. Beside it in the same
// run, the PCL-based equivalent: the same sequence with PCL's
// MovingLeastSquares (order 2, the same radius, one thread) in place of our
// smooth.mls, the stage PCL users would take and the slowest.
// Arguments: the preset's sample index (0 = day 28, the smallest; 6 = day
// 70, the largest). Counters: merged points, views, and the wall seconds of
// each stage and measure of the last iteration (s:<id>): the per-stage
// table of where the time goes.
#include <benchmark/benchmark.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>

#include <chrono>
#include <map>
#include <string>

#include "harness/pipeline.hpp"
#include "methods/method.hpp"
#include "methods/stage.hpp"
#include "synthetic/presets.hpp"

namespace {

const tb::Sample& raw_views(int index) {
  static std::map<int, tb::Sample> cache;
  auto it = cache.find(index);
  if (it != cache.end()) return it->second;
  tb::SampleOptions o;
  o.keep_views = true;
  const auto syn = tb::make_sample(tb::find_preset("lettuce-kinect"), index, 1, o);
  tb::Sample s;
  s.id = syn.id;
  s.level = tb::Level::Plant;
  for (const auto& v : syn.views) {
    tb::ScanView sv;
    sv.cloud = v.frame.cloud;
    sv.reported_pose = v.reported_pose;
    sv.true_pose = v.true_pose;
    sv.table_angle_deg = v.table_angle_deg;
    s.views.push_back(std::move(sv));
  }
  return cache.emplace(index, std::move(s)).first->second;
}

// PCL's MLS on the cloud's positions (the other attributes are dropped: the
// stages after it read positions only).
void pcl_mls(tb::PointCloud& cloud, double radius) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr in(new pcl::PointCloud<pcl::PointXYZ>);
  in->reserve(cloud.size());
  for (const auto& p : cloud.points)
    in->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ> mls;
  mls.setInputCloud(in);
  mls.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  mls.setSearchRadius(radius);
  mls.setPolynomialOrder(2);
  pcl::PointCloud<pcl::PointXYZ> out;
  mls.process(out);
  tb::PointCloud smoothed;
  smoothed.points.reserve(out.size());
  for (const auto& p : out) smoothed.points.emplace_back(p.x, p.y, p.z);
  cloud = std::move(smoothed);
}

void run_lettuce(benchmark::State& state, bool with_pcl_mls) {
  const tb::Sample& raw = raw_views(static_cast<int>(state.range(0)));
  const tb::Pipeline& p = tb::find_pipeline("lettuce-kinect");
  std::size_t merged = 0;
  std::map<std::string, double> seconds;  // per stage or measure, the last iteration's
  const auto timed = [&](const std::string& id, const auto& work) {
    const auto start = std::chrono::steady_clock::now();
    work();
    seconds[id] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  for (auto _ : state) {
    tb::Sample s = raw;
    for (const auto& step : p.steps) {
      const tb::Stage& stage = tb::builtin_stages().get(step.stage);
      if (with_pcl_mls && stage.id == "smooth.mls") {
        timed("pcl.mls", [&] { pcl_mls(s.cloud, 0.01); });
        continue;
      }
      timed(stage.id, [&] { (void)tb::apply_stage(stage, s, tb::StageCall{step.settings, 1}); });
      if (stage.id == "reg.turntable") merged = s.cloud.size();
    }
    for (const auto& m : p.measures) {
      const tb::Method& method = tb::builtin_methods().get(m.method);
      tb::MethodCall call;
      call.settings = m.settings;
      call.seed = 1;
      timed(m.method, [&] {
        auto r = method.measure(s, call);
        benchmark::DoNotOptimize(r);
      });
    }
  }
  for (const auto& [id, t] : seconds) state.counters["s:" + id] = t;
  state.counters["merged_points"] = static_cast<double>(merged);
  state.counters["views"] = static_cast<double>(raw.views.size());
}

void run_guarded(benchmark::State& state, bool with_pcl_mls) {
  try {
    run_lettuce(state, with_pcl_mls);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
  }
}

void BM_LettucePipeline_Ours(benchmark::State& state) { run_guarded(state, false); }
void BM_LettucePipeline_PclMls(benchmark::State& state) { run_guarded(state, true); }

}  // namespace

BENCHMARK(BM_LettucePipeline_Ours)->Arg(0)->Arg(6)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_LettucePipeline_PclMls)->Arg(0)->Arg(6)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
