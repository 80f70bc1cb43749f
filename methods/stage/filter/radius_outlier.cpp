#include "methods/stage/filter/radius_outlier.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/sample.hpp"
#include "methods/stage/common/cloud_checks.hpp"
#include "methods/stage/common/morton_point_index.hpp"

namespace tb {
namespace {

constexpr const char* kId = "filter.radius_outlier";

}  // namespace

const OptionTable<RadiusOutlierOptions>& RadiusOutlierOptions::table() {
  using O = RadiusOutlierOptions;
  static const auto t =
      OptionTable<O>()
          .option("radius", &O::radius, Range::open_closed(0, 10), "m", "neighbourhood radius (closed)",
                  "ours: mvs-ornamentals II-D, eggplant-lw 2.1 print none; ~20 neighbours at 2 mm spacing")
          .option("min_neighbours", &O::min_neighbours, Range::closed(0, 10000), "count",
                  "other points within radius a point needs to stay",
                  "ours: removes clumps of up to 5 points, keeps leaf edges at Kinect spacings");
  return t;
}

FilterSplit radius_outlier(std::span<const Vec3> points, double radius, int min_neighbours) {
  RadiusOutlierOptions o;
  o.radius = radius, o.min_neighbours = min_neighbours;
  RadiusOutlierOptions::table().check(o);
  check_points(points, kId);
  const std::size_t n = points.size(), want = static_cast<std::size_t>(min_neighbours) + 1;
  const double r2 = radius * radius;
  const MortonPointIndex index(points, 16);
  std::vector<char> keep(n, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const tbb::blocked_range<std::size_t>& range) {
    std::vector<std::uint32_t> pos(want);
    std::vector<double> d2(want);
    for (std::size_t p = range.begin(); p != range.end(); ++p) {
      const std::size_t got = index.knn(index.sorted()[p], want, pos.data(), d2.data());
      keep[index.order()[p]] = got == want && d2[want - 1] <= r2;
    }
  });
  return split_by(n, keep);
}

std::vector<std::size_t> radius_outlier_keep(std::span<const Vec3> points, double radius, int min_neighbours) {
  return radius_outlier(points, radius, min_neighbours).kept;
}

Stage filter_radius_outlier_stage() {
  return make_stage<RadiusOutlierOptions>(
      {.id = kId,
       .citation = {"mvs-ornamentals", "II-D (radius-based outlier filter, ref. 45); eggplant-lw 2.1 (ref. 43)"},
       .summary = "radius outlier removal (PCL's semantics): keeps points with >= min_neighbours others within "
                  "radius; removed to part outliers"},
      [](Sample& sample, const RadiusOutlierOptions& o, StageReport& report) {
        sample.cloud.validate(kId);
        const FilterSplit split = radius_outlier(sample.cloud.points, o.radius, o.min_neighbours);
        report_split(kId, split, kPartOutliers, report);
        apply_split(sample, split, kPartOutliers);
      });
}

}  // namespace tb
