// Point sets for the volume methods' tests: with exact volumes, a cubic
// lattice and uniform samples of a ball (seeded); and a synthetic lettuce's
// organ surfaces, against its truth.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/organ.hpp"
#include "core/random.hpp"
#include "synthetic/plant.hpp"
#include "synthetic/sensor_ideal.hpp"

namespace tb::test {

// n^3 points o + h (i, j, k), 0 <= i, j, k < n.
inline std::vector<Vec3> cubic_lattice(int n, double h, const Vec3& o) {
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) p.push_back(o + h * Vec3(i, j, k));
  return p;
}

// n uniform volume samples of the ball of radius R about the origin.
inline std::vector<Vec3> ball_volume(double R, std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec3> p;
  while (p.size() < n) {
    const Vec3 q(rng.uniform(-R, R), rng.uniform(-R, R), rng.uniform(-R, R));
    if (q.norm() <= R) p.push_back(q);
  }
  return p;
}

// The synthetic lettuce of `day` (drawn with seed 7 + day) and `density`
// area-uniform samples per m² of its blades, petioles and stem (what the
// plant-level methods measure: plant_point_selection.hpp), seed 3.
struct LettuceSample {
  PlantModel plant;
  PointCloud cloud;
};
inline LettuceSample lettuce_organ_samples(int day, double density) {
  Rng rng(7 + day);
  LettuceSample out{build_plant(random_plant_spec({PlantKind::Lettuce, day, 0}, rng)), {}};
  std::vector<char> keep(out.plant.scene.face_label.size());
  for (std::size_t f = 0; f < keep.size(); ++f) {
    const int l = out.plant.scene.face_label[f];
    keep[f] = organ::is_leaf(l) || l == organ::stem || l == organ::petiole ? 1 : 0;
  }
  std::vector<std::int32_t> faces;
  out.cloud = sample_faces(out.plant.scene, density, 3, faces, &keep);
  return out;
}

}  // namespace tb::test
