// The samples every catalogue benchmark measures on (tests/bench/
// catalogue_bench.cpp), built once per size and cached:
//   bench_leaf(n)   a 20 x 8 cm elliptic leaf bent onto R = 0.2 m, 35 deg
//                   inclined, 0.5 mm normal noise, n points, its exact key
//                   points; part "stem": a vertical 1 cm stalk of 2000 points
//                   beside its base (the leaf angle methods' stem)
//   bench_plant(n)  corn-kinect plant 1 (seed 1) seen by the ideal sensor at
//                   the density that gives about n points on its organs
//                   (stem, leaves, petioles); parts "stem", "soil",
//                   "non_plant" and "leaf_NNN" by their true labels
//                   (segmentation assumed perfect)
// A method that needs what a sample does not have declines, and its
// benchmark says so (SkipWithError) instead of timing an error.
#pragma once

#include <cmath>
#include <cstddef>
#include <map>
#include <numbers>

#include "core/organ.hpp"
#include "core/random.hpp"
#include "core/sample.hpp"
#include "methods/stage.hpp"
#include "synthetic/analytic_leaf.hpp"
#include "synthetic/presets.hpp"

namespace tb::test {

inline const Sample& bench_leaf(std::size_t n) {
  static std::map<std::size_t, Sample> cache;
  if (auto it = cache.find(n); it != cache.end()) return it->second;
  EllipseLeafSpec spec;
  spec.semi_length = 0.1;
  spec.semi_width = 0.04;
  spec.bend_radius = 0.2;
  spec.inclination_deg = 35;
  spec.noise_sd = 0.0005;
  spec.points = n;
  spec.seed = 1;
  Sample s = make_ellipse_leaf(spec, "bench_leaf");
  const Vec3 base = s.key_points.base.value_or(Vec3::Zero());
  PointCloud stem;
  Rng rng(2);
  for (int i = 0; i < 2000; ++i) {
    const double t = 2 * std::numbers::pi * rng.uniform(), z = base.z() - 0.1 + 0.2 * rng.uniform();
    stem.points.emplace_back(base.x() - 0.01 + 0.005 * std::cos(t), base.y() + 0.005 * std::sin(t), z);
  }
  s.parts["stem"] = std::move(stem);
  return cache.emplace(n, std::move(s)).first->second;
}

inline const Sample& bench_plant(std::size_t n) {
  static std::map<std::size_t, Sample> cache;
  if (auto it = cache.find(n); it != cache.end()) return it->second;
  const Preset& preset = find_preset("corn-kinect");
  const auto scan = [&](double density) {
    SampleOptions o;
    o.sensor = SensorKind::Ideal;
    o.ideal_density = density;
    return make_sample(preset, 0, 1, o);
  };
  const auto organs = [](const SyntheticSample& s) {
    std::size_t k = 0;
    for (int l : s.scan.labels) k += l == organ::stem || l == organ::petiole || organ::is_leaf(l);
    return k;
  };
  const double probe = 1e5;
  const auto first = scan(probe);
  const SyntheticSample syn = scan(probe * static_cast<double>(n) / static_cast<double>(std::max<std::size_t>(1, organs(first))));
  std::vector<std::size_t> plant, stem, soil, non_plant;
  std::map<int, std::vector<std::size_t>> leaves;
  for (std::size_t i = 0; i < syn.scan.size(); ++i) {
    const int l = syn.scan.labels[i];
    if (l == organ::stem || l == organ::petiole || organ::is_leaf(l)) plant.push_back(i);
    else non_plant.push_back(i);
    if (l == organ::stem) stem.push_back(i);
    if (l == organ::soil) soil.push_back(i);
    if (organ::is_leaf(l)) leaves[organ::leaf_index(l)].push_back(i);
  }
  Sample s;
  s.id = "bench_plant";
  s.level = Level::Plant;
  s.cloud = syn.scan.subset(plant);
  s.parts["stem"] = syn.scan.subset(stem);
  if (!soil.empty()) s.parts["soil"] = syn.scan.subset(soil);
  if (!non_plant.empty()) s.parts["non_plant"] = syn.scan.subset(non_plant);
  for (const auto& [index, points] : leaves) s.parts[leaf_part_name(index)] = syn.scan.subset(points);
  s.truth = syn.model.truth;
  return cache.emplace(n, std::move(s)).first->second;
}

}  // namespace tb::test
