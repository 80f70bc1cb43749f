// The corn stem, leaf-angle and height methods at 10k, 100k and 1M points,
// each beside the PCL or naive equivalent in the same run:
//   stem.slice_ellipse on a noisy elliptic stem (rasters, closing, contours,
//       ellipses, linking), beside the naive fit (an algebraic least-squares
//       conic on each slice's raw points, no raster; OpenCV stays out of the
//       bench's include path);
//   stem.ransac_ellipse (corn-kinect: disjoint six-point groups, capped at
//       2000) on a noisy stalk section, beside PCL's RANSAC circle
//       (SACMODEL_CIRCLE2D, 2000 iterations, 0.002 m): PCL has no 2-D
//       ellipse model, and its ELLIPSE3D rejects every sample of planar
//       points at z = 0 as collinear, so the circle is its cost floor;
//   angle.ransac_plane on a noisy leaf strip by a stem, beside PCL's
//       SACSegmentation plane (RANSAC, 0.005 m, p = 0.99, 500 iterations);
//   angle.skeleton on the same strip (kNN graph + Dijkstra; no PCL
//       equivalent);
//   height.stem and height.extent (O(n) passes) on a plant of n points;
//   seg.corn_leaf_cut on a synthetic V3 maize scan (ideal sensor), with
//       and without Alg. 3's second pass (Arg 1 / 0);
//   seg.stem_ellipse on a synthetic corn-kinect Kinect v2 scan, beside the
//       PCL equivalent of its steps (RANSAC circle of the same section, then
//       the points within the circle's radius plus the inlier distance).
#include <benchmark/benchmark.h>

#include <pcl/ModelCoefficients.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_circle.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <Eigen/Dense>

#include "core/random.hpp"
#include "methods/angle/ransac_plane.hpp"
#include "methods/angle/skeleton.hpp"
#include "methods/height/extent.hpp"
#include "methods/height/stem.hpp"
#include "methods/stage/seg/corn_leaf_cut.hpp"
#include "methods/stage/seg/stem_ellipse.hpp"
#include "methods/stem/ransac_ellipse.hpp"
#include "methods/stem/slice_ellipse.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"

namespace {

constexpr double kPi = std::numbers::pi;

// n points on a 12 x 7 mm stem 0.1 m tall, 0.3 mm noise.
const std::vector<tb::Vec3>& stem_points(std::size_t n) {
  static std::map<std::size_t, std::vector<tb::Vec3>> cache;
  auto& v = cache[n];
  if (!v.empty()) return v;
  tb::Rng rng(5);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = rng.uniform(0, 2 * kPi), z = rng.uniform(0.0, 0.1);
    v.emplace_back(0.006 * std::cos(t) + 0.0003 * rng.normal(), 0.0035 * std::sin(t) + 0.0003 * rng.normal(), z);
  }
  return v;
}

// n points of a 30 x 24 mm stalk section, 0.5 mm noise, 10 % outliers.
const std::vector<Eigen::Vector2d>& section_points(std::size_t n) {
  static std::map<std::size_t, std::vector<Eigen::Vector2d>> cache;
  auto& v = cache[n];
  if (!v.empty()) return v;
  tb::Rng rng(6);
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 10 == 9) {
      v.emplace_back(rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03));
      continue;
    }
    const double t = rng.uniform(0, 2 * kPi);
    v.emplace_back(0.015 * std::cos(t) + 0.0005 * rng.normal(), 0.012 * std::sin(t) + 0.0005 * rng.normal());
  }
  return v;
}

