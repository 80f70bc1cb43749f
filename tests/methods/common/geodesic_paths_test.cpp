// The shared path code of the geodesic methods
// (methods/common/geodesic_paths.hpp): the moving average over a path and
// the projection of a cloud onto local planes, the two smoothings of
// lw.geodesic_dijkstra_smoothed.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/random.hpp"
#include "methods/common/geodesic_paths.hpp"
#include "support/ring_leaves.hpp"

using namespace tb;
using tb::test::tilt;

TEST(GeodesicSmoothed, MovingAverageKeepsEndsAndLinesAndFlattensZigzags) {
  std::vector<Vec3> line, zigzag;
  for (int i = 0; i <= 40; ++i) {
    line.push_back(Vec3(0.001 * i, 0.0005 * i, -0.002 * i));
    zigzag.push_back(Vec3(0.001 * i, 0, i % 2 ? 0.0005 : 0.0));
  }
  const auto l = moving_average(line, 4);
  for (std::size_t i = 0; i < line.size(); ++i) EXPECT_NEAR((l[i] - line[i]).norm(), 0.0, 1e-15);
  const auto z = moving_average(zigzag, 4);
  EXPECT_EQ(z.front(), zigzag.front());
  EXPECT_EQ(z.back(), zigzag.back());
  const auto length = [](const std::vector<Vec3>& p) {
    double s = 0;
    for (std::size_t i = 1; i < p.size(); ++i) s += (p[i] - p[i - 1]).norm();
    return s;
  };
  EXPECT_GT(length(zigzag), 0.040 * 1.1);
  EXPECT_LT(length(z), 0.040 * 1.01);
  EXPECT_EQ(moving_average(zigzag, 0), zigzag);
  EXPECT_TRUE(moving_average(std::vector<Vec3>{}, 3).empty());
  EXPECT_EQ(moving_average(std::vector<Vec3>(2, Vec3::Ones()), 3).size(), 2u);
}

TEST(GeodesicSmoothed, LocalPlaneProjectionRemovesNormalNoiseOnly) {
  Rng rng(5);
  std::vector<Vec3> plane, noisy;
  const Eigen::Matrix3d rot = tilt(50, 10);
  const double sd = 0.0005;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 p(rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), 0);  // 2 points/mm²
    plane.push_back(rot * p);
    noisy.push_back(rot * (p + Vec3(0, 0, rng.normal(0, sd))));
  }
  const Vec3 n = rot * Vec3::UnitZ();
  const auto rms_height = [&](const std::vector<Vec3>& pts) {
    double s = 0;
    for (const auto& p : pts) s += std::pow(p.dot(n), 2);
    return std::sqrt(s / pts.size());
  };
  const auto table = nearest_neighbours(noisy, 24, "test");
  const auto smoothed = project_onto_local_planes(noisy, table, 24);
  EXPECT_NEAR(rms_height(noisy), sd, 0.05 * sd);
  EXPECT_LT(rms_height(smoothed), 0.3 * sd);
  // Points move along their fitted normal, which the noise tilts (by ~0.1
  // rad here): in the plane by a fraction of the noise, 0.15 sd rms here.
  // (At noise near the neighbourhood's size that tilt shrinks the leaf:
  // GeodesicZigzag's cloud-only column at 2-3 mm.)
  double lateral = 0;
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    const Vec3 d = smoothed[i] - noisy[i];
    lateral += (d - d.dot(n) * n).squaredNorm();
  }
  EXPECT_LT(std::sqrt(lateral / noisy.size()), 0.25 * sd);
  // A plane stays where it is.
  const auto flat = project_onto_local_planes(plane, nearest_neighbours(plane, 24, "test"), 24, 3);
  for (std::size_t i = 0; i < plane.size(); ++i) ASSERT_NEAR((flat[i] - plane[i]).norm(), 0.0, 1e-10);
  // Collinear neighbourhoods span no plane: left alone.
  std::vector<Vec3> line;
  for (int i = 0; i < 30; ++i) line.push_back(Vec3(0.001 * i, 0, 0));
  const auto l = project_onto_local_planes(line, nearest_neighbours(line, 5, "test"), 5);
  EXPECT_EQ(l, line);
}
