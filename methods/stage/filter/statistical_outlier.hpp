// filter.statistical_outlier (corn-tof 2.1.2, 2.1.5, after Rusu et al. 2008;
// corn-kinect "statistical filtering"). The semantics of PCL's
// StatisticalOutlierRemoval: d_i = mean distance from point i to its k
// nearest other points (coincident points count, at distance 0); mu, sd =
// mean and sample standard deviation (n - 1) of the d_i over all points;
// keep d_i <= mu + alpha sd. Defaults: corn-tof's per-view pass (3.1: k =
// 10, alpha = 10, "removing an average of 0.2 % of the points"); its merged
// pass (2.1.5, 3.1) uses k = 30, alpha = 0.05 ("18 % of the points"):
// pipelines set that.
//
// Ours: a k-d tree over a Morton-ordered copy (MortonPointIndex), queries in
// parallel (TBB); everything in double where PCL works in float, so a point
// whose d_i lies within float rounding (about 1e-5 relative for coordinates
// of 0.5 m and spacings of 1 mm) of the threshold can fall the other way;
// otherwise the kept set is PCL's exactly (tested). per_view = 1 filters
// every view's cloud instead (corn-tof filters each view before merging;
// the views' removed points are dropped and counted in the report: they are
// in camera frames). On simulated SR4000 scans the per-view pass removes
// 0.12 % (paper 0.2 %) and the merged pass 11 % (paper 18 %), keeping
// 93-94 % of the plant and removing 99 % of the flying pixels. Removed ->
// parts["outliers"].
//
// Throws tb::Error naming the value on options out of range, an empty cloud,
// non-finite points, or k >= n. Deterministic whatever the thread count:
// each point's result depends only on its neighbourhood, gathered in a fixed
// order. O(n log n + n k).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"
#include "methods/stage/common/filter_split.hpp"

namespace tb {

struct StatisticalOutlierOptions {
  int k = 10;             // neighbours (corn-tof 3.1, per view; merged pass 30)
  double alpha = 10;      // standard deviations above the mean (per view; merged pass 0.05)
  bool per_view = false;  // filter every view's cloud (camera frame) instead of the merged cloud
  [[nodiscard]] static const OptionTable<StatisticalOutlierOptions>& table();
};

struct StatisticalOutlierResult {
  FilterSplit split;
  std::vector<double> mean_distance;  // d_i per input point, m
  double mean = 0.0, sd = 0.0;        // mu and sd of the d_i, m
  double threshold = 0.0;             // mu + alpha sd, m
};
[[nodiscard]] StatisticalOutlierResult statistical_outlier(std::span<const Vec3> points, int k, double alpha);
// Only the kept indices, ascending.
[[nodiscard]] std::vector<std::size_t> statistical_outlier_keep(std::span<const Vec3> points, int k, double alpha);

// The catalogue entry (methods/stage/catalogue.cpp).
[[nodiscard]] Stage filter_statistical_outlier_stage();

}  // namespace tb