// n points of a 4 cm wide leaf strip at 35 degrees from a vertical stem
// (the first 0.06 m, all within the 0.05 m radius), 0.5 mm noise, 20 %
// outliers around.
const std::vector<tb::Vec3>& leaf_points(std::size_t n) {
  static std::map<std::size_t, std::vector<tb::Vec3>> cache;
  auto& v = cache[n];
  if (!v.empty()) return v;
  tb::Rng rng(7);
  const double a = 35.0 * kPi / 180.0;
  const tb::Vec3 t(std::sin(a), 0, std::cos(a));
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 5 == 4) {
      v.emplace_back(rng.uniform(-0.04, 0.04), rng.uniform(-0.04, 0.04), rng.uniform(0.05, 0.15));
      continue;
    }
    const tb::Vec3 p = tb::Vec3(0, 0, 0.1) + rng.uniform(0.006, 0.06) * t + rng.uniform(-0.02, 0.02) * tb::Vec3::UnitY();
    v.push_back(p + 0.0005 * tb::Vec3(rng.normal(), rng.normal(), rng.normal()));
  }
  return v;
}

const tb::Line3 kAxis{tb::Vec3::Zero(), tb::Vec3::UnitZ()};

void BM_stem_slice_ellipse(benchmark::State& state) {
  const auto& pts = stem_points(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(tb::stem_slice_ellipse(pts).e3.major);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// Naive: 50 slices, a least-squares conic A x² + B xy + C y² + D x + E y
// = -1 on each slice's raw (x, y) (normal equations), eq. 1-2 for its axes.
void BM_naive_slice_conic(benchmark::State& state) {
  const auto& pts = stem_points(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    double major = 0.0;
    for (int s = 0; s < 50; ++s) {
      const double zc = 0.1 * s / 50;
      Eigen::Matrix<double, 5, 5> ata = Eigen::Matrix<double, 5, 5>::Zero();
      Eigen::Matrix<double, 5, 1> atb = Eigen::Matrix<double, 5, 1>::Zero();
      for (const auto& p : pts) {
        if (std::abs(p.z() - zc) > 0.002) continue;
        const double x = p.x() * 100, y = p.y() * 100;  // cm, for conditioning
        Eigen::Matrix<double, 5, 1> row;
        row << x * x, x * y, y * y, x, y;
        ata += row * row.transpose();
        atb -= row;
      }
      const Eigen::Matrix<double, 5, 1> q = ata.ldlt().solve(atb);
      double c[5] = {q[0], q[1], q[2], q[3], q[4]};
      tb::Ellipse2 e;
      if (tb::conic_ellipse(c, e)) major += e.major / 100;
    }
    benchmark::DoNotOptimize(major);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_stem_ransac_ellipse(benchmark::State& state) {
  const auto& pts = section_points(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(tb::ransac_ellipse_2d(pts, {}, 1).ellipse.major);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_pcl_ransac_circle2d(benchmark::State& state) {
  const auto& pts = section_points(static_cast<std::size_t>(state.range(0)));
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : pts) cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), 0.0f));
  for (auto _ : state) {
    pcl::SampleConsensusModelCircle2D<pcl::PointXYZ>::Ptr model(
        new pcl::SampleConsensusModelCircle2D<pcl::PointXYZ>(cloud));
    pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, 0.002);
    ransac.setMaxIterations(2000);
    ransac.computeModel();
    Eigen::VectorXf c;
    ransac.getModelCoefficients(c);
    benchmark::DoNotOptimize(c.size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_angle_ransac_plane(benchmark::State& state) {
  const auto& pts = leaf_points(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(tb::angle_ransac_plane(pts, kAxis, {}, 1).leaf_angle);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_pcl_sac_plane(benchmark::State& state) {
  const auto& pts = leaf_points(static_cast<std::size_t>(state.range(0)));
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : pts) cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  for (auto _ : state) {
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setDistanceThreshold(0.005);
    seg.setProbability(0.99);
    seg.setMaxIterations(500);
    seg.setInputCloud(cloud);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients coefficients;
    seg.segment(inliers, coefficients);
    benchmark::DoNotOptimize(coefficients.values.size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_angle_skeleton(benchmark::State& state) {
  const auto& pts = leaf_points(static_cast<std::size_t>(state.range(0)));
  std::vector<tb::Vec3> clean;  // the strip without outliers
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (i % 5 != 4) clean.push_back(pts[i]);
  for (auto _ : state) benchmark::DoNotOptimize(tb::angle_skeleton(clean, kAxis).leaf_angle);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(clean.size()));
}

void BM_height_stem_and_extent(benchmark::State& state) {
  const auto& pts = stem_points(static_cast<std::size_t>(state.range(0)));
  const std::size_t q = pts.size() / 4;
  std::vector<std::span<const tb::Vec3>> leaves{{pts.data(), q}, {pts.data() + q, q}, {pts.data() + 2 * q, q}};
  for (auto _ : state) {
    benchmark::DoNotOptimize(tb::height_stem(leaves, pts).height);
    benchmark::DoNotOptimize(tb::height_extent(pts, pts).height);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// The plant points (stem, leaves, petioles) of `preset`'s first sample
// scanned by `sensor`: no pot, soil, turntable or room.
tb::PointCloud synthetic_plant(const char* preset, tb::SensorKind sensor) {
  tb::SampleOptions o;
  o.sensor = sensor;
  const auto s = tb::make_sample(tb::find_preset(preset), 0, 1, o);
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < s.scan.size(); ++i) {
    const int l = s.scan.labels[i];
    if (l == tb::organ::stem || tb::organ::is_leaf(l) || l == tb::organ::petiole) keep.push_back(i);
  }
  return s.scan.subset(keep);
}

void BM_seg_corn_leaf_cut_synthetic(benchmark::State& state) {
  static const tb::PointCloud plant = synthetic_plant("corn-tof-v3", tb::SensorKind::Ideal);
  tb::CornLeafCutOptions o;
  o.second_pass = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(tb::corn_leaf_cut(plant.points, o).leaves.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(plant.size()));
}

const tb::PointCloud& corn_kinect_plant() {
  static const tb::PointCloud plant = synthetic_plant("corn-kinect", tb::SensorKind::KinectV2);
  return plant;
}

void BM_seg_stem_ellipse_synthetic(benchmark::State& state) {
  const auto& plant = corn_kinect_plant();
  for (auto _ : state) benchmark::DoNotOptimize(tb::stem_ellipse_segmentation(plant.points, {}, 1).stem.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(plant.size()));
}

void BM_pcl_circle_stem_synthetic(benchmark::State& state) {
  const auto& plant = corn_kinect_plant();
  pcl::PointCloud<pcl::PointXYZ>::Ptr all(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : plant.points) all->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  for (auto _ : state) {
    float base = std::numeric_limits<float>::infinity();
    for (const auto& p : *all) base = std::min(base, p.z);
    pcl::PointCloud<pcl::PointXYZ>::Ptr section(new pcl::PointCloud<pcl::PointXYZ>);
    for (const auto& p : *all)
      if (std::abs(p.z - (base + 0.02f)) <= 0.005f && std::hypot(p.x, p.y) <= 0.05f)
        section->push_back(pcl::PointXYZ(p.x, p.y, 0.0f));
    pcl::SampleConsensusModelCircle2D<pcl::PointXYZ>::Ptr model(
        new pcl::SampleConsensusModelCircle2D<pcl::PointXYZ>(section));
    pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, 0.002);
    ransac.setMaxIterations(2000);
    ransac.computeModel();
    Eigen::VectorXf c;
    ransac.getModelCoefficients(c);
    std::size_t inside = 0;
    if (c.size() == 3)
      for (const auto& p : *all) inside += std::hypot(p.x - c[0], p.y - c[1]) <= c[2] + 0.002f;
    benchmark::DoNotOptimize(inside);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(plant.size()));
}

}  // namespace

BENCHMARK(BM_stem_slice_ellipse)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_naive_slice_conic)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_stem_ransac_ellipse)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_pcl_ransac_circle2d)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_angle_ransac_plane)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_pcl_sac_plane)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_angle_skeleton)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_height_stem_and_extent)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_seg_corn_leaf_cut_synthetic)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_seg_stem_ellipse_synthetic)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_pcl_circle_stem_synthetic)->Unit(benchmark::kMillisecond);
