// Turntable scans shared by the registration stages' tests: a constructed
// asymmetric set of boxes scanned by a clean rig, with reported poses off by
// exactly known amounts (synthetic/sensor_turntable.hpp), as a Sample with
// views.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "core/organ.hpp"
#include "core/sample.hpp"
#include "methods/stage.hpp"
#include "synthetic/scene.hpp"
#include "synthetic/sensor_targets.hpp"
#include "synthetic/sensor_turntable.hpp"

namespace tb::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;

inline Material plain() {
  Material m;
  m.name = "box";
  m.colour = {180, 160, 120};
  return m;
}

// Three boxes of different sizes and heights on the table: no symmetry, so
// every view's pose is fixed by the others.
inline Scene boxes_scene() {
  Scene s;
  append_box(s, Vec3(-0.10, -0.05, 0.0), Vec3(0.03, 0.07, 0.14), plain(), organ::pot);
  append_box(s, Vec3(0.04, -0.13, 0.0), Vec3(0.11, -0.03, 0.26), plain(), organ::stem);
  append_box(s, Vec3(-0.07, 0.09, 0.0), Vec3(0.02, 0.13, 0.06), plain(), organ::leaf(1));
  return s;
}

// A clean rig at half the Kinect's resolution: exact depths, no flying
// pixels, no scattering (the registration is tested, not the sensor).
inline TurntableRig clean_rig(int views, double step) {
  TurntableRig r;
  r.name = "test";
  r.camera = kinect_v2();
  r.camera.intrinsics = PinholeIntrinsics::from_fov(256, 212, 70.6, 60.0);
  r.camera.resolution = 0.0;
  r.capture.noise_scale = 0.0;
  r.capture.flying_pixels = false;
  r.capture.scatter_fraction = 0.0;
  r.views = views;
  r.step_deg = step;
  r.aim_height = 0.1;
  r.distance = 0.9;
  r.tilt_down_deg = 30.0;
  return r;
}

inline Sample sample_from(const TurntableScan& scan, const std::string& id) {
  Sample s;
  s.id = id;
  s.level = Level::Plant;
  for (const auto& v : scan.views) {
    ScanView view;
    view.cloud = v.frame.cloud;
    view.reported_pose = v.reported_pose;
    view.true_pose = v.true_pose;
    view.table_angle_deg = v.table_angle_deg;
    s.views.push_back(std::move(view));
  }
  return s;
}

inline Sample boxes_sample(double rot_deg, double shift_m, std::uint64_t seed = 5, int views = 8) {
  TurntableOptions o;
  o.seed = seed;
  o.pose_rotation_error_deg = rot_deg;
  o.pose_translation_error = shift_m;
  o.merge = false;
  return sample_from(scan_turntable(boxes_scene(), clean_rig(views, 360.0 / views), o), "boxes");
}

inline StageReport run(const char* id, Sample& s, Settings settings = {}) {
  StageCall call;
  call.settings = std::move(settings);
  return apply_stage(builtin_stages().get(id), s, call);
}

inline double angle_deg(const Eigen::Matrix3d& r) { return Eigen::AngleAxisd(r).angle() / kDeg; }

}  // namespace tb::test
