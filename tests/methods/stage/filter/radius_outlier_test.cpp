// filter.radius_outlier (mvs-ornamentals II-D, eggplant-lw 2.1): constructed
// neighbour counts, against a brute-force oracle and against PCL's
// RadiusOutlierRemoval (exactly the same kept set), through the catalogue
// (parts, report values), and its errors.
#include <gtest/gtest.h>

#include <pcl/filters/radius_outlier_removal.h>

#include <algorithm>
#include <cmath>

#include "methods/stage/filter/radius_outlier.hpp"
#include "support/errors.hpp"
#include "filter_test_clouds.hpp"

using namespace tb;
using namespace tb::test;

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
            "option radius = 0 is outside its valid range (0, 10]");
  EXPECT_EQ(message_of([&] { (void)radius_outlier({}, 0.01, 5); }), "filter.radius_outlier: the cloud is empty");
}
