// Turntable scans: the papers' set-ups as presets, the cameras' true poses,
// the merged cloud of a known object registering onto it exactly with the
// true poses, reported poses off by exactly the configured amounts, and the
// lab-fixed backdrop.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <cmath>
#include <numbers>

#include "support/errors.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/sensor_targets.hpp"
#include "synthetic/sensor_turntable.hpp"

using namespace tb;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Material plain(const char* name) {
  Material m;
  m.name = name;
  m.colour = {180, 160, 120};
  return m;
}

// Distance from p to the surface of the axis-aligned box [lo, hi].
double box_distance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  const Vec3 outside = (lo - p).cwiseMax(p - hi).cwiseMax(Vec3::Zero());
  if (outside.norm() > 0) return outside.norm();
  return std::min((p - lo).minCoeff(), (hi - p).minCoeff());
}

// A clean rig: no noise, no flying pixels, exact depths.
TurntableRig clean_rig(int views, double step) {
  TurntableRig r;
  r.name = "test";
  r.camera = kinect_v2();
  r.camera.resolution = 0.0;
  r.capture.noise_scale = 0.0;
  r.capture.flying_pixels = false;
  r.capture.scatter_fraction = 0.0;
  r.views = views;
  r.step_deg = step;
  r.axis_point = Vec3(0.1, -0.05, 0.0);
  r.aim_height = 0.1;
  r.distance = 1.0;
  r.tilt_down_deg = 30.0;
  return r;
}

}  // namespace

TEST(SensorTurntable, PresetsFollowThePapers) {
  const auto lettuce = find_preset("lettuce-kinect").rig;
  EXPECT_EQ(lettuce.views, 18);
  EXPECT_EQ(lettuce.step_deg, 20.0);
  EXPECT_EQ(lettuce.distance, 0.75);
  EXPECT_EQ(lettuce.tilt_down_deg, 45.0);
  EXPECT_EQ(lettuce.capture.frames_averaged, 50);
  EXPECT_EQ(lettuce.camera.name, "kinect_v2");
  const auto tof = find_preset("corn-tof-v3").rig;
  EXPECT_EQ(tof.views, 72);
  EXPECT_EQ(tof.step_deg, 5.0);
  EXPECT_EQ(tof.camera.name, "sr4000");
  EXPECT_EQ(tof.tilt_down_deg, 0.0);
  const auto ck = find_preset("corn-kinect").rig;
  EXPECT_EQ(ck.views, 10);
  EXPECT_EQ(ck.step_deg, 36.0);
  EXPECT_EQ(find_preset("eggplant-kinect").rig.views, 1);
  EXPECT_LT(find_preset("eggplant-kinect").rig.distance, 1.1);
  // Each preset covers the full circle exactly once.
  for (const auto& r : {lettuce, tof, ck}) EXPECT_NEAR(r.views * r.step_deg, 360.0, 1e-12);
}

TEST(SensorTurntable, TruePosesCircleTheAxisLookingAtTheAimPoint) {
  const auto rig = find_preset("lettuce-kinect").rig;
  const Vec3 aim = rig.axis_point + Vec3(0, 0, rig.aim_height);
  for (int i = 0; i < rig.views; ++i) {
    const auto pose = turntable_camera_pose(rig, i);
    const Vec3 c = pose.translation();
    const Vec3 forward = pose.linear().col(2);
    EXPECT_NEAR((aim - c).norm(), 0.75, 1e-12);
    EXPECT_NEAR((aim - c).normalized().dot(forward), 1.0, 1e-12);
    // 45 deg down, image rows running down (camera y has a negative z).
    EXPECT_NEAR(std::asin(-forward.z()) / kDeg, 45.0, 1e-9);
    EXPECT_LT(pose.linear().col(1).z(), 0.0);
    // The camera sits at -i * 20 deg about the axis from view 0, which
    // looks along +y (lettuce-kinect 2.2's turntable frame).
    const double azimuth = std::atan2(c.y(), c.x()) / kDeg;
    EXPECT_NEAR(std::remainder(azimuth - (-90.0 - 20.0 * i), 360.0), 0.0, 1e-9) << i;
  }
  const auto p0 = turntable_camera_pose(rig, 0);
  EXPECT_NEAR(p0.linear().col(2).x(), 0.0, 1e-12);
  EXPECT_GT(p0.linear().col(2).y(), 0.0);
}

TEST(SensorTurntable, MergedCloudRegistersOntoTheObjectWithTruePoses) {
  const Vec3 lo(0.02, -0.12, 0.0), hi(0.18, 0.02, 0.2);  // a box on the table (axis at 0.1, -0.05)
  Scene scene;
  append_box(scene, lo, hi, plain("box"), organ::pot);
  const auto rig = clean_rig(8, 45.0);
  const auto scan = scan_turntable(scene, rig);
  ASSERT_EQ(scan.views.size(), 8u);
  std::size_t total = 0;
  for (const auto& v : scan.views) total += v.frame.cloud.size();
  ASSERT_EQ(scan.merged.size(), total);
  ASSERT_GT(total, 20000u);
  double worst = 0;
  int sides[4] = {0, 0, 0, 0};
  for (std::size_t k = 0; k < scan.merged.size(); ++k) {
    const Vec3& p = scan.merged.points[k];
    worst = std::max(worst, box_distance(p, lo, hi));
    EXPECT_EQ(scan.merged.labels[k], organ::pot);
    if (std::abs(p.x() - lo.x()) < 1e-5) ++sides[0];
    if (std::abs(p.x() - hi.x()) < 1e-5) ++sides[1];
    if (std::abs(p.y() - lo.y()) < 1e-5) ++sides[2];
    if (std::abs(p.y() - hi.y()) < 1e-5) ++sides[3];
  }
  // Exact up to Embree's single precision.
  EXPECT_LT(worst, 5e-6);
  for (int s : sides) EXPECT_GT(s, 1000) << "every side is seen from some view";
  for (const auto& v : scan.views) EXPECT_TRUE(v.reported_pose.isApprox(v.true_pose, 0.0));
}

