// lettuce-kinect's segmentation stages and heights at 10k, 100k and 1M
// points of a constructed coloured pot scene (cone wall, soil, turntable,
// plant), each beside the naive or PCL equivalent in the same run:
//   filter.hsi_plant (raw colours, and with the 4 mm colour smoothing)
//       beside PCL's RGB -> HSV conversion with a threshold (the PCL route
//       to a colour-space split; not the paper's model, its cost floor).
//   seg.pot_cone (two circle fits, apex, eq. 5-7 over every point), the fit
//       alone, and beside them a brute-force cone test (distance to the axis
//       line per point, same result, the cone given) and PCL's RANSAC cone (SACMODEL_CONE with normals, given
//       outside the timed loop, 100 iterations, PCL's fixed seed): what a
//       PCL user would reach for to find the pot.
//   the three heights on the parts the stages give.
// The scene's density grows with n (same geometry), so the smoothing's
// neighbourhoods hold ~n / 20k points at 4 mm: its cost grows faster than n.
#include <benchmark/benchmark.h>

#include <pcl/ModelCoefficients.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/point_types_conversion.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <cmath>
#include <map>
#include <numbers>

#include "core/random.hpp"
#include "methods/height/absolute_plant_bottom.hpp"
#include "methods/height/absolute_soil.hpp"
#include "methods/height/relative.hpp"
#include "methods/stage/filter/hsi_plant.hpp"
#include "methods/stage/seg/pot_cone.hpp"
#include "synthetic/presets.hpp"

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kBottom = 0.06, kSlope = 0.025 / 0.17, kRim = 0.17, kSoil = 0.14;

struct Scene {
  tb::PointCloud cloud;              // coloured scene
  std::vector<tb::Vec3> normals;     // analytic, for PCL's cone model
  std::vector<tb::Vec3> non_plant, plant;  // the HSI split, for the cone stage
};

tb::Rgb shade(const tb::Rgb& c, double f) {
  const auto q = [&](int v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v * f), 0L, 255L)); };
  return {q(c.r), q(c.g), q(c.b)};
}

// 35 % pot wall, 10 % soil, 15 % turntable, 40 % plant (a dome over the pot).
const Scene& scene(std::size_t n) {
  static std::map<std::size_t, Scene> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  Scene s;
  tb::Rng rng(11);
  auto& c = s.cloud;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = rng.uniform(), th = rng.uniform(0, 2 * kPi);
    tb::Vec3 p, normal = tb::Vec3::UnitZ();
    tb::Rgb colour;
    if (u < 0.35) {
      const double z = rng.uniform(0, kRim), r = kBottom + kSlope * z;
      p = tb::Vec3(r * std::cos(th), r * std::sin(th), z);
      normal = tb::Vec3(std::cos(th), std::sin(th), -kSlope).normalized();
      colour = shade({40, 40, 42}, 1.0);
    } else if (u < 0.45) {
      const double r = 0.075 * std::sqrt(rng.uniform());
      p = tb::Vec3(r * std::cos(th), r * std::sin(th), kSoil + rng.uniform(-0.002, 0.002));
      colour = shade({95, 70, 45}, rng.uniform(0.8, 1.2));
    } else if (u < 0.6) {
      const double r = rng.uniform(0.07, 0.2);
      p = tb::Vec3(r * std::cos(th), r * std::sin(th), 0.0);
      colour = shade({128, 128, 128}, 1.0);
    } else {
      const double r = 0.15 * std::sqrt(rng.uniform());
      p = tb::Vec3(r * std::cos(th), r * std::sin(th), kSoil + 0.1 * (1 - (r / 0.15) * (r / 0.15)));
      colour = shade({70, 140, 50}, rng.uniform(0.85, 1.15));
    }
    c.points.push_back(p);
    c.colors.push_back(colour);
    s.normals.push_back(normal);
  }
  tb::HsiPlantOptions raw;
  raw.smooth_radius = 0;
  const auto split = tb::hsi_plant_split(c, raw);
  for (auto i : split.non_plant) s.non_plant.push_back(c.points[i]);
  for (auto i : split.plant) s.plant.push_back(c.points[i]);
  return cache.emplace(n, std::move(s)).first->second;
}

const Scene& scene_of(const benchmark::State& state) { return scene(static_cast<std::size_t>(state.range(0))); }

