#include "methods/stage/filter/hsi_plant.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "core/error.hpp"
#include "core/sample.hpp"

namespace tb {
namespace {

constexpr const char* kId = "filter.hsi_plant";

}  // namespace

const OptionTable<HsiPlantOptions>& HsiPlantOptions::table() {
  using O = HsiPlantOptions;
  static const auto t =
      OptionTable<O>()
          .option("plant_min_saturation", &O::plant_min_saturation, Range::closed(0, 1), "",
                  "eq. 1: plant needs S above this", "lettuce-kinect 2.3, eq. 1 (printed '01l', read 0.1)")
          .option("plant_min_intensity", &O::plant_min_intensity, Range::closed(0, 1), "",
                  "eq. 1: plant needs I above this", "lettuce-kinect 2.3, eq. 1")
          .option("non_plant_max_saturation", &O::non_plant_max_saturation, Range::closed(0, 1), "",
                  "eq. 2: S below this is non-plant", "lettuce-kinect 2.3, eq. 2 (printed '0l', read 0.1)")
          .option("smooth_radius", &O::smooth_radius, Range::closed(0, 0.1), "m",
                  "radius of the colour smoothing before the test; 0 = raw colours",
                  "ours: 2.3 smooths 'using a neighbor-based weighting method' it does not give; 2 Kinect pixels at "
                  "0.75 m");
  return t;
}

Hsi rgb_to_hsi(double r, double g, double b) noexcept {
  Hsi c;
  const double sum = r + g + b;
  c.i = sum / (3.0 * 255.0);
  if (sum <= 0.0) return c;  // black: S and H undefined, 0 (ours)
  c.s = 1.0 - 3.0 * std::min({r, g, b}) / sum;
  const double y = std::sqrt(3.0) * (g - b), x = 2.0 * r - g - b;
  if (y == 0.0 && x == 0.0) return c;  // grey: H undefined, 0 (ours)
  double h = std::atan2(y, x) / (2.0 * std::numbers::pi);
  if (h < 0.0) h += 1.0;
  c.h = h >= 1.0 ? 0.0 : h;  // -0 rounding up to 1 stays inside [0, 1)
  return c;
}

bool hsi_is_plant(const Hsi& c, const HsiPlantOptions& o) noexcept {
  return c.s > o.plant_min_saturation && c.i > o.plant_min_intensity &&
         c.i > hsi_surface(kHsiPlantSurface, c.h, c.s);
}

bool hsi_is_non_plant(const Hsi& c, const HsiPlantOptions& o) noexcept {
  return c.s < o.non_plant_max_saturation || c.i < hsi_surface(kHsiNonPlantSurface, c.h, c.s);
}

std::vector<Eigen::Vector3f> smoothed_colours(const PointCloud& cloud, double radius) {
  if (!cloud.has_colors() || cloud.colors.size() != cloud.size())
    fail(fmt::format("the cloud needs one colour per point, got {} colours for {} points", cloud.colors.size(),
                     cloud.size()));
  const std::size_t n = cloud.size();
  std::vector<Eigen::Vector3f> out(n);
  const auto raw = [&](std::size_t i) {
    const Rgb& c = cloud.colors[i];
    return Eigen::Vector3f(c.r, c.g, c.b);
  };
  if (!(radius > 0.0) || n == 0) {
    for (std::size_t i = 0; i < n; ++i) out[i] = raw(i);
    return out;
  }
  // A uniform grid of cells one radius wide, points sorted by cell: the
  // neighbours of a point lie in the 3 x 3 columns of 3 cells around its
  // own, each a contiguous run of the sorted order. For the dense, evenly
  // spread neighbourhoods of a merged scan (tens to hundreds of points) this
  // is several times faster than a k-d tree's radius search.
  Vec3 lo = cloud.points[0], hi = lo;
  for (const auto& p : cloud.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  if (!lo.allFinite() || !hi.allFinite()) fail("the cloud has a non-finite point");
  const Vec3 extent = (hi - lo) / radius;
  const double cells = (extent.x() + 3) * (extent.y() + 3) * (extent.z() + 3);
  if (!(cells < 4e18))
    fail(fmt::format("smooth_radius {} m is too small for the cloud's extent ({:.3g} x {:.3g} x {:.3g} m)", radius,
                     hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z()));
  // Cell coordinates start at 1 so that the neighbours' at -1 stay >= 0.
  const auto ny = static_cast<std::int64_t>(extent.y()) + 3, nz = static_cast<std::int64_t>(extent.z()) + 3;
  std::vector<std::array<std::int64_t, 3>> cell(n);
  std::vector<std::int64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 c = (cloud.points[i] - lo) / radius;
    cell[i] = {static_cast<std::int64_t>(c.x()) + 1, static_cast<std::int64_t>(c.y()) + 1,
               static_cast<std::int64_t>(c.z()) + 1};
    key[i] = (cell[i][0] * ny + cell[i][1]) * nz + cell[i][2];
  }
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  std::vector<std::int64_t> sorted_key(n);
  std::vector<Vec3> sorted_point(n);
  std::vector<Eigen::Vector3f> sorted_colour(n);
  for (std::size_t k = 0; k < n; ++k)
    sorted_key[k] = key[order[k]], sorted_point[k] = cloud.points[order[k]], sorted_colour[k] = raw(order[k]);
  const double r2 = radius * radius, inv_r2 = 1.0 / r2;
  // Each point sums its neighbours in the sorted order: reproducible
  // whatever the threads do.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 2048), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t k = range.begin(); k != range.end(); ++k) {
      const std::size_t i = order[k];
      const Vec3& p = sorted_point[k];
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      double weight = 0.0;
      for (std::int64_t dx = -1; dx <= 1; ++dx)
        for (std::int64_t dy = -1; dy <= 1; ++dy) {
          const std::int64_t base = ((cell[i][0] + dx) * ny + (cell[i][1] + dy)) * nz + cell[i][2];
          auto first = std::lower_bound(sorted_key.begin(), sorted_key.end(), base - 1);
          const auto last = std::upper_bound(first, sorted_key.end(), base + 1);
          for (auto j = static_cast<std::size_t>(first - sorted_key.begin()),
                    end = static_cast<std::size_t>(last - sorted_key.begin());
               j < end; ++j) {
            const double d2 = (sorted_point[j] - p).squaredNorm();
            if (!(d2 < r2)) continue;
            const double t = 1.0 - d2 * inv_r2, w = t * t;  // (1 - d^2 / r^2)^2
            sum += w * sorted_colour[j].cast<double>();
            weight += w;
          }
        }
      out[i] = weight > 0.0 ? Eigen::Vector3f((sum / weight).cast<float>()) : raw(i);
    }
  });
  return out;
}

