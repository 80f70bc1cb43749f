// smooth.mls (methods/stage/smooth/mls.hpp): a noisy tilted plane (noise sd reduced
// at least 5-fold in the interior, no drift), a sphere and a cylinder of
// known radius (bias against the bound r^4 / (8 R^3), the largest quartic
// term a quadratic height field cannot follow in the ball), agreement with
// PCL's MovingLeastSquares on a small leaf (per-point distance quantiles)
// including points with too few neighbours (dropped by both), the same bits
// with one thread and with many, and the stage (parts, normals, labels).
#include <gtest/gtest.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/mls.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/random.hpp"
#include "core/sample.hpp"
#include "methods/stage.hpp"
#include "methods/stage/smooth/mls.hpp"
#include "support/errors.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

constexpr double kPi = std::numbers::pi;

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// A leaf-like bent sheet: z = 3 x^2 over 8 x 6 cm, 1 mm noise along z.
PointCloud bent_sheet(std::size_t n, double noise, std::uint64_t seed) {
  Rng rng(seed);
  PointCloud c;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = rng.uniform(-0.04, 0.04), y = rng.uniform(-0.03, 0.03);
    c.points.emplace_back(x, y, 0.3 + 3.0 * x * x + rng.normal(0.0, noise));
    c.labels.push_back(static_cast<int>(i % 7));
  }
  return c;
}

}  // namespace

TEST(StageMls, NoisyTiltedPlaneLosesItsNoiseWithoutDrift) {
  // 20000 points on 10 x 10 cm (about 630 in a 10 mm ball), noise sd 1 mm
  // along the plane's normal.
  const Vec3 normal = Vec3(0.3, -0.2, 1.0).normalized();
  const Vec3 e1 = normal.unitOrthogonal(), e2 = normal.cross(e1), origin(0.1, 0.2, 0.3);
  Rng rng(5);
  PointCloud c;
  const double sd = 0.001;
  std::vector<Eigen::Vector2d> uv;
  for (int i = 0; i < 20000; ++i) {
    const double u = rng.uniform(-0.05, 0.05), v = rng.uniform(-0.05, 0.05);
    uv.emplace_back(u, v);
    c.points.push_back(origin + u * e1 + v * e2 + rng.normal(0.0, sd) * normal);
  }
  const MlsResult r = mls_smooth(c);  // r = 10 mm
  ASSERT_EQ(r.cloud.size(), c.size());
  EXPECT_TRUE(r.dropped.empty());
  EXPECT_EQ(r.plane_only, 0u);
  std::vector<double> before, after;
  double drift = 0.0;
  std::vector<double> tangential;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (std::max(std::abs(uv[i].x()), std::abs(uv[i].y())) > 0.04) continue;  // a ball away from the edge
    before.push_back((c.points[i] - origin).dot(normal));
    after.push_back((r.cloud.points[i] - origin).dot(normal));
    drift += after.back();
    // SIMPLE projection moves a point along the local normal only.
    const Vec3 d = r.cloud.points[i] - c.points[i];
    tangential.push_back((d - d.dot(normal) * normal).norm());
  }
  const auto rms = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return std::sqrt(s / static_cast<double>(v.size()));
  };
  drift /= static_cast<double>(after.size());
  const double factor = rms(before) / rms(after);
  std::vector<double> angle;  // of the MLS normal from the plane's, degrees
  for (const auto& nrm : r.cloud.normals) angle.push_back(std::acos(std::min(1.0, nrm.dot(normal))) * 180.0 / kPi);
  std::printf("[ noisy plane ] noise rms %.3g mm -> %.3g mm (factor %.1f), drift %.2g um, tangential 99 %% %.2g um, "
              "normal error 99 %% %.2f deg\n",
              1e3 * rms(before), 1e3 * rms(after), factor, 1e6 * drift, 1e6 * quantile(tangential, 0.99),
              quantile(angle, 0.99));
  EXPECT_GT(factor, 5.0);
  // The mean of the input noise over 12800 points is 0.009 sd: 0.05 sd is
  // five of its standard errors.
  EXPECT_LT(std::abs(drift), 0.05 * sd);
  EXPECT_LT(quantile(tangential, 0.99), 0.05 * sd);
  // Normals: the plane's, towards +z (no input normals); the fitted slopes
  // carry the noise (1 mm over a 10 mm ball: a few degrees).
  EXPECT_LT(quantile(angle, 0.99), 10.0);
  for (const auto& nrm : r.cloud.normals) EXPECT_GT(nrm.dot(normal), 0.0);
}

