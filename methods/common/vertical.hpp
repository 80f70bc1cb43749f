// The vertical of a sample, for the methods that measure along z (the
// turntable axis, the stalk moved onto z): the check that the frame is z
// up, and the lowest z of a point set.
#pragma once

#include <span>
#include <string_view>

#include "core/geometry.hpp"
#include "core/sample.hpp"

namespace tb {

// Throws tb::Error "needs <needs>; the sample's up is (x, y, z)" unless
// `frame` is z up (within 1e-9).
void require_z_up(const Frame& frame, std::string_view needs);

// The least z of `points`; +infinity when there are none.
[[nodiscard]] double lowest_z(std::span<const Vec3> points) noexcept;

}  // namespace tb
