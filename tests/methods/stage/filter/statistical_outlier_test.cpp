// The cleanup stages (methods/stage/filter/voxel.hpp): filter.box on points at and
// beside its closed bounds; filter.colour on constructed colours (shaded leaf
// greens kept, near white and near black removed); filter.statistical_outlier
// and filter.radius_outlier against a brute-force oracle and against PCL's
// StatisticalOutlierRemoval / RadiusOutlierRemoval (exactly the same kept
// set); filter.voxel on constructed voxels (centroids, colours, normals,
// labels) and against PCL's VoxelGrid (same count, order and centroids);
// each stage through the registry (parts, report values, labels travelling
// with their points) and its errors; corn-tof's two statistical passes on
// simulated SR4000 scans (fractions removed, plant points kept).
//
// PCL works in float. The clouds compared with PCL have float-exact
// coordinates, and each comparison first asserts that no point's decision
// value lies within float rounding of its threshold, so that an exact
// comparison is meaningful (a point in that band may fall either way).
#include <gtest/gtest.h>

#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/random.hpp"
#include "core/sample.hpp"
#include "methods/stage.hpp"
#include "methods/stage/filter/voxel.hpp"
#include "support/errors.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

// Points in a 0.1 m box at float-exact coordinates, with `outliers` extra
// points scattered in a box 5 times larger.
std::vector<Vec3> noisy_cloud(std::size_t n, std::size_t outliers, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec3> pts;
  const auto f = [](double v) { return static_cast<double>(static_cast<float>(v)); };
  // A bent sheet with 1 mm noise: a leaf-like surface.
  for (std::size_t i = 0; i < n; ++i) {
    const double x = rng.uniform(-0.05, 0.05), y = rng.uniform(-0.05, 0.05);
    const double z = 4.0 * x * x + rng.normal(0.0, 0.001);
    pts.emplace_back(f(x + 0.3), f(y - 0.2), f(z + 0.4));
  }
  for (std::size_t i = 0; i < outliers; ++i)
    pts.emplace_back(f(rng.uniform(0.05, 0.55)), f(rng.uniform(-0.45, 0.05)), f(rng.uniform(0.15, 0.65)));
  return pts;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(std::span<const Vec3> pts) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : pts) c->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  return c;
}

std::vector<std::size_t> as_sizes(const pcl::Indices& idx) { return {idx.begin(), idx.end()}; }

// Mean distance to the k nearest other points, by sorting all distances.
std::vector<double> brute_mean_distances(std::span<const Vec3> pts, int k) {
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

PointCloud labelled(std::vector<Vec3> pts) {
  PointCloud c;
  c.points = std::move(pts);
  for (std::size_t i = 0; i < c.size(); ++i) {
    c.labels.push_back(static_cast<int>(i));
    c.colors.push_back({static_cast<std::uint8_t>(i % 200 + 30), 100, 50});
  }
  return c;
}

// Labels of a cloud built by `labelled`: the input indices the points came from.
std::vector<std::size_t> origin(const PointCloud& c) { return {c.labels.begin(), c.labels.end()}; }

StageReport run_stage(const std::string& id, Sample& s, Settings settings = {}) {
  StageCall call;
  call.settings = std::move(settings);
  return apply_stage(builtin_stages().get(id), s, call);
}

}  // namespace

// --- registry ---

TEST(StageFilters, EveryStageIsRegisteredWithCitationAndOptions) {
  for (const char* id : {"filter.box", "filter.colour", "filter.statistical_outlier", "filter.radius_outlier",
                         "filter.voxel", "smooth.mls", "filter.mie"}) {
    const Stage* s = builtin_stages().find(id);
    ASSERT_NE(s, nullptr) << id;
    EXPECT_FALSE(s->citation.section.empty()) << id;
    EXPECT_FALSE(s->options.empty()) << id;
    for (const auto& o : s->options) {
      EXPECT_TRUE(o.range.contains(o.default_value)) << id << "." << o.key;
      EXPECT_FALSE(o.source.empty()) << id << "." << o.key;
    }
  }
  const auto& sor = builtin_stages().get("filter.statistical_outlier").options;
  EXPECT_EQ(sor.at(0).key, "k");
  EXPECT_EQ(sor.at(0).default_value, 10.0);  // corn-tof 3.1, per view
  EXPECT_EQ(sor.at(1).default_value, 10.0);
  EXPECT_DOUBLE_EQ(builtin_stages().get("filter.voxel").options.at(0).default_value, 0.0078);
}

