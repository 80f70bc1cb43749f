#include "synthetic/analytic_leaf.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <boost/math/special_functions/ellint_2.hpp>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "core/error.hpp"
#include "core/random.hpp"

namespace tb {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void check(const EllipseLeafSpec& s) {
  const auto bad = [](const std::string& what) { fail_usage("ellipse leaf: " + what); };
  if (!(s.semi_length > 0.0) || !std::isfinite(s.semi_length))
    bad(fmt::format("semi_length must be > 0, got {}", s.semi_length));
  if (!(s.semi_width > 0.0) || s.semi_width > s.semi_length)
    bad(fmt::format("semi_width must be in (0, semi_length = {}], got {}", s.semi_length, s.semi_width));
  if (!(s.bend_radius > 0.0) || s.semi_length / s.bend_radius > std::numbers::pi / 2)
    bad(fmt::format("bend_radius must satisfy semi_length / bend_radius <= pi/2, got {}", s.bend_radius));
  if (!(s.inclination_deg >= 0.0 && s.inclination_deg <= 90.0))
    bad(fmt::format("inclination_deg must be in [0, 90], got {}", s.inclination_deg));
  if (s.points < 1) bad("points must be >= 1");
  if (!(s.noise_sd >= 0.0)) bad(fmt::format("noise_sd must be >= 0, got {}", s.noise_sd));
}

}  // namespace

double ellipse_perimeter(double a, double b) {
  if (b > a) std::swap(a, b);
  const double k = std::sqrt(1.0 - (b * b) / (a * a));
  return 4.0 * a * boost::math::ellint_2(k);
}

Sample make_ellipse_leaf(const EllipseLeafSpec& spec, const std::string& id) {
  check(spec);
  const double a = spec.semi_length, b = spec.semi_width, R = spec.bend_radius;
  const bool flat = std::isinf(R);
  const Eigen::Matrix3d rot = (Eigen::AngleAxisd(spec.azimuth_deg * kDeg, Vec3::UnitZ()) *
                               Eigen::AngleAxisd(spec.inclination_deg * kDeg, Vec3::UnitY()))
                                  .toRotationMatrix();
  // Surface point and unit normal at midrib coordinate s, lateral coordinate t.
  const auto surface = [&](double s, double t, Vec3* normal) {
    Vec3 p, n;
    if (flat) {
      p = {s, t, 0.0};
      n = Vec3::UnitZ();
    } else {
      p = {R * std::sin(s / R), t, R * (1.0 - std::cos(s / R))};
      n = {-std::sin(s / R), 0.0, std::cos(s / R)};
    }
    if (normal) *normal = rot * n;
    return Vec3(rot * p + spec.centre);
  };

  Sample sample;
  sample.id = id;
  sample.level = Level::Leaf;
  sample.species = "analytic_ellipse";
  sample.sensor = spec.noise_sd > 0.0 ? "ideal+gaussian" : "ideal";
  sample.group = flat ? "flat" : "bent";
  Rng rng(spec.seed);
  auto& pts = sample.cloud.points;
  pts.reserve(spec.points);
  // Uniform by area: the bending is an isometry, so uniform in (s, t).
  while (pts.size() < spec.points) {
    const double s = rng.uniform(-a, a), t = rng.uniform(-b, b);
    if ((s * s) / (a * a) + (t * t) / (b * b) > 1.0) continue;
    Vec3 n;
    Vec3 p = surface(s, t, &n);
    if (spec.noise_sd > 0.0) p += rng.normal(0.0, spec.noise_sd) * n;
    pts.push_back(p);
  }
  sample.key_points.base = surface(-a, 0.0, nullptr);
  sample.key_points.tip = surface(a, 0.0, nullptr);
  sample.key_points.width_left = surface(0.0, -b, nullptr);
  sample.key_points.width_right = surface(0.0, b, nullptr);
  sample.truth[Trait::LeafLength] = 2.0 * a;
  sample.truth[Trait::LeafWidth] = 2.0 * b;
  sample.truth[Trait::LeafArea] = std::numbers::pi * a * b;
  sample.truth[Trait::LeafPerimeter] = ellipse_perimeter(a, b);
  sample.truth[Trait::LeafInclination] = spec.inclination_deg;
  return sample;
}

std::vector<Sample> builtin_leaf_set(std::uint64_t seed, std::size_t count) {
  Rng rng(seed);
  std::vector<Sample> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    EllipseLeafSpec spec;
    const double length = rng.uniform(0.08, 0.20);
    const double aspect = rng.uniform(1.3, 2.0);
    spec.semi_length = length / 2.0;
    spec.semi_width = spec.semi_length / aspect;
    const bool bent = i % 2 == 1;
    if (bent) spec.bend_radius = spec.semi_length / rng.uniform(0.2, 0.6);
    spec.inclination_deg = rng.uniform(0.0, 60.0);
    spec.azimuth_deg = rng.uniform(0.0, 360.0);
    spec.centre = {rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(0.1, 0.5)};
    spec.noise_sd = i % 3 == 2 ? 0.0005 : 0.0;
    spec.points = 4000;
    spec.seed = derive_seed(seed, "builtin_leaf", std::to_string(i));
    Sample leaf = make_ellipse_leaf(spec, fmt::format("leaf_{:02d}", i));
    // Key points as an operator picks them: points of the cloud (the
    // nearest to the true ones), so no method measures exact truth points.
    const auto pick = [&](std::optional<Vec3>& k) {
      if (!k) return;
      const auto& pts = leaf.cloud.points;
      *k = *std::min_element(pts.begin(), pts.end(), [&](const Vec3& a, const Vec3& b) {
        return (a - *k).squaredNorm() < (b - *k).squaredNorm();
      });
    };
    pick(leaf.key_points.base);
    pick(leaf.key_points.tip);
    pick(leaf.key_points.width_left);
    pick(leaf.key_points.width_right);
    out.push_back(std::move(leaf));
  }
  return out;
}

}  // namespace tb
