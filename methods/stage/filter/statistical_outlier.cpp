#include "methods/stage/filter/statistical_outlier.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/sample.hpp"
#include "methods/stage/common/cloud_checks.hpp"
#include "methods/stage/common/morton_point_index.hpp"

namespace tb {
namespace {

constexpr const char* kId = "filter.statistical_outlier";

}  // namespace

const OptionTable<StatisticalOutlierOptions>& StatisticalOutlierOptions::table() {
  using O = StatisticalOutlierOptions;
  static const auto t = OptionTable<O>()
                            .option("k", &O::k, Range::closed(1, 10000), "count",
                                    "nearest neighbours whose mean distance is tested (merged pass: 30)",
                                    "corn-tof 2.1.2, 3.1 (per view)")
                            .option("alpha", &O::alpha, Range::closed(-100, 1000), "sd",
                                    "keep mean distance <= mean + alpha sd over all points (merged pass: 0.05)",
                                    "corn-tof 2.1.2, 3.1 (per view)")
                            .flag("per_view", &O::per_view, "filter each view's cloud instead of the merged cloud",
                                  "ours: corn-tof 2.1.2 filters every view before merging");
  return t;
}

StatisticalOutlierResult statistical_outlier(std::span<const Vec3> points, int k, double alpha) {
  StatisticalOutlierOptions o;
  o.k = k, o.alpha = alpha;
  StatisticalOutlierOptions::table().check(o);
  if (points.size() < static_cast<std::size_t>(k) + 1)
    fail(fmt::format("k = {} needs at least {} points (each point's k nearest others), got {}", k, k + 1,
                     points.size()));
  check_points(points, kId);
  const std::size_t n = points.size(), want = static_cast<std::size_t>(k) + 1;
  const MortonPointIndex index(points, 16);
  StatisticalOutlierResult r;
  r.mean_distance.assign(n, 0.0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const tbb::blocked_range<std::size_t>& range) {
    std::vector<std::uint32_t> pos(want);
    std::vector<double> d2(want);
    for (std::size_t p = range.begin(); p != range.end(); ++p) {
      const std::size_t got = index.knn(index.sorted()[p], want, pos.data(), d2.data());
      // The first result is the point itself (or one coincident with it,
      // the same distance 0): PCL's "k = 0 is the query point".
      double sum = 0.0;
      for (std::size_t j = 1; j < got; ++j) sum += std::sqrt(d2[j]);
      r.mean_distance[index.order()[p]] = sum / static_cast<double>(k);
    }
  });
  double sum = 0.0;
  for (double d : r.mean_distance) sum += d;
  r.mean = sum / static_cast<double>(n);
  double sq = 0.0;
  for (double d : r.mean_distance) sq += (d - r.mean) * (d - r.mean);
  r.sd = std::sqrt(sq / static_cast<double>(n - 1));
  r.threshold = r.mean + alpha * r.sd;
  for (std::size_t i = 0; i < n; ++i) (r.mean_distance[i] <= r.threshold ? r.split.kept : r.split.removed).push_back(i);
  return r;
}

std::vector<std::size_t> statistical_outlier_keep(std::span<const Vec3> points, int k, double alpha) {
  return statistical_outlier(points, k, alpha).split.kept;
}

Stage filter_statistical_outlier_stage() {
  return make_stage<StatisticalOutlierOptions>(
      {.id = kId,
       .citation = {"corn-tof", "2.1.2, 2.1.5, 3.1 (Rusu et al. 2008); corn-kinect (statistical filtering)"},
       .summary = "statistical outlier removal (PCL's semantics): keeps mean kNN distance <= mu + alpha sd; removed "
                  "to part outliers"},
      [](Sample& sample, const StatisticalOutlierOptions& o, StageReport& report) {
        if (o.per_view) {
          if (sample.views.empty()) fail("per_view = 1 but the sample has no views");
          std::size_t kept = 0, removed = 0;
          for (std::size_t v = 0; v < sample.views.size(); ++v) {
            PointCloud& c = sample.views[v].cloud;
            c.validate(fmt::format("{} (view {})", kId, v));
            const auto r = statistical_outlier(c.points, o.k, o.alpha);
            kept += r.split.kept.size(), removed += r.split.removed.size();
            c = c.subset(r.split.kept);
          }
          report.values["kept_points"] = static_cast<double>(kept);
          report.values["removed_points"] = static_cast<double>(removed);
          report.notes.push_back(fmt::format("{}: per view (k = {}, alpha = {}): kept {} of {} points in {} views",
                                             kId, o.k, o.alpha, kept, kept + removed, sample.views.size()));
          return;
        }
        sample.cloud.validate(kId);
        const auto r = statistical_outlier(sample.cloud.points, o.k, o.alpha);
        report.values["mean_distance"] = r.mean;
        report.values["sd_distance"] = r.sd;
        report.values["threshold"] = r.threshold;
        report_split(kId, r.split, kPartOutliers, report);
        apply_split(sample, r.split, kPartOutliers);
      });
}

}  // namespace tb
