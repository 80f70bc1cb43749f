// Leaves for the geodesic method tests: an ellipse sampled on a square
// lattice (exact shortest paths along its rows), and a uniform sample with
// its key points added to the cloud (no snapping: a path can only be longer
// than the straight distance between its ends).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/sample.hpp"
#include "synthetic/analytic_leaf.hpp"

namespace tb::test {

// An elliptic leaf sampled on a square lattice of spacing h in its (midrib,
// lateral) coordinates, a and b multiples of h so the four key points are
// lattice points; flat, or bent developably onto an arc of radius R; then
// turned and moved. The midrib and the widest cross-section are lattice
// rows, so the shortest graph path between the key points runs along them.
inline Sample lattice_leaf(double a, double b, double h, double R, const Eigen::Matrix3d& rot, const Vec3& shift) {
  const auto surface = [&](double s, double t) {
    const Vec3 p = std::isinf(R) ? Vec3(s, t, 0) : Vec3(R * std::sin(s / R), t, R * (1 - std::cos(s / R)));
    return Vec3(rot * p + shift);
  };
  Sample leaf;
  leaf.id = "lattice";
  const int na = static_cast<int>(std::lround(a / h)), nb = static_cast<int>(std::lround(b / h));
  for (int i = -na; i <= na; ++i)
    for (int j = -nb; j <= nb; ++j) {
      const double s = i * h, t = j * h;
      if ((s * s) / (a * a) + (t * t) / (b * b) <= 1.0 + 1e-12) leaf.cloud.points.push_back(surface(s, t));
    }
  leaf.key_points.base = surface(-a, 0);
  leaf.key_points.tip = surface(a, 0);
  leaf.key_points.width_left = surface(0, -b);
  leaf.key_points.width_right = surface(0, b);
  return leaf;
}

// make_ellipse_leaf with its four key points added to the cloud, so that
// snapping moves no key point: then a path can only be longer than the
// straight distance between the ends.
inline Sample sampled_leaf(double a, double b, double R, double points_per_mm2, double noise_sd, std::uint64_t seed) {
  EllipseLeafSpec spec;
  spec.semi_length = a;
  spec.semi_width = b;
  spec.bend_radius = R;
  spec.inclination_deg = 35;
  spec.azimuth_deg = 70;
  spec.centre = {0.1, -0.2, 0.4};
  spec.noise_sd = noise_sd;
  spec.points = static_cast<std::size_t>(std::numbers::pi * a * b * 1e6 * points_per_mm2);
  spec.seed = seed;
  Sample s = make_ellipse_leaf(spec, "sampled");
  for (const auto& k : {s.key_points.base, s.key_points.tip, s.key_points.width_left, s.key_points.width_right})
    s.cloud.points.push_back(*k);
  return s;
}

}  // namespace tb::test
