// Point samples of synthetic leaves for the length and width method tests:
// points uniform by area on a parametric leaf's blade mesh
// (synthetic/leaf_blade), with optional Gaussian noise along each face's
// normal, carrying the model's key points and truth (the mesh lies within
// 1e-4 relative of the true surface, leaf_blade.hpp, far below the methods'
// sampling errors); and the analytic ellipse the plane-family tests start
// from.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/random.hpp"
#include "core/sample.hpp"
#include "synthetic/analytic_leaf.hpp"
#include "synthetic/leaf_blade.hpp"

namespace tb::test {

inline Sample sample_leaf_model(const LeafModel& model, std::size_t points, double noise_sd, std::uint64_t seed) {
  const auto& mesh = model.blade;
  std::vector<double> cumulative;
  cumulative.reserve(mesh.faces.size());
  double total = 0.0;
  for (const auto& f : mesh.faces) {
    const Vec3 &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]], &c = mesh.vertices[f[2]];
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative.push_back(total);
  }
  Sample s;
  s.id = "leaf";
  s.level = Level::Leaf;
  s.key_points = model.key_points;
  s.truth = model.truth;
  Rng rng(seed);
  s.cloud.points.reserve(points);
  for (std::size_t i = 0; i < points; ++i) {
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), rng.uniform() * total);
    const auto& f = mesh.faces[static_cast<std::size_t>(std::min<std::ptrdiff_t>(
        it - cumulative.begin(), static_cast<std::ptrdiff_t>(mesh.faces.size()) - 1))];
    const Vec3 &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]], &c = mesh.vertices[f[2]];
    double r1 = rng.uniform(), r2 = rng.uniform();
    if (r1 + r2 > 1.0) r1 = 1.0 - r1, r2 = 1.0 - r2;
    Vec3 p = a + r1 * (b - a) + r2 * (c - a);
    if (noise_sd > 0.0) p += rng.normal(0.0, noise_sd) * (b - a).cross(c - a).normalized();
    s.cloud.points.push_back(p);
  }
  return s;
}

// An ellipse leaf (semi-axes a, b; bent onto radius R, infinity: flat)
// centred at (0.3, -1.2, 0.8), with the sample's exact key points.
inline Sample ellipse_leaf(double a, double b, double R, double inclination, double azimuth, std::size_t points = 4000,
                           double noise = 0.0, std::uint64_t seed = 1) {
  EllipseLeafSpec e;
  e.semi_length = a;
  e.semi_width = b;
  e.bend_radius = R;
  e.inclination_deg = inclination;
  e.azimuth_deg = azimuth;
  e.centre = {0.3, -1.2, 0.8};
  e.points = points;
  e.noise_sd = noise;
  e.seed = seed;
  return make_ellipse_leaf(e, "ellipse");
}

}  // namespace tb::test
