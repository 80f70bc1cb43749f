// filter.voxel (corn-kinect 2.(2)): constructed voxels (centroids, colours,
// normals, labels), through the catalogue, its errors, against PCL's
// VoxelGrid (same count, order and centroids), and against an obvious
// std::map oracle to the last bit.
#include <gtest/gtest.h>

#include <pcl/filters/voxel_grid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "core/random.hpp"
#include "methods/stage/filter/voxel.hpp"
#include "support/errors.hpp"
#include "filter_test_clouds.hpp"

using namespace tb;
using namespace tb::test;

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
  EXPECT_EQ(message_of([&] { (void)voxel_filter(c, 0.0); }), "option spacing = 0 is outside its valid range [1e-06, 100]");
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

TEST(StageFilters, VoxelEqualsAnObviousOracleToTheLastBit) {
  // The oracle: a std::map from (z, y, x) voxel indices, PCL's order, to the
  // voxel's points in index order; centroids and attributes summed in that
  // order, as the filter promises. Spacings from one voxel per point (the
  // filter's table grows many times) to a few voxels; colours, normals and
  // labels drawn at random (labels from 4 values: ties and majorities).
  for (const double spacing : {1e-5, 0.0004, 0.0078, 0.05}) {
    Rng rng(5);
    PointCloud c;
    c.points = noisy_cloud(20000, 500, 9);
    for (std::size_t i = 0; i < c.size(); ++i) {
      c.colors.push_back({static_cast<std::uint8_t>(rng.below(256)), static_cast<std::uint8_t>(rng.below(256)),
                          static_cast<std::uint8_t>(rng.below(256))});
      c.normals.push_back(Vec3(rng.normal(0, 1), rng.normal(0, 1), rng.normal(0, 1)).normalized());
      c.labels.push_back(static_cast<int>(rng.below(4)));
    }
    std::map<std::array<std::int64_t, 3>, std::vector<std::size_t>> voxels;
    for (std::size_t i = 0; i < c.size(); ++i) {
      std::array<std::int64_t, 3> key{};
      for (int a = 0; a < 3; ++a) key[2 - a] = static_cast<std::int64_t>(std::floor(c.points[i][a] * (1.0 / spacing)));
      voxels[key].push_back(i);
    }
    const VoxelResult r = voxel_filter(c, spacing);
    ASSERT_EQ(r.cloud.size(), voxels.size()) << "spacing " << spacing;
    std::size_t v = 0, wrong = 0;
    for (const auto& [key, members] : voxels) {
      Vec3 sum = Vec3::Zero(), normal = Vec3::Zero();
      std::array<double, 3> colour{0, 0, 0};
      std::map<int, std::size_t> votes;
      for (const std::size_t i : members) {
        sum += c.points[i], normal += c.normals[i];
        colour[0] += c.colors[i].r, colour[1] += c.colors[i].g, colour[2] += c.colors[i].b;
        ++votes[c.labels[i]];
        wrong += r.voxel_of[i] != v;
      }
      const double w = 1.0 / static_cast<double>(members.size());
      const auto q = [&](double s) { return static_cast<std::uint8_t>(std::lround(s * w)); };
      const Vec3 n = normal.norm() > 1e-12 ? Vec3(normal / normal.norm()) : c.normals[members[0]];
      const auto label = std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) {
                           return a.second < b.second;  // the first maximum: the smaller label
                         })->first;
      wrong += r.counts[v] != members.size();
      wrong += r.cloud.points[v] != Vec3(sum * w);  // exact: the same sums in the same order
      wrong += r.cloud.normals[v] != n;
      wrong += !(r.cloud.colors[v] == Rgb{q(colour[0]), q(colour[1]), q(colour[2])});
      wrong += r.cloud.labels[v] != label;
      ++v;
    }
    EXPECT_EQ(wrong, 0u) << "spacing " << spacing << ", " << voxels.size() << " voxels";
  }
}
