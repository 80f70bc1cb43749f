// Turntable scans: a depth camera on a tripod, the plant turning on a table
// by a fixed step between views, as in lettuce-kinect (2.1-2.2), corn-tof
// (2.1, 3.1) and corn-kinect (Materials and Methods). Per view: the cloud in
// the camera frame, the camera's true pose in the turntable frame, and a
// "reported" pose with seeded errors of configured size for registration
// tests; and all views merged in the turntable frame by the true poses.
//
// Frames. World = the turntable (scene) frame, z up along the table's axis,
// which passes vertically through `axis_point` (lettuce-kinect 2.2: "the
// origin is the turntable center; the z axis points upward ... the y axis
// points to the projection of the first viewing direction on z = 0": so in
// view 0 the camera looks along +y). The table turns by +step_deg (counter-
// clockwise seen from above, ours) between views, so in the turntable frame
// the camera of view i sits at -i * step_deg about the axis. Faces labelled
// organ::background (walls, backdrop, floor) stay fixed in the lab while the
// rest turns: their frame is the turntable frame at view 0.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "synthetic/scene.hpp"
#include "synthetic/sensor_depth_camera.hpp"

namespace tb {

// A scanning set-up: the sensor, the table's steps and where the camera
// stands. The camera's optical axis passes through the aim point, on the
// table axis at aim_height above axis_point, from `distance` away, tilted
// tilt_down_deg below horizontal.
struct TurntableRig {
  std::string name;
  DepthCameraSpec camera = kinect_v2();
  DepthCaptureOptions capture;  // per view; its seed is replaced by a per-view seed
  int views = 18;               // >= 1
  double step_deg = 20.0;       // table rotation between views
  Vec3 axis_point = Vec3::Zero();  // m, the table's centre on its surface
  double aim_height = 0.2;         // m above axis_point
  double distance = 0.75;          // m, camera centre to the aim point
  double tilt_down_deg = 45.0;     // optical axis below horizontal, [-89, 89]
};

// The papers' rigs are the presets' crop files (synthetic/crops/*.yaml,
// section rig): find_preset("lettuce-kinect").rig.

// Throws tb::Error (Usage) naming the field on a rig outside its ranges.
void check_rig(const TurntableRig& rig);

// The table's rotation at view i (degrees) and the true camera pose of view
// i, camera -> turntable frame.
[[nodiscard]] double table_angle_deg(const TurntableRig& rig, int view);
[[nodiscard]] Eigen::Isometry3d turntable_camera_pose(const TurntableRig& rig, int view);

struct TurntableOptions {
  std::uint64_t seed = 0;
  // Errors of the reported poses (ours, for registration tests): each
  // reported pose is the true one rotated about the camera centre by exactly
  // pose_rotation_error_deg about a random axis, and its centre moved by
  // exactly pose_translation_error in a random direction, both seeded per
  // view. Zero: reported = true.
  double pose_rotation_error_deg = 0.0;
  double pose_translation_error = 0.0;  // m
  // Keep faces labelled organ::background fixed in the lab (true), or turn
  // everything with the table (false).
  bool background_fixed_in_lab = true;
  bool merge = true;  // also build the merged cloud
};

struct TurntableView {
  double table_angle_deg = 0.0;
  DepthFrame frame;  // cloud in the camera frame, and the depth image
  Eigen::Isometry3d true_pose = Eigen::Isometry3d::Identity();      // camera -> turntable frame
  Eigen::Isometry3d reported_pose = Eigen::Isometry3d::Identity();  // with the configured errors
};

struct TurntableScan {
  std::vector<TurntableView> views;
  PointCloud merged;  // every view's cloud in the turntable frame, by the true poses, in view order
};

// Scans `scene` (turntable frame) with the rig. View i's capture seed is
// derive_seed(options.seed, "turntable_view", i); views run in parallel.
[[nodiscard]] TurntableScan scan_turntable(const Scene& scene, const TurntableRig& rig,
                                           const TurntableOptions& options = {});

}  // namespace tb