HsiSplit hsi_plant_split(const PointCloud& cloud, const HsiPlantOptions& options) {
  HsiPlantOptions::table().check(options);
  if (!cloud.has_colors())
    fail(fmt::format("the cloud has no colours ({} points); the HSI models need RGB", cloud.size()));
  HsiSplit split;
  const auto classify = [&](std::size_t i, const Hsi& c) {
    const bool plant = hsi_is_plant(c, options), non_plant = hsi_is_non_plant(c, options);
    if (plant) split.plant.push_back(i);
    if (non_plant) split.non_plant.push_back(i);
    if (!plant && !non_plant) split.ambiguous.push_back(i);
    if (plant && non_plant) ++split.both;
  };
  if (options.smooth_radius > 0.0) {
    const auto colours = smoothed_colours(cloud, options.smooth_radius);
    for (std::size_t i = 0; i < cloud.size(); ++i)
      classify(i, rgb_to_hsi(colours[i].x(), colours[i].y(), colours[i].z()));
  } else {
    if (cloud.colors.size() != cloud.size())
      fail(fmt::format("the cloud needs one colour per point, got {} colours for {} points", cloud.colors.size(),
                       cloud.size()));
    for (std::size_t i = 0; i < cloud.size(); ++i) classify(i, rgb_to_hsi(cloud.colors[i]));
  }
  return split;
}

Stage filter_hsi_plant_stage() {
  return make_stage<HsiPlantOptions>(
      {.id = kId,
       .citation = {"lettuce-kinect", "2.3, eq. 1-2"},
       .summary = "plant / non-plant split by the paper's HSI quadric models; the cloud becomes the plant, parts "
                  "non_plant and hsi_ambiguous"},
      [](Sample& sample, const HsiPlantOptions& o, StageReport& report) {
        sample.cloud.validate(kId);
        const HsiSplit split = hsi_plant_split(sample.cloud, o);
        PointCloud plant = sample.cloud.subset(split.plant);
        sample.parts[kPartNonPlant] = sample.cloud.subset(split.non_plant);
        sample.parts[kPartHsiAmbiguous] = sample.cloud.subset(split.ambiguous);
        const std::size_t total = sample.cloud.size();
        sample.cloud = std::move(plant);
        report.values["plant_points"] = static_cast<double>(split.plant.size());
        report.values["non_plant_points"] = static_cast<double>(split.non_plant.size());
        report.values["ambiguous_points"] = static_cast<double>(split.ambiguous.size());
        report.values["both_points"] = static_cast<double>(split.both);
        report.notes.push_back(fmt::format("{}: {} plant, {} non-plant, {} ambiguous of {} points ({} in both; "
                                           "colours smoothed over {} m)",
                                           kId, split.plant.size(), split.non_plant.size(), split.ambiguous.size(),
                                           total, split.both, o.smooth_radius));
      });
}

}  // namespace tb
