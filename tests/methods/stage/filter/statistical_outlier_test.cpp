// filter.statistical_outlier (corn-tof 2.1.2, 2.1.5): against a brute-force
// oracle and against PCL's StatisticalOutlierRemoval (exactly the same kept
// set), coincident points, through the catalogue (parts, report values,
// labels travelling with their points; per view), its errors, and corn-tof's
// two statistical passes on simulated SR4000 scans (fractions removed, plant
// points kept).
#include <gtest/gtest.h>

#include <pcl/filters/statistical_outlier_removal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "methods/stage/filter/statistical_outlier.hpp"
#include "support/errors.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"
#include "filter_test_clouds.hpp"

namespace {

// Mean distance to the k nearest other points, by sorting all distances.
std::vector<double> brute_mean_distances(std::span<const tb::Vec3> pts, int k) {
  std::vector<double> out(pts.size());
  std::vector<double> d;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    d.clear();
    for (std::size_t j = 0; j < pts.size(); ++j)
      if (j != i) d.push_back((pts[j] - pts[i]).norm());
    std::partial_sort(d.begin(), d.begin() + k, d.end());
    out[i] = std::accumulate(d.begin(), d.begin() + k, 0.0) / k;
  }
  return out;
}

}  // namespace

using namespace tb;
using namespace tb::test;

TEST(StageFilters, StatisticalOutlierMatchesBruteForceOracle) {
  for (int k : {1, 10, 30}) {
    const auto pts = noisy_cloud(1500, 40, 100 + k);
    const auto r = statistical_outlier(pts, k, 1.0);
    const auto oracle = brute_mean_distances(pts, k);
    double sum = 0, sq = 0;
    for (double d : oracle) sum += d;
    const double mean = sum / static_cast<double>(oracle.size());
    for (double d : oracle) sq += (d - mean) * (d - mean);
    const double thr = mean + 1.0 * std::sqrt(sq / static_cast<double>(oracle.size() - 1));
    EXPECT_NEAR(r.threshold, thr, 1e-12);
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      EXPECT_NEAR(r.mean_distance[i], oracle[i], 1e-12);
      if (oracle[i] <= thr) kept.push_back(i);
    }
    EXPECT_EQ(r.split.kept, kept) << "k = " << k;
    // The 40 scattered points are the ones removed first.
    std::size_t outliers_removed = 0;
    for (auto i : r.split.removed) outliers_removed += i >= 1500;
    EXPECT_GE(outliers_removed, 36u) << "k = " << k;
  }
}

TEST(StageFilters, StatisticalOutlierKeepsExactlyPclsSet) {
  struct Case {
    std::size_t n, outliers;
    int k;
    double alpha;
  };
  // corn-tof's per-view (10, 10) and merged (30, 0.05) passes, and one between.
  for (const Case c : {Case{3000, 30, 10, 10.0}, Case{2000, 60, 30, 0.05}, Case{8000, 100, 5, 1.0},
                       Case{20000, 200, 10, 10.0}}) {
    const auto pts = noisy_cloud(c.n, c.outliers, c.n + c.outliers);
    const auto r = statistical_outlier(pts, c.k, c.alpha);
    std::size_t band = 0;
    for (double d : r.mean_distance) band += std::abs(d - r.threshold) <= 1e-5 * r.threshold;
    ASSERT_EQ(band, 0u) << "a point within float rounding of the threshold; pick another seed";
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
    sor.setInputCloud(to_pcl(pts));
    sor.setMeanK(c.k);
    sor.setStddevMulThresh(c.alpha);
    pcl::Indices kept;
    sor.filter(kept);
    EXPECT_EQ(r.split.kept, as_sizes(kept)) << "n = " << c.n << ", k = " << c.k << ", alpha = " << c.alpha;
    EXPECT_LT(r.split.kept.size(), pts.size());
  }
}

TEST(StageFilters, StatisticalOutlierCoincidentPointsCountAtDistanceZero) {
  // Three points stacked at the origin and one at x = 1: with k = 2 the
  // stacked ones have mean distance 0, the lone one 1.
  const std::vector<Vec3> pts{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3(1, 0, 0)};
  const auto r = statistical_outlier(pts, 2, 0.5);
  EXPECT_EQ(r.mean_distance, (std::vector<double>{0, 0, 0, 1}));
  EXPECT_DOUBLE_EQ(r.mean, 0.25);
  EXPECT_DOUBLE_EQ(r.sd, 0.5);  // sample sd (n - 1)
  EXPECT_EQ(r.split.kept, (std::vector<std::size_t>{0, 1, 2}));
}

