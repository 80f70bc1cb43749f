#include "methods/common/vertical.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <limits>

#include "core/error.hpp"

namespace tb {

void require_z_up(const Frame& frame, std::string_view needs) {
  if ((frame.up - Vec3::UnitZ()).norm() > 1e-9)
    fail(fmt::format("needs {}; the sample's up is ({}, {}, {})", needs, frame.up.x(), frame.up.y(), frame.up.z()));
}

double lowest_z(std::span<const Vec3> points) noexcept {
  double z = std::numeric_limits<double>::infinity();
  for (const auto& p : points) z = std::min(z, p.z());
  return z;
}

}  // namespace tb
