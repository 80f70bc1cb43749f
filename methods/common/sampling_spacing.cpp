// The sampling spacing of sampling_spacing.hpp: one k-d tree, k nearest
// neighbours of evenly strided probes, the median density.
#include "methods/common/sampling_spacing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "methods/common/point_index.hpp"

namespace tb {
namespace {

constexpr std::size_t kSpacingK = 8;

}  // namespace

double sampling_spacing(std::span<const Vec3> points, const std::string& method, std::size_t probes) {
  const std::size_t n = points.size();
  if (n < kSpacingK + 1)
    fail(fmt::format("{}: need at least {} points to estimate the point spacing, got {}", method, kSpacingK + 1, n));
  const PointIndex index(points, 10);  // the leaf size these spacings were measured with
  probes = std::clamp<std::size_t>(probes, 1, n);
  const std::size_t stride = n / probes;
  std::vector<double> densities;
  densities.reserve(probes);
  std::array<std::uint32_t, kSpacingK + 1> found{};
  std::array<double, kSpacingK + 1> d2{};
  for (std::size_t p = 0; p < probes; ++p) {
    const std::size_t i = p * stride;
    const std::size_t got = index.knn(points[i], kSpacingK + 1, found.data(), d2.data());
    // The query finds itself first (distance 0); the k-th neighbour is last.
    if (got != kSpacingK + 1) continue;
    const double rk2 = d2[kSpacingK];
    if (rk2 > 0.0) densities.push_back(static_cast<double>(kSpacingK) / (std::numbers::pi * rk2));
  }
  if (densities.empty())
    fail(fmt::format("{}: cannot estimate the point spacing: the {} points have {} or more coincident neighbours "
                     "everywhere",
                     method, n, kSpacingK));
  auto mid = densities.begin() + static_cast<std::ptrdiff_t>(densities.size() / 2);
  std::nth_element(densities.begin(), mid, densities.end());
  return 1.0 / std::sqrt(*mid);
}

}  // namespace tb