TEST(StageFilters, StatisticalOutlierStageAndErrors) {
  Sample s;
  s.cloud = labelled(noisy_cloud(2000, 20, 9));
  const auto report = run_stage("filter.statistical_outlier", s, {{"k", "30"}, {"alpha", "0.05"}});
  EXPECT_EQ(report.values.at("kept_points") + report.values.at("removed_points"), 2020.0);
  EXPECT_EQ(s.parts.at(kPartOutliers).size(), static_cast<std::size_t>(report.values.at("removed_points")));
  for (std::size_t k = 0; k < s.cloud.size(); ++k)
    EXPECT_EQ(s.cloud.points[k], noisy_cloud(2000, 20, 9)[s.cloud.labels[k]]);
  const std::vector<Vec3> few(10, Vec3::Zero());
  EXPECT_EQ(message_of([&] { (void)statistical_outlier(few, 10, 1.0); }),
            "k = 10 needs at least 11 points (each point's k nearest others), got 10");
  EXPECT_EQ(message_of([&] { (void)statistical_outlier({}, 0, 1.0); }),
            "option k = 0 is outside its valid range [1, 10000]");
  std::vector<Vec3> bad(20, Vec3::Zero());
  bad[3].y() = std::nan("");
  EXPECT_EQ(message_of([&] { (void)statistical_outlier(bad, 3, 1.0); }),
            "filter.statistical_outlier: point 3 is not finite (0, nan, 0)");
  Sample none;
  EXPECT_EQ(message_of([&] { run_stage("filter.statistical_outlier", none, {{"per_view", "1"}}); }),
            "filter.statistical_outlier: per_view = 1 but the sample has no views");
}

TEST(StageFilters, StatisticalOutlierPerViewFiltersEachView) {
  Sample s;
  for (int v = 0; v < 3; ++v) {
    ScanView view;
    view.cloud = labelled(noisy_cloud(500, 5, 40 + v));
    s.views.push_back(view);
  }
  const auto report = run_stage("filter.statistical_outlier", s, {{"per_view", "1"}, {"alpha", "1"}});
  std::size_t kept = 0;
  for (int v = 0; v < 3; ++v) {
    const auto expected = statistical_outlier_keep(noisy_cloud(500, 5, 40 + v), 10, 1.0);
    EXPECT_EQ(origin(s.views[v].cloud), expected);
    kept += expected.size();
  }
  EXPECT_EQ(report.values.at("kept_points"), static_cast<double>(kept));
}

TEST(StageFilters, StatisticalOutlierPassesOnSyntheticCornTofScans) {
  // corn-tof 3.1 reports the per-view pass (k = 10, alpha = 10) removing
  // 0.2 % of each view and the merged pass (k = 30, alpha = 0.05) 18 % of
  // the merged cloud. On simulated SR4000 scans (72 views, flying pixels
  // labelled background) we measure the same fractions and what they take:
  // plant points (stem, leaves) kept, background points removed.
  const auto is_plant = [](int l) { return l == organ::stem || l == organ::petiole || organ::is_leaf(l); };
  for (int index : {0, 1}) {
    SampleOptions so;
    so.keep_views = true;
    const SyntheticSample s = make_sample(find_preset("corn-tof-v3"), index, 1, so);
    std::size_t view_points = 0, view_removed = 0;
    for (const auto& v : s.views) {
      const auto kept = statistical_outlier_keep(v.frame.cloud.points, 10, 10.0);
      view_points += v.frame.cloud.size();
      view_removed += v.frame.cloud.size() - kept.size();
    }
    const auto merged = statistical_outlier(s.scan.points, 30, 0.05);
    std::size_t plant = 0, plant_kept = 0, background = 0, background_removed = 0;
    std::vector<char> kept(s.scan.size(), 0);
    for (auto i : merged.split.kept) kept[i] = 1;
    for (std::size_t i = 0; i < s.scan.size(); ++i) {
      const int l = s.scan.labels[i];
      if (is_plant(l)) ++plant, plant_kept += kept[i];
      if (l == organ::background) ++background, background_removed += !kept[i];
    }
    const double per_view = double(view_removed) / double(view_points);
    const double removed = double(merged.split.removed.size()) / double(s.scan.size());
    const double recall = double(plant_kept) / double(plant);
    const double bg = background ? double(background_removed) / double(background) : 1.0;
    std::printf("[ corn-tof-v3 #%d ] per view (10, 10): %.2f %% of %zu removed (paper 0.2 %%); merged (30, 0.05): "
                "%.1f %% of %zu removed (paper 18 %%), plant points kept %.1f %%, background removed %.1f %% of %zu\n",
                index, 100 * per_view, view_points, 100 * removed, s.scan.size(), 100 * recall, 100 * bg, background);
    // Measured: 0.12-0.13 % per view, 11.2-11.4 % merged, 93-94 % of the
    // plant kept, 98.8 % of the background (flying pixels) removed.
    EXPECT_LT(per_view, 0.005);
    EXPECT_GT(removed, 0.05);
    EXPECT_LT(removed, 0.3);
    EXPECT_GT(recall, 0.88);
    EXPECT_GT(bg, 0.95);
  }
}
