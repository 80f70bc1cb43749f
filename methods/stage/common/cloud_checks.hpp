// The input checks of the stages that index every point of a cloud
// (filter.statistical_outlier, filter.radius_outlier, filter.voxel,
// filter.mie, smooth.mls): attributes one per point, points finite, not
// empty, fewer than 2^32. Errors name `stage` and the offending value.
#pragma once

#include <span>

#include "core/geometry.hpp"

namespace tb {

void check_points(std::span<const Vec3> points, const char* stage);
// PointCloud::validate, then check_points.
void check_cloud(const PointCloud& cloud, const char* stage);

}  // namespace tb