// --- filter.box ---

TEST(StageFilters, BoxKeepsClosedBoundsAndPutsTheRestInItsPart) {
  std::vector<Vec3> pts;
  // On the faces (kept), just outside each face (removed), inside (kept).
  for (double x : {-0.25, -0.2500001, 0.0, 0.25, 0.2500001})
    for (double z : {0.0, -1e-9, 0.5, 0.5000001}) pts.emplace_back(x, 0.1, z);
  Sample s;
  s.cloud = labelled(pts);
  const auto report = run_stage("filter.box", s,
                                {{"x_min", "-0.25"}, {"x_max", "0.25"}, {"y_min", "-0.25"}, {"y_max", "0.25"},
                                 {"z_min", "0"}, {"z_max", "0.5"}});
  // Kept: x in {-0.25, 0, 0.25} x z in {0, 0.5}.
  EXPECT_EQ(origin(s.cloud), (std::vector<std::size_t>{0, 2, 8, 10, 12, 14}));
  EXPECT_EQ(s.parts.at(kPartOutsideBox).size(), 14u);
  EXPECT_EQ(report.values.at("kept_points"), 6.0);
  EXPECT_EQ(report.values.at("removed_points"), 14.0);
  for (std::size_t k = 0; k < s.cloud.size(); ++k) EXPECT_EQ(s.cloud.points[k], pts[s.cloud.labels[k]]);
  // Colours travel too.
  EXPECT_EQ(s.cloud.colors[2].r, static_cast<std::uint8_t>(8 % 200 + 30));
}

TEST(StageFilters, BoxDefaultKeepsEverythingAndRefusesAnEmptyBox) {
  Sample s;
  s.cloud = labelled(noisy_cloud(100, 10, 3));
  run_stage("filter.box", s);
  EXPECT_EQ(s.cloud.size(), 110u);
  EXPECT_TRUE(s.parts.at(kPartOutsideBox).empty());
  BoxFilterOptions o;
  o.z_min = 0.5, o.z_max = 0.4;
  EXPECT_EQ(message_of([&] { (void)box_filter(s.cloud.points, o); }),
            "filter.box: empty box: x in [-inf, inf], y in [-inf, inf], z in [0.5, 0.4] m");
}

// --- filter.colour ---

TEST(StageFilters, ColourRemovesNearWhiteAndNearBlackOnly) {
  const Rgb leaf{70, 140, 50};
  PointCloud c;
  std::vector<bool> expect_removed;
  const auto add = [&](Rgb col, bool removed) {
    c.points.emplace_back(0.001 * static_cast<double>(c.size()), 0, 0);
    c.colors.push_back(col);
    expect_removed.push_back(removed);
  };
  // The leaf from a quarter to 2.4 times its brightness stays.
  for (double f : {0.25, 0.5, 1.0, 1.5, 2.4}) {
    const auto q = [&](int v) { return static_cast<std::uint8_t>(std::min(255L, std::lround(v * f))); };
    add({q(leaf.r), q(leaf.g), q(leaf.b)}, false);
  }
  add({40, 40, 42}, false);     // synthetic pot, dark grey
  add({95, 70, 45}, false);     // soil
  add({128, 128, 128}, false);  // turntable grey
  add({255, 255, 255}, true);   // white backdrop
  add({220, 220, 220}, true);   // at white_min
  add({219, 255, 255}, false);  // one channel below
  add({250, 240, 120}, false);  // bright yellow: not grey
  add({0, 0, 0}, true);         // black
  add({30, 30, 30}, true);      // at black_max
  add({31, 10, 10}, false);     // one channel above
  const FilterSplit s = colour_filter(c);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const bool removed = std::find(s.removed.begin(), s.removed.end(), i) != s.removed.end();
    EXPECT_EQ(removed, expect_removed[i]) << "colour " << i;
  }
  Sample sample;
  sample.cloud = c;
  const auto report = run_stage("filter.colour", sample);
  EXPECT_EQ(report.values.at("white_points"), 2.0);
  EXPECT_EQ(report.values.at("black_points"), 2.0);
  EXPECT_EQ(sample.parts.at(kPartColourRemoved).size(), 4u);
  // Thresholds off: nothing goes.
  EXPECT_TRUE(colour_filter(c, {256, -1}).removed.empty());
}