TEST(SensorTurntable, ReportedPosesDifferByTheConfiguredAmounts) {
  Scene scene;
  append_box(scene, Vec3(-0.05, -0.05, 0), Vec3(0.05, 0.05, 0.1), plain("box"), organ::pot);
  auto rig = clean_rig(6, 60.0);
  TurntableOptions o;
  o.seed = 4;
  o.pose_rotation_error_deg = 0.5;
  o.pose_translation_error = 0.002;
  o.merge = false;
  const auto scan = scan_turntable(scene, rig, o);
  EXPECT_TRUE(scan.merged.empty());
  std::vector<Vec3> shifts;
  for (const auto& v : scan.views) {
    const double angle = rotation_angle(v.reported_pose.linear() * v.true_pose.linear().transpose());
    EXPECT_NEAR(angle / kDeg, 0.5, 1e-9);
    const Vec3 shift = v.reported_pose.translation() - v.true_pose.translation();
    EXPECT_NEAR(shift.norm(), 0.002, 1e-12);
    for (const auto& s : shifts) EXPECT_GT((s - shift).norm(), 1e-6) << "directions are drawn per view";
    shifts.push_back(shift);
  }
  // Same seed, same errors.
  const auto again = scan_turntable(scene, rig, o);
  for (std::size_t i = 0; i < scan.views.size(); ++i)
    EXPECT_TRUE(again.views[i].reported_pose.isApprox(scan.views[i].reported_pose, 0.0));
}

TEST(SensorTurntable, BackdropStaysInTheLab) {
  // A wall behind the table, labelled background: it does not turn.
  Scene scene = plane_scene(Vec3(0.1, 1.0, 0.5), Vec3(0, -1, 0), 4.0, background_material(), organ::background);
  append_box(scene, Vec3(0.05, -0.1, 0.0), Vec3(0.15, 0.0, 0.15), plain("box"), organ::pot);
  auto rig = clean_rig(4, 90.0);
  const auto scan = scan_turntable(scene, rig);
  // The wall's pixels (where both views see it) have the same depth in
  // every view: the camera and the wall stand still in the lab.
  const auto& a = scan.views[0].frame;
  const auto& b = scan.views[2].frame;
  std::vector<int> label_a(a.depth_mm.size(), 0), label_b(b.depth_mm.size(), 0);
  for (std::size_t k = 0; k < a.cloud.size(); ++k) label_a[a.pixel[k]] = a.cloud.labels[k];
  for (std::size_t k = 0; k < b.cloud.size(); ++k) label_b[b.pixel[k]] = b.cloud.labels[k];
  int wall = 0;
  for (std::size_t p = 0; p < a.depth_mm.size(); ++p)
    if (label_a[p] == organ::background && label_b[p] == organ::background) {
      ++wall;
      EXPECT_NEAR(a.depth_mm[p], b.depth_mm[p], 1e-3);
    }
  EXPECT_GT(wall, 50000);

  // Turning everything: the wall turns away with the table.
  TurntableOptions all;
  all.background_fixed_in_lab = false;
  const auto turned = scan_turntable(scene, rig, all);
  std::size_t wall_pts = 0;
  for (int l : turned.views[2].frame.cloud.labels) wall_pts += l == organ::background ? 1 : 0;
  EXPECT_LT(wall_pts, static_cast<std::size_t>(wall) / 10);
}

TEST(SensorTurntable, SameSeedSameScanAtAnyThreadCount) {
  CanopySpec spec;
  spec.leaves = 10;
  spec.triangles_per_leaf = 100;
  const Scene scene = canopy_scene(spec);
  auto rig = find_preset("corn-kinect").rig;
  rig.views = 3;
  TurntableOptions o;
  o.seed = 9;
  const auto a = scan_turntable(scene, rig, o);
  TurntableScan b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    b = scan_turntable(scene, rig, o);
  }
  EXPECT_EQ(a.merged.points, b.merged.points);
  EXPECT_EQ(a.merged.colors, b.merged.colors);
  EXPECT_EQ(a.merged.labels, b.merged.labels);
  EXPECT_NE(a.views[0].frame.depth_mm, a.views[1].frame.depth_mm);
}

TEST(SensorTurntable, RigIsChecked) {
  auto rig = find_preset("lettuce-kinect").rig;
  rig.views = 0;
  EXPECT_EQ(test::message_of([&] { (void)scan_turntable(Scene{}, rig); }),
            "turntable lettuce-kinect: views must be >= 1, got 0");
}
