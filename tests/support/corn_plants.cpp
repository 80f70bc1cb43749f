// The corn fixtures several test files share (support/corn_plants.hpp).
#include "support/corn_plants.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

#include "core/organ.hpp"
#include "core/random.hpp"
#include "methods/stage.hpp"

namespace tb::test {

const CornPlant& corn_plant(const std::string& preset, int index, SensorKind sensor, double density) {
  static std::map<std::tuple<std::string, int, int, double>, CornPlant> cache;
  const auto key = std::make_tuple(preset, index, static_cast<int>(sensor), density);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  SampleOptions o;
  o.sensor = sensor;
  o.ideal_density = density;
  CornPlant p{make_sample(find_preset(preset), index, 1, o), {}};
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < p.sample.scan.size(); ++i) {
    const int l = p.sample.scan.labels[i];
    if (l == organ::stem || organ::is_leaf(l) || l == organ::petiole) keep.push_back(i);
  }
  p.plant = p.sample.scan.subset(keep);
  return cache.emplace(key, std::move(p)).first->second;
}

std::vector<Vec3> elliptic_cylinder(double a, double b, double angle, Eigen::Vector2d centre, double z0, double z1,
                                    double dz, int around, double noise, std::uint64_t seed) {
  std::vector<Vec3> out;
  Rng rng(seed);
  const double c = std::cos(angle), s = std::sin(angle);
  for (double z = z0; z <= z1 + 1e-12; z += dz)
    for (int k = 0; k < around; ++k) {
      const double t = 2 * std::numbers::pi * (k + 0.5 * (static_cast<int>(std::lround(z / dz)) % 2)) / around;
      const double u = a * std::cos(t), v = b * std::sin(t);
      Vec3 p(centre.x() + c * u - s * v, centre.y() + s * u + c * v, z);
      if (noise > 0) p += noise * Vec3(rng.normal(), rng.normal(), rng.normal());
      out.push_back(p);
    }
  return out;
}


std::vector<Vec3> leaf_strip(double angle_deg, double z0, double s0, double s1, double half_width, double step) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  const Vec3 t(std::sin(a), 0.0, std::cos(a)), w = Vec3::UnitY();
  std::vector<Vec3> out;
  for (double s = s0; s <= s1 + 1e-12; s += step)
    for (double v = -half_width; v <= half_width + 1e-12; v += step) out.push_back(Vec3(0, 0, z0) + s * t + v * w);
  return out;
}

std::vector<CornLeaf> corn_leaves(const CornPlant& p) {
  std::vector<std::size_t> stem;
  for (std::size_t i = 0; i < p.plant.size(); ++i)
    if (p.plant.labels[i] == organ::stem) stem.push_back(i);
  std::vector<CornLeaf> out;
  for (std::size_t k = 0; k < p.sample.model.leaves.size(); ++k) {
    const auto truth = p.sample.model.leaves[k].truth.find(Trait::LeafAngle);
    if (truth == p.sample.model.leaves[k].truth.end()) continue;
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < p.plant.size(); ++i)
      if (p.plant.labels[i] == organ::leaf(static_cast<int>(k) + 1)) idx.push_back(i);
    CornLeaf leaf;
    leaf.sample.cloud = p.plant.subset(idx);
    leaf.sample.parts[kPartStem] = p.plant.subset(stem);
    leaf.index = k;
    leaf.truth = truth->second;
    out.push_back(std::move(leaf));
  }
  return out;
}

}  // namespace tb::test
