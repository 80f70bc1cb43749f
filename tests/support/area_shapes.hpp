// Leaves with known areas for the leaf area and perimeter tests
// (tests/methods/area/, tests/methods/perimeter/, tests/methods/common/):
// a tilted grid, ellipse leaves (synthetic/analytic_leaf.hpp) flat or bent
// developably, a leaf scanned from both sides, a spherical cap, and the
// sweeps' 14 x 7 cm leaf.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/geometry.hpp"
#include "core/random.hpp"
#include "core/sample.hpp"
#include "synthetic/analytic_leaf.hpp"

namespace tb::test {

// A tilt and turn that no method can lean on.
inline Eigen::Matrix3d tilt() { return Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).toRotationMatrix(); }

// A regular grid of nx x ny points, pitch h, tilted and moved.
inline PointCloud grid(int nx, int ny, double h) {
  PointCloud c;
  const Eigen::Matrix3d rot = tilt();
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) c.points.push_back(rot * Vec3(i * h, j * h, 0) + Vec3(0.3, -0.2, 1.1));
  return c;
}

// An ellipse leaf of semi-axes a, b, bent onto radius R (infinity: flat),
// n points, tilted 30 deg and turned 20 deg.
inline EllipseLeafSpec ellipse_spec(double a, double b, double R, std::size_t n, std::uint64_t seed = 1) {
  EllipseLeafSpec e;
  e.semi_length = a;
  e.semi_width = b;
  e.bend_radius = R;
  e.inclination_deg = 30;
  e.azimuth_deg = 20;
  e.points = n;
  e.seed = seed;
  return e;
}

// The unit normal of a flat ellipse_spec leaf (analytic_leaf.cpp's rotation).
inline Vec3 spec_normal(const EllipseLeafSpec& e) {
  constexpr double kPi = std::numbers::pi;
  return (Eigen::AngleAxisd(e.azimuth_deg * kPi / 180, Vec3::UnitZ()) *
          Eigen::AngleAxisd(e.inclination_deg * kPi / 180, Vec3::UnitY()) * Vec3::UnitZ());
}

// Two layers of the same leaf `gap` apart along its normal, independently
// sampled: a leaf scanned from both sides (tissue thickness or multi-view
// registration error). Bent leaves get the parallel surface (radius R - gap
// about the same axis).
inline PointCloud two_layers(const EllipseLeafSpec& e, double gap) {
  PointCloud c = make_ellipse_leaf(e, "front").cloud;
  EllipseLeafSpec back = e;
  back.seed = e.seed + 1000;
  back.centre = e.centre + gap * spec_normal(e);
  if (std::isfinite(e.bend_radius)) back.bend_radius = e.bend_radius - gap;
  const auto other = make_ellipse_leaf(back, "back").cloud.points;
  c.points.insert(c.points.end(), other.begin(), other.end());
  return c;
}

// n points uniform by area on a spherical cap of sphere radius R and height
// h (Archimedes: z uniform), tilted.
inline PointCloud spherical_cap(double R, double h, std::size_t n, std::uint64_t seed) {
  constexpr double kPi = std::numbers::pi;
  Rng rng(seed);
  PointCloud c;
  const Eigen::Matrix3d rot = tilt();
  for (std::size_t i = 0; i < n; ++i) {
    const double z = rng.uniform(R - h, R), phi = rng.uniform(0.0, 2 * kPi), rho = std::sqrt(R * R - z * z);
    c.points.push_back(rot * Vec3(rho * std::cos(phi), rho * std::sin(phi), z));
  }
  return c;
}

// The sweeps' leaf: the 14 x 7 cm ellipse, tilted 30 deg, turned 20 deg,
// n points, noise along the normal (sd, m), bent onto R (infinity: flat).
inline constexpr double kSweepA = 0.07, kSweepB = 0.035;
inline Sample sweep_leaf(std::size_t n, double noise, double R, std::uint64_t seed = 1) {
  EllipseLeafSpec e = ellipse_spec(kSweepA, kSweepB, R, n, seed);
  e.noise_sd = noise;
  return make_ellipse_leaf(e, "sweep");
}

// The sweep leaf's shadow on its mean plane: pi a b flat, 2 pi a b J1(k) / k
// bent (k = a / R).
inline double sweep_shadow(double R) {
  const double A = std::numbers::pi * kSweepA * kSweepB;
  return std::isfinite(R) ? 2 * A * std::cyl_bessel_j(1.0, kSweepA / R) / (kSweepA / R) : A;
}

// Relative error.
inline double rel(double value, double truth) { return value / truth - 1.0; }

}  // namespace tb::test
