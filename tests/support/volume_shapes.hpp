// Point sets with exact volumes for the volume methods' tests: a cubic
// lattice and uniform samples of a ball (seeded).
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/random.hpp"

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

}  // namespace tb::test
