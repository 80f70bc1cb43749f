// The camera -> turntable pose of one turntable view, from the table's axis
// given in the camera frame: shared by the readers (views.csv of real depth
// frames) and the registration stages (an estimated axis).
#pragma once

#include <Eigen/Geometry>

#include "core/geometry.hpp"

namespace tb {

// The turntable frame has z along the axis (up), its origin at
// `axis_point`, y the optical axis (camera z) projected off the axis; the
// view at table angle `angle_deg` is that frame turned by -angle_deg about
// z. Throws tb::Error (Input) on a zero or non-finite axis, or one along the
// optical axis.
[[nodiscard]] Eigen::Isometry3d turntable_pose_from_axis(const Vec3& axis_point, const Vec3& axis_direction,
                                                         double angle_deg);

}  // namespace tb
