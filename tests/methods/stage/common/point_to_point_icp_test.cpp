// Point-to-point ICP (methods/stage/common/point_to_point_icp.hpp, shared
// by reg.icp and reg.turntable_axis): a known motion of random samples of
// the boxes' surfaces recovered and our ICP against PCL's
// IterativeClosestPoint on it and on a real view pair; a target's groups
// excluded from the search.
#include <gtest/gtest.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include <cmath>

#include "core/random.hpp"
#include "methods/stage/common/point_to_point_icp.hpp"
#include "../reg/turntable_scans.hpp"

using namespace tb;
using namespace tb::test;

namespace {

// Our ICP and PCL's (same settings: tight epsilons, 2 cm pairs) on one pair.
void expect_same_as_pcl(const std::vector<Vec3>& source, const std::vector<Vec3>& target, const IcpResult& ours) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr src(new pcl::PointCloud<pcl::PointXYZ>), dst(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : source) src->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  for (const auto& p : target) dst->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ, double> icp;
  icp.setInputSource(src);
  icp.setInputTarget(dst);
  icp.setMaximumIterations(200);
  icp.setMaxCorrespondenceDistance(0.02);
  icp.setTransformationEpsilon(1e-16);
  icp.setTransformationRotationEpsilon(std::cos(1e-6 * kDeg));
  pcl::PointCloud<pcl::PointXYZ> aligned;
  icp.align(aligned);
  ASSERT_TRUE(icp.hasConverged());
  Eigen::Isometry3d pcl_t = Eigen::Isometry3d::Identity();
  pcl_t.matrix() = icp.getFinalTransformation();
  const Eigen::Isometry3d diff = ours.transform * pcl_t.inverse();
  // PCL's points are single precision: agreement to its rounding.
  EXPECT_LT(angle_deg(diff.linear()), 1e-3);
  EXPECT_LT(diff.translation().norm(), 2e-5);
}

IcpOptions tight() {
  IcpOptions io;
  io.max_iterations = 200;
  io.rotation_epsilon_deg = 1e-6;
  io.translation_epsilon = 1e-8;
  return io;
}

}  // namespace

TEST(StageRegistration, OurIcpRecoversAKnownMotionAndAgreesWithPcl) {
  // Random (not grid) samples of the boxes' surfaces; the source every third
  // of them moved by 1.5 deg about a tilted axis and 5 mm: the exact answer
  // is the inverse motion.
  Rng rng(21);
  std::vector<Vec3> target;
  for (int i = 0; i < 30000; ++i) {
    const Vec3 lo[3] = {{-0.10, -0.05, 0.0}, {0.04, -0.13, 0.0}, {-0.07, 0.09, 0.0}};
    const Vec3 hi[3] = {{0.03, 0.07, 0.14}, {0.11, -0.03, 0.26}, {0.02, 0.13, 0.06}};
    const auto b = rng.below(3);
    Vec3 p(rng.uniform(lo[b].x(), hi[b].x()), rng.uniform(lo[b].y(), hi[b].y()), rng.uniform(lo[b].z(), hi[b].z()));
    const auto axis = static_cast<int>(rng.below(3));
    p[axis] = rng.uniform() < 0.5 ? lo[b][axis] : hi[b][axis];
    target.push_back(p);
  }
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = Eigen::AngleAxisd(1.5 * kDeg, Vec3(0.3, -0.2, 1.0).normalized()).toRotationMatrix();
  motion.translation() = Vec3(0.003, -0.004, 0.0);
  std::vector<Vec3> source;
  for (std::size_t i = 0; i < target.size(); i += 3) source.push_back(motion * target[i]);
  const IcpTarget tree(target);
  IcpOptions io = tight();
  io.max_correspondence = 0.02;
  const IcpResult ours = icp_point_to_point(source, tree, io);
  EXPECT_TRUE(ours.converged);
  const Eigen::Isometry3d err = ours.transform * motion;
  EXPECT_LT(angle_deg(err.linear()), 1e-4);
  EXPECT_LT(err.translation().norm(), 1e-6);
  EXPECT_LT(ours.rms, 1e-6);
  expect_same_as_pcl(source, target, ours);
}

TEST(StageRegistration, OurIcpAgreesWithPclOnAViewPair) {
  // View 1 of the boxes (reported pose: 1 deg and 5 mm off) onto view 0 at
  // its true pose: a real pair, where point-to-point ICP stops short of the
  // truth (measured: 1.24 deg, 18 mm off; PCL the same).
  const Sample s = boxes_sample(1.0, 0.005);
  std::vector<Vec3> target, source;
  for (const auto& p : s.views[0].cloud.points) target.push_back(*s.views[0].true_pose * p);
  for (const auto& p : s.views[1].cloud.points) source.push_back(s.views[1].reported_pose * p);
  const IcpTarget tree(target);
  const IcpResult ours = icp_point_to_point(source, tree, tight());
  EXPECT_TRUE(ours.converged);
  EXPECT_GT(ours.iterations, 5);
  expect_same_as_pcl(source, target, ours);
}

TEST(StageRegistration, IcpTargetExcludesAGroup) {
  const IcpTarget t({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.1, 0, 0)}, {0, 1, 1});
  EXPECT_EQ(t.nearest(Vec3(0.01, 0, 0), 4.0), 0);
  EXPECT_EQ(t.nearest(Vec3(0.01, 0, 0), 4.0, 0), 2);
  EXPECT_EQ(t.nearest(Vec3(0.01, 0, 0), 4.0, 1), 0);
  EXPECT_EQ(t.nearest(Vec3(0.5, 0, 0), 0.01, 0), -1);  // nothing within 0.1
}