TEST(StageMls, SphereAndCylinderBiasWithinTheQuarticBound) {
  // Noise-free: a quadratic height field follows a sphere of radius R over a
  // ball of radius r up to the quartic term rho^4 / (8 R^3) <= r^4 / (8 R^3).
  const double r = 0.01;
  MlsOptions o;
  o.radius = r;
  {
    const double R = 0.05;
    Rng rng(8);
    PointCloud c;
    for (int i = 0; i < 40000; ++i) {
      Vec3 d(rng.normal(), rng.normal(), rng.normal());
      c.points.push_back(Vec3(0.2, 0.1, 0.4) + R * d.normalized());
    }
    const MlsResult m = mls_smooth(c, o);
    std::vector<double> err;
    for (const auto& p : m.cloud.points) err.push_back(std::abs((p - Vec3(0.2, 0.1, 0.4)).norm() - R));
    const double bound = std::pow(r, 4) / (8 * std::pow(R, 3));
    std::printf("[ sphere R = 5 cm ] |bias| median %.3g um, max %.3g um; bound r^4/(8R^3) = %.3g um\n",
                1e6 * quantile(err, 0.5), 1e6 * quantile(err, 1.0), 1e6 * bound);
    EXPECT_LT(quantile(err, 1.0), bound);
  }
  {
    const double R = 0.03;
    Rng rng(9);
    PointCloud c;
    for (int i = 0; i < 40000; ++i) {
      const double th = rng.uniform(0, 2 * kPi), z = rng.uniform(0, 0.2);
      c.points.emplace_back(R * std::cos(th), R * std::sin(th), z);
    }
    const MlsResult m = mls_smooth(c, o);
    std::vector<double> err;
    for (const auto& p : m.cloud.points)
      if (p.z() > r && p.z() < 0.2 - r) err.push_back(std::abs(p.head<2>().norm() - R));
    const double bound = std::pow(r, 4) / (8 * std::pow(R, 3));
    std::printf("[ cylinder R = 3 cm ] |bias| median %.3g um, max %.3g um; bound r^4/(8R^3) = %.3g um\n",
                1e6 * quantile(err, 0.5), 1e6 * quantile(err, 1.0), 1e6 * bound);
    EXPECT_LT(quantile(err, 1.0), bound);
  }
}

