// Exact leaves for the PCA and geodesic tests: an ellipse as concentric
// rings that include its boundary (so its extents are exactly 2a and 2b),
// flat or bent developably onto an arc, and the rotation that tilts a leaf
// to an inclination and azimuth.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/sample.hpp"

namespace tb::test {

// Rotation by `inclination_deg` about y, then by `azimuth_deg` about z: a
// leaf in the x-y plane ends up inclined by `inclination_deg` to the z-up
// zenith.
inline Eigen::Matrix3d tilt(double inclination_deg, double azimuth_deg) {
  constexpr double kPi = std::numbers::pi;
  return (Eigen::AngleAxisd(azimuth_deg * kPi / 180, Vec3::UnitZ()) *
          Eigen::AngleAxisd(inclination_deg * kPi / 180, Vec3::UnitY()))
      .toRotationMatrix();
}

// An ellipse (semi-axes a, b) as 20 concentric rings of 360 points that
// include the boundary, and its centre; optionally bent onto an arc of
// radius R along its length (R = infinity: flat), then rotated and moved.
inline PointCloud ellipse_rings(double a, double b, double R, const Eigen::Matrix3d& rot, const Vec3& shift) {
  constexpr double kPi = std::numbers::pi;
  PointCloud c;
  for (int ring = 1; ring <= 20; ++ring) {
    const double f = ring / 20.0;
    for (int k = 0; k < 360; ++k) {
      const double th = 2 * kPi * k / 360.0;
      const double s = f * a * std::cos(th), t = f * b * std::sin(th);
      Vec3 p = std::isinf(R) ? Vec3(s, t, 0) : Vec3(R * std::sin(s / R), t, R * (1 - std::cos(s / R)));
      c.points.push_back(rot * p + shift);
    }
  }
  c.points.push_back(shift + rot * Vec3::Zero());
  return c;
}

}  // namespace tb::test
