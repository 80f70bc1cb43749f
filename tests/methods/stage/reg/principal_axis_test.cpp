// reg.principal_axis (corn-kinect, Segmentation of corn point clouds: the
// centroid to the origin, the stalk along z): exact cases. An elliptic
// cylinder of points tilted by a known rotation is turned back onto z
// (its axis, its centroid, its normals, the parts beside it); the axis is
// signed to stay up; without to_origin the centroid stays; too few points
// or a single point repeated is refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/sample.hpp"
#include "methods/stage.hpp"
#include "methods/stage/reg/principal_axis.hpp"
#include "support/errors.hpp"

using namespace tb;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// An elliptic cylinder, semi-axes 12 and 8 mm, 0.6 m tall, centred at
// `centre`: its axis is the covariance's first principal component exactly
// (the ring's covariance is diagonal; 0.6² / 12 far above 0.012² / 2).
PointCloud cylinder(const Vec3& centre) {
  PointCloud c;
  for (int k = 0; k < 60; ++k)
    for (int j = 0; j < 36; ++j) {
      const double t = 2.0 * std::numbers::pi * j / 36.0, z = -0.3 + 0.6 * (k + 0.5) / 60.0;
      c.points.push_back(centre + Vec3(0.012 * std::cos(t), 0.008 * std::sin(t), z));
      c.normals.push_back(Vec3(std::cos(t) / 0.012, std::sin(t) / 0.008, 0.0).normalized());
    }
  return c;
}

StageReport run(Sample& s, Settings settings = {}) {
  StageCall call;
  call.settings = std::move(settings);
  return apply_stage(builtin_stages().get("reg.principal_axis"), s, call);
}

}  // namespace

TEST(StagePrincipalAxis, TurnsATiltedCylinderBackOntoZWithItsCentroidAtTheOrigin) {
  const Vec3 centre(0.05, -0.02, 0.6);
  const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(4.0 * kDeg, Vec3::UnitX()) *
                                Eigen::AngleAxisd(3.0 * kDeg, Vec3::UnitY())).toRotationMatrix();
  const PointCloud upright = cylinder(Vec3::Zero());
  Sample s;
  s.level = Level::Plant;
  for (std::size_t i = 0; i < upright.size(); ++i) {
    s.cloud.points.push_back(centre + tilt * upright.points[i]);
    s.cloud.normals.push_back(tilt * upright.normals[i]);
  }
  s.parts["outside_box"].points = {centre + tilt * Vec3(0, 0, 0.5)};  // a removed point moves with the cloud
  const auto r = run(s);
  // The exact tilt between the cylinder's axis and z.
  EXPECT_NEAR(r.values.at("tilt_deg"), std::acos((tilt * Vec3::UnitZ()).z()) / kDeg, 1e-9);
  EXPECT_NEAR(r.values.at("centroid_x"), centre.x(), 1e-12);
  EXPECT_NEAR(r.values.at("centroid_z"), centre.z(), 1e-12);
  EXPECT_GT(r.values.at("eigenvalue_ratio"), 100.0);
  // Every point back on the upright cylinder up to a turn about z (the
  // smallest rotation onto z is not the inverse tilt): radius in the
  // ellipse's family, heights exact, normals horizontal and unit.
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < s.cloud.size(); ++i) {
    const Vec3& p = s.cloud.points[i];
    sum += p;
    EXPECT_NEAR(p.z(), upright.points[i].z(), 1e-9) << i;
    EXPECT_NEAR(std::hypot(p.x(), p.y()), std::hypot(upright.points[i].x(), upright.points[i].y()), 1e-9) << i;
    EXPECT_NEAR(s.cloud.normals[i].z(), 0.0, 1e-9) << i;
    EXPECT_NEAR(s.cloud.normals[i].norm(), 1.0, 1e-12) << i;
  }
  EXPECT_LT((sum / static_cast<double>(s.cloud.size())).norm(), 1e-12);
  EXPECT_NEAR(s.parts.at("outside_box").points[0].z(), 0.5, 1e-9);
  EXPECT_NEAR(std::hypot(s.parts.at("outside_box").points[0].x(), s.parts.at("outside_box").points[0].y()), 0.0, 1e-9);
  EXPECT_TRUE(s.frame.up.isApprox(Vec3::UnitZ()));
}

TEST(StagePrincipalAxis, KeepsThePlantUprightAndOptionallyItsCentroid) {
  // A cylinder along z already: no turn, whichever way the eigenvector points.
  Sample s;
  s.cloud = cylinder(Vec3(0.1, 0.2, 0.3));
  const auto r = run(s, {{"to_origin", "false"}});
  EXPECT_NEAR(r.values.at("tilt_deg"), 0.0, 1e-6);
  Vec3 sum = Vec3::Zero();
  for (const auto& p : s.cloud.points) sum += p;
  EXPECT_TRUE((sum / static_cast<double>(s.cloud.size())).isApprox(Vec3(0.1, 0.2, 0.3), 1e-12));
  // A principal axis is a line: signed by up it is never more than 90 deg
  // from z, so a cloud turned by 170 deg is turned by 10 deg more, not
  // back over (the stage keeps the plant as upright as it was given).
  Sample down;
  const Eigen::Matrix3d flip(Eigen::AngleAxisd(170.0 * kDeg, Vec3::UnitX()));
  for (const auto& p : cylinder(Vec3::Zero()).points) down.cloud.points.push_back(flip * p);
  const auto d = run(down);
  EXPECT_NEAR(d.values.at("tilt_deg"), 10.0, 1e-6);
  EXPECT_NEAR(down.cloud.points.front().z(), -cylinder(Vec3::Zero()).points.front().z(), 1e-9);
}

TEST(StagePrincipalAxis, RefusesCloudsWithoutAnAxis) {
  Sample two;
  two.cloud.points = {Vec3::Zero(), Vec3::UnitZ()};
  EXPECT_EQ(test::message_of([&] { (void)run(two); }), "reg.principal_axis: need at least 3 points, got 2");
  Sample same;
  same.cloud.points.assign(5, Vec3(1, 2, 3));
  EXPECT_EQ(test::message_of([&] { (void)run(same); }), "reg.principal_axis: all 5 points coincide");
}
