// seg.overlap_curvature (mvs-ornamentals II-F, III-C): the curvature of
// constructed neighbourhoods (a plane, an isotropic blob, a fold, a leaf
// resting on another and two crossing leaves, against their exact
// curvature), and its errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

#include "core/random.hpp"
#include "methods/stage/seg/overlap_curvature.hpp"
#include "support/errors.hpp"
#include "constructed_leaves.hpp"

using namespace tb;
using tb::test::message_of;
using tb::test::rectangle;

namespace {

constexpr double kPi = std::numbers::pi;

// Grid points of the square |x|, |y| <= 0.012 (step 0.5 mm) in the plane
// z = 0 (x >= 0 only when `half`), plus the vertical half-plane x = 0,
// z > 0 (and, with `cross`, z < 0): a fold (L), a leaf resting on
// another (T) or two crossing leaves (X), the origin on the contact line.
PointCloud junction(bool half, bool cross) {
  PointCloud c;
  const double h = 0.0005;
  for (int i = -24; i <= 24; ++i)
    for (int j = -24; j <= 24; ++j) {
      if (!(half && i < 0)) c.points.emplace_back(i * h, j * h, 0.0);
      if (i != 0 && (i > 0 || cross)) c.points.emplace_back(0.0, j * h, i * h);
    }
  return c;
}

std::size_t origin_index(const PointCloud& c) {
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c.points[i].isZero()) return i;
  return c.size();
}

}  // namespace

TEST(StageOverlapCurvature, PlaneBlobAndJunctionsAnalytic) {
  Rng rng(2);
  PointCloud plane;
  rectangle(plane, rng, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.05, 0.05, 0.001, 0.0, 1);
  const auto flat = point_curvature(plane.points, 20, false, "test");
  for (float s : flat) EXPECT_LT(s, 1e-9f);  // exactly planar neighbourhoods
  EXPECT_TRUE(remove_overlap_curvature(plane.points).overlap.empty());

  // An isotropic blob: s near its maximum 1/3, never above.
  PointCloud blob;
  for (int i = 0; i < 4000; ++i) blob.points.emplace_back(rng.normal(), rng.normal(), rng.normal());
  const auto round = point_curvature(blob.points, 20, false, "test");
  std::vector<float> sorted = round;
  std::nth_element(sorted.begin(), sorted.begin() + 2000, sorted.end());
  EXPECT_GT(sorted[2000], 0.15f);
  for (float s : round) EXPECT_LE(s, 1.0f / 3.0f + 1e-6f);
  const auto normalised = point_curvature(blob.points, 20, true, "test");
  for (std::size_t i = 0; i < round.size(); ++i) EXPECT_FLOAT_EQ(normalised[i], 3 * round[i]);

  // On the contact line a ball neighbourhood cuts discs and half-discs of
  // radius rho out of the planes; with E[x] = 4 rho / (3 pi) and E[x^2] =
  // rho^2 / 4 over a half-disc the covariance gives s exactly:
  //   L (two half-discs at 90 deg):       1/4, 1/8, 1/8 - (4/3pi)^2 / 2   s = 0.0852
  //   T (disc + half-disc, weights 2:1):  1/4, 1/6, 1/12 - (4/9pi)^2      s = 0.1319
  //   X (two discs):                      1/4, 1/8, 1/8                   s = 1/4
  // Normalised (x 3): 0.256, 0.396, 0.75 -- III-C's overlap points "lie in
  // [0.4, 0.6]", and its 0.3 keeps a fold and removes a leaf resting on or
  // crossing another.
  const double m = 4.0 / (3.0 * kPi);
  const double vx = 0.125 - 0.25 * m * m, cxz = -0.25 * m * m;  // L: var x = var z, cov(x, z)
  const double s_l = (vx + cxz) / (0.25 + 2 * vx);
  const double vz = 1.0 / 12.0 - m * m / 9.0;
  const double s_t = vz / (0.25 + 1.0 / 6.0 + vz);
  EXPECT_NEAR(s_l, 0.0852, 1e-4);
  EXPECT_NEAR(s_t, 0.1319, 1e-4);
  const int k = 700;  // a ball of ~6 mm over 0.5 mm steps: discs to ~1 %
  for (const auto& [half, cross, expected] :
       {std::tuple{true, false, s_l}, std::tuple{false, false, s_t}, std::tuple{false, true, 0.25}}) {
    const PointCloud c = junction(half, cross);
    const std::size_t o = origin_index(c);
    ASSERT_LT(o, c.size());
    const auto s = point_curvature(c.points, k, false, "test");
    EXPECT_NEAR(s[o], expected, 0.01) << half << cross;
    const OverlapCurvatureResult r = remove_overlap_curvature(c.points);
    const bool removed = std::binary_search(r.overlap.begin(), r.overlap.end(), o);
    EXPECT_EQ(removed, !half) << half << cross;  // the fold stays, T and X go
    // Far from the line every neighbourhood is planar: kept.
    for (auto i : r.overlap) EXPECT_LT(std::min(std::abs(c.points[i].x()), std::abs(c.points[i].z())), 0.003) << i;
  }
}

TEST(StageOverlapCurvature, ErrorsNameTheStageAndTheValue) {
  std::vector<Vec3> few(10, Vec3::Zero());
  for (int i = 0; i < 10; ++i) few[i] = Vec3(i, i * i, 0);
  EXPECT_EQ(message_of([&] { (void)remove_overlap_curvature(few); }),
            "seg.overlap_curvature: k = 20 neighbours need at least 20 points, got 10");
  OverlapCurvatureOptions o;
  o.threshold = 1.5;
  EXPECT_EQ(message_of([&] { (void)remove_overlap_curvature(few, o); }),
            "option threshold = 1.5 is outside its valid range (0, 1]");
  o = {};
  o.neighbours = 2;
  EXPECT_EQ(message_of([&] { (void)remove_overlap_curvature(few, o); }),
            "option neighbours = 2 is outside its valid range [3, 1000]");
}
