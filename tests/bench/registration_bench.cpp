// Multi-view registration (methods/stage/reg/icp.hpp) at 10k, 100k and
// 1M points, beside PCL in the same run:
//   our point-to-point ICP (nanoflann k-d tree, TBB correspondences, Eigen
//       umeyama) and pcl::IterativeClosestPoint on the same pair, with the
//       same settings: corn-tof's m = 100, r = 0.256 deg, t = 0.0003 m, and
//       2 cm pairs. The pair: the surfaces of three boxes, sampled twice
//       independently (0.5 mm noise), the source moved by 1.5 deg and 5 mm.
//       Target tree built inside the timed loop for both (PCL builds it in
//       setInputTarget/align). Iterations and the final error are counters.
//   the turntable merge (reg.turntable's work): 18 views of n / 18 points
//       moved by their poses and concatenated with colours and labels.
//   all views against the others (reg.icp's scheme) on 18 views of the
//       boxes, one round.
#include <benchmark/benchmark.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include <cmath>
#include <map>
#include <numbers>

#include "core/random.hpp"
#include "methods/stage/common/point_to_point_icp.hpp"
#include "methods/stage/common/view_merge.hpp"
#include "methods/stage/reg/icp.hpp"

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A point on the surface of one of three boxes, area-weighted.
tb::Vec3 box_point(tb::Rng& rng) {
  struct Box {
    tb::Vec3 lo, hi;
  };
  static const Box boxes[] = {{{-0.10, -0.05, 0.0}, {0.03, 0.07, 0.14}},
                              {{0.04, -0.13, 0.0}, {0.11, -0.03, 0.26}},
                              {{-0.07, 0.09, 0.0}, {0.02, 0.13, 0.06}}};
  const Box& b = boxes[rng.below(3)];
  const tb::Vec3 d = b.hi - b.lo;
  const double areas[3] = {d.y() * d.z(), d.x() * d.z(), d.x() * d.y()};
  const double u = rng.uniform(0, areas[0] + areas[1] + areas[2]);
  const int axis = u < areas[0] ? 0 : (u < areas[0] + areas[1] ? 1 : 2);
  tb::Vec3 p(rng.uniform(b.lo.x(), b.hi.x()), rng.uniform(b.lo.y(), b.hi.y()), rng.uniform(b.lo.z(), b.hi.z()));
  p[axis] = rng.uniform() < 0.5 ? b.lo[axis] : b.hi[axis];
  return p;
}

struct Pair {
  std::vector<tb::Vec3> source, target;
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();  // applied to the source
};

const Pair& pair(std::size_t n) {
  static std::map<std::size_t, Pair> cache;
  if (auto it = cache.find(n); it != cache.end()) return it->second;
  Pair p;
  tb::Rng rng(17);
  p.motion.linear() = Eigen::AngleAxisd(1.5 * kDeg, tb::Vec3(0.2, 0.3, 1.0).normalized()).toRotationMatrix();
  p.motion.translation() = tb::Vec3(0.003, -0.004, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    p.target.push_back(box_point(rng) + 0.0005 * tb::Vec3(rng.normal(), rng.normal(), rng.normal()));
    p.source.push_back(p.motion * (box_point(rng) + 0.0005 * tb::Vec3(rng.normal(), rng.normal(), rng.normal())));
  }
  return cache.emplace(n, std::move(p)).first->second;
}

tb::IcpOptions paper_icp() {
  tb::IcpOptions o;  // m = 100, r = 0.256 deg, t = 0.0003 m (corn-tof 3.1)
  o.max_correspondence = 0.02;
  return o;
}

double error_deg(const Eigen::Isometry3d& found, const Eigen::Isometry3d& motion) {
  return Eigen::AngleAxisd((found * motion).linear()).angle() / kDeg;
}