TEST(StageFilters, ColourNeedsColours) {
  PointCloud c;
  c.points = {Vec3::Zero(), Vec3::UnitX()};
  EXPECT_EQ(message_of([&] { (void)colour_filter(c); }),
            "filter.colour: the cloud has no colours (2 points); near white / near black needs RGB");
  EXPECT_EQ(message_of([&] { (void)colour_filter(c, {300, 30}); }),
            "filter.colour: white_min must lie in [0, 256], got 300");
}

// --- filter.statistical_outlier ---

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
            "filter.statistical_outlier: k = 10 needs at least 11 points (each point's k nearest others), got 10");
  EXPECT_EQ(message_of([&] { (void)statistical_outlier({}, 0, 1.0); }),
            "filter.statistical_outlier: k must lie in [1, 10000], got 0");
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

// --- filter.radius_outlier ---

TEST(StageFilters, RadiusOutlierConstructedCounts) {
  // A grid of 5 x 5 points at h = 1/1024 m (exact in binary, so distances
  // of exactly h compare exactly), a pair 0.5 mm apart 2 cm away, a lone
  // point: with radius h (closed) an interior grid point has 4 neighbours,
  // an edge point 3, a corner 2; the pair 1 each, the lone point 0.
  const double h = 1.0 / 1024.0;
  std::vector<Vec3> pts;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) pts.emplace_back(h * i, h * j, 0);
  pts.emplace_back(0.02, 0, 0);
  pts.emplace_back(0.0205, 0, 0);
  pts.emplace_back(0.05, 0.05, 0);
  const auto count_kept = [&](int m) { return radius_outlier_keep(pts, h, m).size(); };
  EXPECT_EQ(count_kept(0), 28u);
  EXPECT_EQ(count_kept(1), 27u);
  EXPECT_EQ(count_kept(2), 25u);
  EXPECT_EQ(count_kept(3), 21u);  // corners go
  EXPECT_EQ(count_kept(4), 9u);   // interior only
  EXPECT_EQ(count_kept(5), 0u);
}

