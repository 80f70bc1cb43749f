#include "methods/angle/ransac_plane.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "core/error.hpp"
#include "methods/stage.hpp"
#include "core/random.hpp"
#include "methods/common/pca.hpp"

namespace tb {
namespace {
constexpr const char* kId = "angle.ransac_plane";
}

const OptionTable<RansacPlaneOptions>& RansacPlaneOptions::table() {
  using O = RansacPlaneOptions;
  const std::string paper = "corn-tof 3.4";
  static const auto t =
      OptionTable<O>()
          .option("radius", &O::radius, Range::open_closed(0.0, 10.0), "m", "leaf points this close to the stem axis",
                  paper)
          .option("probability", &O::probability, Range::open(0.0, 1.0), "",
                  "p: probability of drawing one all-inlier sample", paper)
          .option("max_iterations", &O::max_iterations, Range::closed(1, 1e7), "count", "most RANSAC iterations", paper)
          .option("inlier_distance", &O::inlier_distance, Range::open_closed(0.0, 1.0), "m",
                  "a point this close to the plane is an inlier", "ours: not printed")
          .flag("refine", &O::refine, "least-squares refit of the kept plane to its inliers",
                "ours: PCL SACSegmentation's optimize-coefficients default")
          .include(StemAxisOptions::table());
  return t;
}

double ransac_iterations(double p, double w, int max_iterations) {
  const double cap = static_cast<double>(max_iterations);
  if (!(w > 0.0)) return cap;
  const double w3 = w * w * w;
  if (w3 >= 1.0) return 0.0;
  return std::min(cap, std::log(1.0 - p) / std::log(1.0 - w3));
}

RansacPlaneResult angle_ransac_plane(std::span<const Vec3> leaf, const Line3& axis, const RansacPlaneOptions& o,
                                     std::uint64_t seed) {
  RansacPlaneOptions::table().check(o);
  std::vector<Vec3> near;
  for (const auto& p : leaf)
    if (axis.distance(p) <= o.radius) near.push_back(p);
  RansacPlaneResult r;
  r.axis = axis;
  r.near_points = near.size();
  if (near.size() < 3)
    fail(fmt::format("{} leaf points within {} m of the stem axis, a plane needs 3", near.size(), o.radius));
  const std::size_t n = near.size();
  Rng rng(seed);
  double k = o.max_iterations;
  Vec3 best_n = Vec3::UnitZ(), best_p = near[0];
  std::size_t best = 0;
  bool found = false;
  while (static_cast<double>(r.iterations) < k && r.iterations < static_cast<std::size_t>(o.max_iterations)) {
    ++r.iterations;
    const std::size_t i = rng.below(n);
    std::size_t j = rng.below(n - 1);
    j += j >= i;
    std::size_t l = rng.below(n - 2);
    for (const std::size_t m : {std::min(i, j), std::max(i, j)}) l += l >= m;  // distinct from both
    const Vec3 nrm = (near[j] - near[i]).cross(near[l] - near[i]);
    const double len = nrm.norm();
    if (!(len > 1e-30)) continue;
    const Vec3 u = nrm / len;
    std::size_t in = 0;
    for (const auto& p : near) in += std::abs(u.dot(p - near[i])) <= o.inlier_distance;
    if (!found || in > best) {
      found = true;
      best = in;
      best_n = u;
      best_p = near[i];
      k = ransac_iterations(o.probability, static_cast<double>(best) / static_cast<double>(n), o.max_iterations);
    }
  }
  if (!found) fail(fmt::format("the {} leaf points near the stem are collinear: no plane", n));
  if (o.refine) {
    std::vector<Vec3> in;
    for (const auto& p : near)
      if (std::abs(best_n.dot(p - best_p)) <= o.inlier_distance) in.push_back(p);
    try {
      best_n = pca_frame(in, kId, true).axis(2).normalized();
    } catch (const Error&) {
      // collinear inliers: keep the three-point plane
    }
  }
  r.normal = best_n;
  r.inliers = best;
  r.leaf_angle = std::asin(std::min(1.0, std::abs(best_n.dot(axis.direction)))) * 180.0 / std::numbers::pi;
  return r;
}

Method angle_ransac_plane_method() {
  return make_method<RansacPlaneOptions>(
      {.id = kId,
       .level = Level::Leaf,
       .traits = {Trait::LeafAngle},
       .citation = {"corn-tof", "2.4.3, 3.4"},
       .summary = "RANSAC plane (adaptive k) of the leaf points within 0.05 m of the stem axis; angle between plane "
                  "and axis",
       .needs_parts = {kPartStemAxis, kPartStem}},
      [](const Sample& sample, const RansacPlaneOptions& o, std::uint64_t seed) {
        std::string axis_source;
        const Line3 axis = leaf_stem_axis(sample, o, kId, &axis_source);
        const RansacPlaneResult r = angle_ransac_plane(sample.cloud.points, axis, o, seed);
        Measurement out;
        out.values[Trait::LeafAngle] = r.leaf_angle;
        out.details["near_points"] = static_cast<double>(r.near_points);
        out.details["inliers"] = static_cast<double>(r.inliers);
        out.details["iterations"] = static_cast<double>(r.iterations);
        out.notes.push_back("stem axis: " + axis_source);
        return out;
      });
}

}  // namespace tb
