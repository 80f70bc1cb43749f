// Sampling spacing and Heron's formula for the leaf-area methods (see
// area_support.hpp).
#include "methods/area/area_support.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <nanoflann.hpp>
#include <numbers>
#include <vector>

#include "core/error.hpp"

namespace tb {
namespace {

struct PointsAdaptor {
  std::span<const Vec3> points;
  [[nodiscard]] std::size_t kdtree_get_point_count() const { return points.size(); }
  [[nodiscard]] double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using L2 = nanoflann::L2_Simple_Adaptor<double, PointsAdaptor, double, std::uint32_t>;
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<L2, PointsAdaptor, 3, std::uint32_t>;

constexpr std::size_t kSpacingK = 8;

}  // namespace

double sampling_spacing(std::span<const Vec3> points, const std::string& method, std::size_t probes) {
  const std::size_t n = points.size();
  if (n < kSpacingK + 1)
    fail(fmt::format("{}: need at least {} points to estimate the point spacing, got {}", method, kSpacingK + 1, n));
  const PointsAdaptor adaptor{points};
  const KdTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  probes = std::clamp<std::size_t>(probes, 1, n);
  const std::size_t stride = n / probes;
  std::vector<double> densities;
  densities.reserve(probes);
  std::array<std::uint32_t, kSpacingK + 1> found{};
  std::array<double, kSpacingK + 1> d2{};
  for (std::size_t p = 0; p < probes; ++p) {
    const std::size_t i = p * stride;
    const std::size_t got = tree.knnSearch(points[i].data(), kSpacingK + 1, found.data(), d2.data());
    // The query finds itself first (distance 0); the k-th neighbour is last.
    const double rk2 = d2[got - 1];
    if (got == kSpacingK + 1 && rk2 > 0.0) densities.push_back(static_cast<double>(kSpacingK) / (std::numbers::pi * rk2));
  }
  if (densities.empty())
    fail(fmt::format("{}: cannot estimate the point spacing: the {} points have {} or more coincident neighbours "
                     "everywhere",
                     method, n, kSpacingK));
  auto mid = densities.begin() + static_cast<std::ptrdiff_t>(densities.size() / 2);
  std::nth_element(densities.begin(), mid, densities.end());
  return 1.0 / std::sqrt(*mid);
}

double heron_area(double a, double b, double c) noexcept {
  // Kahan, "Miscalculating area and angles of a needle-like triangle" (2014).
  if (a < b) std::swap(a, b);
  if (a < c) std::swap(a, c);
  if (b < c) std::swap(b, c);
  const double q = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return q > 0.0 ? 0.25 * std::sqrt(q) : 0.0;
}

double heron_area(const Vec3& p, const Vec3& q, const Vec3& r) noexcept {
  return heron_area((q - p).norm(), (r - q).norm(), (p - r).norm());
}

}  // namespace tb
