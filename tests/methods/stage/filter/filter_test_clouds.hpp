// Clouds and helpers shared by the cleanup filters' tests (filter.box,
// filter.colour, filter.statistical_outlier, filter.radius_outlier,
// filter.voxel).
//
// PCL works in float. The clouds compared with PCL have float-exact
// coordinates, and each comparison first asserts that no point's decision
// value lies within float rounding of its threshold, so that an exact
// comparison is meaningful (a point in that band may fall either way).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/random.hpp"
#include "core/sample.hpp"
#include "methods/stage.hpp"

namespace tb::test {

// Points in a 0.1 m box at float-exact coordinates, with `outliers` extra
// points scattered in a box 5 times larger.
inline std::vector<Vec3> noisy_cloud(std::size_t n, std::size_t outliers, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec3> pts;
  const auto f = [](double v) { return static_cast<double>(static_cast<float>(v)); };
  // A bent sheet with 1 mm noise: a leaf-like surface.
  for (std::size_t i = 0; i < n; ++i) {
    const double x = rng.uniform(-0.05, 0.05), y = rng.uniform(-0.05, 0.05);
    const double z = 4.0 * x * x + rng.normal(0.0, 0.001);
    pts.emplace_back(f(x + 0.3), f(y - 0.2), f(z + 0.4));
  }
  for (std::size_t i = 0; i < outliers; ++i)
    pts.emplace_back(f(rng.uniform(0.05, 0.55)), f(rng.uniform(-0.45, 0.05)), f(rng.uniform(0.15, 0.65)));
  return pts;
}

inline pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(std::span<const Vec3> pts) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : pts) c->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  return c;
}

inline std::vector<std::size_t> as_sizes(const pcl::Indices& idx) { return {idx.begin(), idx.end()}; }

// Labels are the input indices; colours vary with them.
inline PointCloud labelled(std::vector<Vec3> pts) {
  PointCloud c;
  c.points = std::move(pts);
  for (std::size_t i = 0; i < c.size(); ++i) {
    c.labels.push_back(static_cast<int>(i));
    c.colors.push_back({static_cast<std::uint8_t>(i % 200 + 30), 100, 50});
  }
  return c;
}

// Labels of a cloud built by `labelled`: the input indices the points came from.
inline std::vector<std::size_t> origin(const PointCloud& c) { return {c.labels.begin(), c.labels.end()}; }

inline StageReport run_stage(const std::string& id, Sample& s, Settings settings = {}) {
  StageCall call;
  call.settings = std::move(settings);
  return apply_stage(builtin_stages().get(id), s, call);
}

}  // namespace tb::test
