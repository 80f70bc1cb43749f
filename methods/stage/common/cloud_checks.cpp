#include "methods/stage/common/cloud_checks.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace tb {

void check_points(std::span<const Vec3> points, const char* stage) {
  if (points.empty()) fail(fmt::format("{}: the cloud is empty", stage));
  if (points.size() >= std::size_t{0xffffffffu})
    fail(fmt::format("{}: {} points, more than the 2^32 - 1 this stage indexes", stage, points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      fail(fmt::format("{}: point {} is not finite ({}, {}, {})", stage, i, points[i].x(), points[i].y(),
                       points[i].z()));
}

void check_cloud(const PointCloud& cloud, const char* stage) {
  cloud.validate(stage);
  check_points(cloud.points, stage);
}

}  // namespace tb