void BM_icp_ours(benchmark::State& state) {
  const Pair& p = pair(static_cast<std::size_t>(state.range(0)));
  tb::IcpResult r;
  for (auto _ : state) {
    const tb::IcpTarget target(p.target);
    r = tb::icp_point_to_point(p.source, target, paper_icp());
    benchmark::DoNotOptimize(r.transform.matrix().data());
  }
  state.counters["iterations"] = r.iterations;
  state.counters["error_deg"] = error_deg(r.transform, p.motion);
  state.counters["error_mm"] = 1000 * (r.transform * p.motion).translation().norm();
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

void BM_icp_pcl(benchmark::State& state) {
  const Pair& p = pair(static_cast<std::size_t>(state.range(0)));
  pcl::PointCloud<pcl::PointXYZ>::Ptr src(new pcl::PointCloud<pcl::PointXYZ>), dst(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& q : p.source) src->push_back(pcl::PointXYZ(float(q.x()), float(q.y()), float(q.z())));
  for (const auto& q : p.target) dst->push_back(pcl::PointXYZ(float(q.x()), float(q.y()), float(q.z())));
  Eigen::Isometry3d found = Eigen::Isometry3d::Identity();
  int iterations = 0;
  for (auto _ : state) {
    pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ, double> icp;
    icp.setInputSource(src);
    icp.setInputTarget(dst);
    icp.setMaximumIterations(100);
    icp.setMaxCorrespondenceDistance(0.02);
    icp.setTransformationEpsilon(0.0003 * 0.0003);                   // PCL: squared translation
    icp.setTransformationRotationEpsilon(std::cos(0.256 * kDeg));  // PCL: cosine of the angle
    pcl::PointCloud<pcl::PointXYZ> aligned;
    icp.align(aligned);
    found.matrix() = icp.getFinalTransformation();
    iterations = static_cast<int>(icp.nr_iterations_);
    benchmark::DoNotOptimize(aligned.size());
  }
  state.counters["iterations"] = iterations;
  state.counters["error_deg"] = error_deg(found, p.motion);
  state.counters["error_mm"] = 1000 * (found * p.motion).translation().norm();
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

// 18 views of the boxes, each its own sample of n / 18 points in its own
// camera-like frame (turned by 20 deg steps, shifted 0.8 m), with colours
// and labels; reported poses off by 1 deg.
struct Views {
  std::vector<tb::ScanView> views;
  std::vector<Eigen::Isometry3d> poses;
};

const Views& views(std::size_t n) {
  static std::map<std::size_t, Views> cache;
  if (auto it = cache.find(n); it != cache.end()) return it->second;
  Views v;
  tb::Rng rng(23);
  for (int i = 0; i < 18; ++i) {
    tb::ScanView view;
    Eigen::Isometry3d to_table = Eigen::Isometry3d(Eigen::AngleAxisd(-20.0 * i * kDeg, tb::Vec3::UnitZ())) *
                                 Eigen::Translation3d(0.0, -0.8, 0.2);
    view.true_pose = to_table;
    const Eigen::Isometry3d inv = to_table.inverse();
    for (std::size_t k = 0; k < n / 18; ++k) {
      view.cloud.points.push_back(inv * box_point(rng));
      view.cloud.colors.push_back({100, 150, 80});
      view.cloud.labels.push_back(2);
    }
    view.reported_pose = Eigen::Isometry3d(Eigen::AngleAxisd(1.0 * kDeg, tb::Vec3(1, 0, 0))) * to_table;
    v.poses.push_back(view.reported_pose);
    v.views.push_back(std::move(view));
  }
  return cache.emplace(n, std::move(v)).first->second;
}

void BM_turntable_merge(benchmark::State& state) {
  const Views& v = views(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(tb::merge_views(v.views, v.poses).size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

void BM_views_icp_one_round(benchmark::State& state) {
  const Views& v = views(static_cast<std::size_t>(state.range(0)));
  tb::MultiViewIcpOptions o;
  o.rounds = 1;
  o.icp_radius = 0.0, o.icp_z_min = -1e3, o.icp_z_max = 1e3;  // every point
  for (auto _ : state) benchmark::DoNotOptimize(tb::register_views_icp(v.views, v.poses, o).poses.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

}  // namespace

BENCHMARK(BM_icp_ours)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_icp_pcl)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_turntable_merge)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_views_icp_one_round)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