TEST(StageMls, AgreesWithPclMovingLeastSquares) {
  // A small leaf with 1 mm noise, plus points with too few neighbours: a
  // lone point and a pair (1 and 2 in their balls: PCL drops them), a
  // triangle (3: projected onto its own plane) and a tetrahedron (4: onto
  // its PCA plane, no polynomial below 6).
  PointCloud c = bent_sheet(3000, 0.001, 3);
  const Vec3 far(0.5, 0.5, 0.5);
  c.points.push_back(far);
  c.points.push_back(far + Vec3(0.1, 0, 0));
  c.points.push_back(far + Vec3(0.1, 0.003, 0));
  for (const Vec3& d : {Vec3(0, 0, 0), Vec3(0.004, 0, 0), Vec3(0, 0.004, 0.001)}) c.points.push_back(far + Vec3(0, 0.1, 0) + d);
  for (const Vec3& d : {Vec3(0, 0, 0), Vec3(0.004, 0, 0), Vec3(0, 0.004, 0), Vec3(0.002, 0.002, 0.003)})
    c.points.push_back(far + Vec3(0.1, 0.1, 0) + d);
  c.labels.resize(c.size(), 0);
  const std::size_t n = c.size();
  MlsOptions o;
  o.radius = 0.01;
  const MlsResult ours = mls_smooth(c, o);
  EXPECT_EQ(ours.dropped, (std::vector<std::size_t>{3000, 3001, 3002}));
  EXPECT_EQ(ours.plane_only, 7u);
  // The triangle's points lie on their own plane: they do not move.
  for (std::size_t k = ours.cloud.size() - 7; k < ours.cloud.size() - 4; ++k)
    EXPECT_LT((ours.cloud.points[k] - c.points[ours.kept[k]]).norm(), 1e-15);

  pcl::PointCloud<pcl::PointXYZ>::Ptr in(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : c.points) in->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ> mls;
  mls.setInputCloud(in);
  mls.setSearchRadius(o.radius);
  mls.setPolynomialOrder(2);
  mls.setComputeNormals(false);
  pcl::PointCloud<pcl::PointXYZ> out;
  mls.process(out);
  const auto corr = mls.getCorrespondingIndices();
  ASSERT_EQ(out.size(), ours.cloud.size());
  ASSERT_EQ(corr->indices.size(), out.size());
  std::vector<double> dist;
  for (std::size_t k = 0; k < out.size(); ++k) {
    ASSERT_EQ(static_cast<std::size_t>(corr->indices[k]), ours.kept[k]);
    dist.push_back((ours.cloud.points[k] - out[k].getVector3fMap().cast<double>()).norm());
  }
  std::printf("[ vs PCL MLS, %zu points ] distance median %.3g um, 99 %% %.3g um, max %.3g um (shift mean %.3g um)\n",
              n, 1e6 * quantile(dist, 0.5), 1e6 * quantile(dist, 0.99), 1e6 * quantile(dist, 1.0),
              1e6 * ours.mean_shift);
  // PCL stores float points (0.3 m: 3e-8 m steps); the fit's conditioning
  // amplifies that a little.
  EXPECT_LT(quantile(dist, 0.5), 1e-7);
  EXPECT_LT(quantile(dist, 0.99), 5e-7);
  EXPECT_LT(quantile(dist, 1.0), 2e-6);
}

TEST(StageMls, SameBitsWithOneThreadAndMany) {
  const PointCloud c = bent_sheet(6000, 0.001, 4);
  const MlsResult many = mls_smooth(c);
  MlsResult one;
  {
    tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = mls_smooth(c);
  }
  ASSERT_EQ(one.cloud.size(), many.cloud.size());
  for (std::size_t k = 0; k < one.cloud.size(); ++k) {
    ASSERT_EQ(one.cloud.points[k], many.cloud.points[k]) << k;
    ASSERT_EQ(one.cloud.normals[k], many.cloud.normals[k]) << k;
  }
}

TEST(StageMls, StageKeepsLabelsSetsNormalsAndReportsDropped) {
  Sample s;
  s.cloud = bent_sheet(2000, 0.0005, 6);
  s.cloud.points.emplace_back(1, 1, 1);  // alone
  s.cloud.labels.push_back(42);
  StageCall call;
  call.settings = {{"radius", "0.008"}};
  const auto report = apply_stage(builtin_stages().get("smooth.mls"), s, call);
  EXPECT_EQ(s.cloud.size(), 2000u);
  ASSERT_EQ(s.parts.at(kPartMlsDropped).size(), 1u);
  EXPECT_EQ(s.parts.at(kPartMlsDropped).labels[0], 42);
  EXPECT_EQ(report.values.at("removed_points"), 1.0);
  ASSERT_EQ(s.cloud.normals.size(), s.cloud.size());
  for (std::size_t k = 0; k < s.cloud.size(); ++k) {
    EXPECT_EQ(s.cloud.labels[k], static_cast<int>(k % 7));
    EXPECT_GT(s.cloud.normals[k].z(), 0.0);  // no input normals: towards +z
  }
  EXPECT_GT(report.values.at("mean_shift"), 0.0);
  EXPECT_LT(report.values.at("max_shift"), 0.003);
  EXPECT_EQ(message_of([&] { (void)mls_smooth(s.cloud, {0.0}); }), "option radius = 0 is outside its valid range (0, 1]");
  EXPECT_EQ(message_of([&] { (void)mls_smooth(PointCloud{}); }), "smooth.mls: the cloud is empty");
}
