#include "core/turntable.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "core/error.hpp"

namespace tb {

Eigen::Isometry3d turntable_pose_from_axis(const Vec3& axis_point, const Vec3& axis_direction, double angle_deg) {
  const double n = axis_direction.norm();
  if (!(n > 0.0) || !axis_direction.allFinite() || !axis_point.allFinite() || !std::isfinite(angle_deg))
    fail_input(fmt::format("turntable axis through ({}, {}, {}) along ({}, {}, {}) at {} deg is not usable",
                           axis_point.x(), axis_point.y(), axis_point.z(), axis_direction.x(), axis_direction.y(),
                           axis_direction.z(), angle_deg));
  const Vec3 z = axis_direction / n;
  const Vec3 forward = Vec3::UnitZ();  // the optical axis in the camera frame
  Vec3 y = forward - forward.dot(z) * z;
  if (y.norm() < 1e-6)
    fail_input(fmt::format("turntable axis ({}, {}, {}) runs along the optical axis: no y direction", z.x(), z.y(),
                           z.z()));
  y.normalize();
  Eigen::Matrix3d frame;  // columns: the turntable axes in camera coordinates
  frame.col(0) = y.cross(z);
  frame.col(1) = y;
  frame.col(2) = z;
  Eigen::Isometry3d pose0 = Eigen::Isometry3d::Identity();
  pose0.linear() = frame.transpose();
  pose0.translation() = -(frame.transpose() * axis_point);
  constexpr double kDegree = std::numbers::pi / 180.0;
  return Eigen::Isometry3d(Eigen::AngleAxisd(-angle_deg * kDegree, Vec3::UnitZ())) * pose0;
}

}  // namespace tb