TEST(StageFilters, RadiusOutlierMatchesBruteForceAndPcl) {
  const auto pts = noisy_cloud(4000, 80, 777);
  for (const auto& [radius, m] : {std::pair{0.0031, 5}, std::pair{0.0017, 2}, std::pair{0.006, 20}}) {
    const double r2 = radius * radius;
    std::vector<std::size_t> kept;
    std::vector<char> in_band(pts.size(), 0);
    std::vector<double> d2;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      d2.clear();
      for (std::size_t j = 0; j < pts.size(); ++j)
        if (j != i) d2.push_back((pts[j] - pts[i]).squaredNorm());
      // The decisive value: the m-th smallest distance to another point.
      std::nth_element(d2.begin(), d2.begin() + (m - 1), d2.end());
      const double decisive = d2[static_cast<std::size_t>(m - 1)];
      in_band[i] = std::abs(decisive - r2) <= 1e-5 * r2;
      if (decisive <= r2) kept.push_back(i);
    }
    EXPECT_EQ(radius_outlier_keep(pts, radius, m), kept);
    pcl::RadiusOutlierRemoval<pcl::PointXYZ> ror;
    ror.setInputCloud(to_pcl(pts));
    ror.setRadiusSearch(radius);
    ror.setMinNeighborsInRadius(m);
    pcl::Indices pcl_kept;
    ror.filter(pcl_kept);
    // Exactly PCL's set, but for points whose decisive distance lies within
    // float rounding of the radius (PCL's float distances may put them on
    // either side): at most one per case here.
    std::vector<char> ours_keep(pts.size(), 0), pcl_keep(pts.size(), 0);
    for (auto i : kept) ours_keep[i] = 1;
    for (auto i : pcl_kept) pcl_keep[static_cast<std::size_t>(i)] = 1;
    std::size_t band = 0, differ = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      band += in_band[i];
      differ += !in_band[i] && ours_keep[i] != pcl_keep[i];
    }
    EXPECT_EQ(differ, 0u) << "radius " << radius << ", min " << m;
    EXPECT_LE(band, 1u) << "radius " << radius << ", min " << m;
    EXPECT_LT(kept.size(), pts.size());
  }
}

TEST(StageFilters, RadiusOutlierStageAndErrors) {
  Sample s;
  s.cloud = labelled(noisy_cloud(3000, 50, 5));
  const auto report = run_stage("filter.radius_outlier", s);
  EXPECT_EQ(report.values.at("kept_points") + report.values.at("removed_points"), 3050.0);
  EXPECT_EQ(s.parts.at(kPartOutliers).size(), static_cast<std::size_t>(report.values.at("removed_points")));
  // The sheet (3000 points on 0.01 m^2: ~24 per 5 mm disk) stays but for
  // a few of its corner and sparse points; nearly
  // every scattered point goes.
  std::size_t sheet_removed = 0, scattered_removed = 0;
  for (int l : s.parts.at(kPartOutliers).labels) (l < 3000 ? sheet_removed : scattered_removed)++;
  EXPECT_LE(sheet_removed, 10u);  // corners and sparse spots of a random sheet
  EXPECT_GE(scattered_removed, 48u);
  EXPECT_EQ(message_of([&] { (void)radius_outlier(s.cloud.points, 0.0, 5); }),
            "filter.radius_outlier: radius must lie in (0, 10] m, got 0");
  EXPECT_EQ(message_of([&] { (void)radius_outlier({}, 0.01, 5); }), "filter.radius_outlier: the cloud is empty");
}

// --- filter.voxel ---