void BM_filter_hsi_plant_raw(benchmark::State& state) {
  const auto& s = scene_of(state);
  tb::HsiPlantOptions o;
  o.smooth_radius = 0;
  for (auto _ : state) benchmark::DoNotOptimize(tb::hsi_plant_split(s.cloud, o).plant.size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_filter_hsi_plant_smoothed(benchmark::State& state) {
  const auto& s = scene_of(state);
  for (auto _ : state) benchmark::DoNotOptimize(tb::hsi_plant_split(s.cloud).plant.size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// PCL: PointXYZRGB -> PointXYZHSV per point, then a hue / saturation /
// value window for green; the conversion to a PCL cloud is outside the loop.
void BM_pcl_hsv_threshold(benchmark::State& state) {
  const auto& s = scene_of(state);
  pcl::PointCloud<pcl::PointXYZRGB> in;
  for (std::size_t i = 0; i < s.cloud.size(); ++i) {
    pcl::PointXYZRGB p(s.cloud.colors[i].r, s.cloud.colors[i].g, s.cloud.colors[i].b);
    p.x = float(s.cloud.points[i].x()), p.y = float(s.cloud.points[i].y()), p.z = float(s.cloud.points[i].z());
    in.push_back(p);
  }
  for (auto _ : state) {
    pcl::PointCloud<pcl::PointXYZHSV> hsv;
    pcl::PointCloudXYZRGBtoXYZHSV(in, hsv);
    std::size_t green = 0;
    for (const auto& p : hsv.points) green += p.h > 60.f && p.h < 180.f && p.s > 0.1f && p.v > 0.05f;
    benchmark::DoNotOptimize(green);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_seg_pot_cone(benchmark::State& state) {
  const auto& s = scene_of(state);
  for (auto _ : state) benchmark::DoNotOptimize(tb::segment_pot_cone(s.non_plant, s.plant).soil.size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// The fit alone (C1, C2 selection over the non-plant points, two circle
// fits, apex): the part of seg.pot_cone the brute-force test below skips.
void BM_fit_pot_cone(benchmark::State& state) {
  const auto& s = scene_of(state);
  for (auto _ : state) benchmark::DoNotOptimize(tb::fit_pot_cone(s.non_plant).apex);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// The cone fitted once outside the loop; per point the distance to the axis
// line at the point's height against eta times the cone's radius there.
void BM_brute_force_cone_test(benchmark::State& state) {
  const auto& s = scene_of(state);
  const tb::PotCone c = tb::fit_pot_cone(s.non_plant);
  const tb::PotConeOptions o;
  for (auto _ : state) {
    std::size_t soil = 0, in_pot = 0;
    const auto inside = [&](const tb::Vec3& q) {
      const double t = (q.z() - c.apex.z()) / (c.o1.z() - c.apex.z());
      if (!(t > 0)) return false;
      const Eigen::Vector2d axis = c.apex.head<2>() + t * (c.o1.head<2>() - c.apex.head<2>());
      return (q.head<2>() - axis).norm() < c.shrink * c.circle1.radius * t;
    };
    for (const auto& q : s.non_plant) soil += q.z() >= o.soil_z_min && q.z() <= o.soil_z_max && inside(q);
    for (const auto& q : s.plant) in_pot += q.z() >= o.plant_z_min && q.z() <= o.plant_z_max && inside(q);
    benchmark::DoNotOptimize(soil + in_pot);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_pcl_sac_cone(benchmark::State& state) {
  const auto& s = scene_of(state);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  for (std::size_t i = 0; i < s.cloud.size(); ++i) {
    const auto& p = s.cloud.points[i];
    const auto& c = s.cloud.colors[i];
    if (std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}) > 12) continue;  // the grey (non-plant) points
    cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
    const auto& nv = s.normals[i];
    normals->push_back(pcl::Normal(float(nv.x()), float(nv.y()), float(nv.z())));
  }
  for (auto _ : state) {
    pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> seg;
    seg.setOptimizeCoefficients(false);
    seg.setModelType(pcl::SACMODEL_CONE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setNormalDistanceWeight(0.1);
    seg.setMaxIterations(100);
    seg.setDistanceThreshold(0.002);
    seg.setMinMaxOpeningAngle(0.01, 0.5);
    seg.setInputCloud(cloud);
    seg.setInputNormals(normals);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients coefficients;
    seg.segment(inliers, coefficients);
    benchmark::DoNotOptimize(inliers.indices.size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_lettuce_heights(benchmark::State& state) {
  const auto& s = scene_of(state);
  const auto seg = tb::segment_pot_cone(s.non_plant, s.plant);
  std::vector<tb::Vec3> soil, in_pot;
  for (auto i : seg.soil) soil.push_back(s.non_plant[i]);
  for (auto i : seg.in_pot_plant) in_pot.push_back(s.plant[i]);
  for (auto _ : state) {
    benchmark::DoNotOptimize(tb::height_relative(s.plant).height);
    benchmark::DoNotOptimize(tb::height_absolute_soil(s.plant, soil).height);
    benchmark::DoNotOptimize(tb::height_absolute_plant_bottom(s.plant, in_pot).height);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// One synthetic lettuce-kinect scan (day 49, 18 Kinect views merged, about
// 370k points): the stages at a real scan's density.
const tb::SyntheticSample& lettuce_scan() {
  static const tb::SyntheticSample s = tb::make_sample(tb::find_preset("lettuce-kinect"), 3, 1);
  return s;
}

void BM_filter_hsi_plant_lettuce_scan(benchmark::State& state) {
  const auto& s = lettuce_scan();
  tb::HsiPlantOptions o;
  o.smooth_radius = state.range(0) ? 0.004 : 0.0;
  for (auto _ : state) benchmark::DoNotOptimize(tb::hsi_plant_split(s.scan, o).plant.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.scan.size()));
}

void BM_seg_pot_cone_lettuce_scan(benchmark::State& state) {
  const auto& s = lettuce_scan();
  const auto split = tb::hsi_plant_split(s.scan);
  const auto non_plant = s.scan.subset(split.non_plant), plant = s.scan.subset(split.plant);
  for (auto _ : state) benchmark::DoNotOptimize(tb::segment_pot_cone(non_plant.points, plant.points).soil.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.scan.size()));
}

}  // namespace

BENCHMARK(BM_filter_hsi_plant_lettuce_scan)->ArgName("smoothed")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_seg_pot_cone_lettuce_scan)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_filter_hsi_plant_raw)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_filter_hsi_plant_smoothed)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_pcl_hsv_threshold)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_seg_pot_cone)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_fit_pot_cone)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_brute_force_cone_test)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_pcl_sac_cone)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_lettuce_heights)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