TEST(StageFilters, VoxelConstructedCentroidsAndAttributes) {
  // Spacing 0.5: voxel (0,0,0) holds three points, (1,0,0) two, (-1,0,0) one
  // (floor, anchored at the origin), (0,1,0) one.
  PointCloud c;
  const auto add = [&](Vec3 p, Rgb col, Vec3 n, int label) {
    c.points.push_back(p), c.colors.push_back(col), c.normals.push_back(n.normalized()), c.labels.push_back(label);
  };
  add({0.1, 0.1, 0.1}, {10, 20, 30}, {0, 0, 1}, 7);
  add({0.6, 0.1, 0.1}, {100, 0, 0}, {0, 0, 1}, 5);
  add({0.2, 0.3, 0.1}, {20, 20, 31}, {1, 0, 1}, 3);
  add({-0.1, 0.1, 0.1}, {1, 2, 3}, {0, 1, 0}, 9);
  add({0.7, 0.2, 0.3}, {101, 0, 0}, {0, 0, -1}, 6);  // normals of voxel (1,0,0) cancel
  add({0.45, 0.4, 0.2}, {30, 20, 30}, {0, 1, 1}, 3);
  add({0.1, 0.6, 0.1}, {0, 0, 0}, {0, 0, 1}, 1);
  const VoxelResult r = voxel_filter(c, 0.5);
  ASSERT_EQ(r.cloud.size(), 4u);
  // PCL's order: z, then y, then x: (-1,0,0), (0,0,0), (1,0,0), (0,1,0).
  EXPECT_EQ(r.counts, (std::vector<std::size_t>{1, 3, 2, 1}));
  EXPECT_EQ(r.voxel_of, (std::vector<std::size_t>{1, 2, 1, 0, 2, 1, 3}));
  EXPECT_TRUE(r.cloud.points[1].isApprox(Vec3(0.75 / 3, 0.8 / 3, 0.4 / 3), 1e-12));
  EXPECT_TRUE(r.cloud.points[2].isApprox(Vec3(0.65, 0.15, 0.2), 1e-12));
  EXPECT_EQ(r.cloud.colors[1], (Rgb{20, 20, 30}));  // (60, 60, 91) / 3 rounded
  EXPECT_EQ(r.cloud.colors[2], (Rgb{101, 0, 0}));   // 100.5 rounds away from zero
  const Vec3 mean_normal = Vec3(0, 0, 1) + Vec3(1, 0, 1).normalized() + Vec3(0, 1, 1).normalized();
  EXPECT_TRUE(r.cloud.normals[1].isApprox(mean_normal.normalized(), 1e-12));
  EXPECT_EQ(r.cloud.normals[2], Vec3(0, 0, 1));  // zero mean: the voxel's first point's normal
  EXPECT_EQ(r.cloud.labels[1], 3);               // 3 twice, 7 once
  EXPECT_EQ(r.cloud.labels[2], 5);               // 5 and 6 tie: the smaller
  EXPECT_EQ(r.cloud.labels[0], 9);
  Sample s;
  s.cloud = c;
  const auto report = run_stage("filter.voxel", s, {{"spacing", "0.5"}});
  EXPECT_EQ(s.cloud.size(), 4u);
  EXPECT_EQ(report.values.at("removed_points"), 3.0);
  EXPECT_EQ(message_of([&] { (void)voxel_filter(c, 0.0); }), "filter.voxel: spacing must lie in [1e-6, 100] m, got 0");
  EXPECT_EQ(message_of([&] { (void)voxel_filter(PointCloud{}, 0.1); }), "filter.voxel: the cloud is empty");
}

TEST(StageFilters, VoxelMatchesPclVoxelGrid) {
  // Spacing 1/128 m (corn-kinect's 0.0078 rounded to a power of two, so that
  // PCL's float voxel index is exact) on float-exact points; and corn-kinect's
  // 0.0078 itself on points kept 0.1 voxel away from every voxel face.
  for (const bool exact_spacing : {true, false}) {
    const double spacing = exact_spacing ? 1.0 / 128.0 : 0.0078;
    std::vector<Vec3> pts = noisy_cloud(30000, 300, 21);
    if (!exact_spacing)
      for (auto& p : pts)
        for (int a = 0; a < 3; ++a) {
          const double c = std::floor(p[a] / spacing), f = p[a] / spacing - c;
          p[a] = static_cast<float>((c + 0.1 + 0.8 * f) * spacing);
        }
    PointCloud cloud;
    cloud.points = pts;
    const VoxelResult r = voxel_filter(cloud, spacing);
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(to_pcl(pts));
    grid.setLeafSize(float(spacing), float(spacing), float(spacing));
    pcl::PointCloud<pcl::PointXYZ> out;
    grid.filter(out);
    ASSERT_EQ(r.cloud.size(), out.size()) << "spacing " << spacing;
    double worst = 0.0;
    for (std::size_t v = 0; v < out.size(); ++v)
      worst = std::max(worst, (r.cloud.points[v] - out[v].getVector3fMap().cast<double>()).norm());
    EXPECT_LT(worst, 1e-6) << "spacing " << spacing;  // PCL sums in float
    EXPECT_LT(r.cloud.size(), pts.size() / 4);
  }
}

// --- synthetic sweep: corn-tof's two statistical passes on a simulated scan ---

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
