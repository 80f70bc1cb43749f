// reg.turntable_axis (ours; corn-tof 2.1.3 calibrated the axis it turns
// the views about): the turntable axis estimated from the views themselves,
// for scans whose axis was not calibrated. The views' reported poses come
// from a guessed axis (views.csv). Each consecutive pair is aligned by ICP in
// the turntable frame (view i + 1 onto view i, points in the ICP region,
// methods/stage/common/view_alignment.hpp); the aligned pair gives the
// camera-frame motion M = T'_{i+1}^-1 T_i of the table between the two
// views, a rotation about the axis. Its screw axis (direction: the rotation
// axis of M, sign towards the guessed one; point: least squares of (I - R)
// c = t, pinned to the plane through the guessed point normal to the axis so
// that z = 0 stays at the guessed table top) is averaged over the pairs, and
// every pose is rebuilt from the views' table angles about the estimated
// axis (core/turntable.hpp turntable_pose_from_axis). The camera is fixed in
// the lab: one camera frame for all views. The stage merges the views at the
// new poses (cropped as reg.turntable's) and leaves them in each view's
// reported_pose, so that a later stage (reg.icp) continues from them.
//
// Limit (measured, tests/methods/stage/reg/turntable_axis_test.cpp): a
// pair's misalignment below the sample spacing is not resolved by
// point-to-point ICP, so a small tilt of the guessed axis (2 deg between
// views 20 deg apart: ~2 mm at 0.2 m) stays; on the real sorghum frames the
// estimate moved the axis by 2.2 deg and 13 mm and consecutive views agreed
// better (results/sorghum-kinect2/README.md).
//
// Deterministic: no random choice; the pairs run in parallel (TBB), each on
// its own.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/geometry.hpp"
#include "core/sample.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"
#include "methods/stage/common/view_alignment.hpp"
#include "methods/stage/common/view_merge.hpp"

namespace tb {

// The pair ICP: finer epsilons than reg.icp's and 3 cm pairs (ours); the
// region and subsampling as reg.icp's.
struct TurntableAxisOptions : ViewIcpOptions {
  TurntableAxisOptions() {
    rotation_epsilon_deg = 0.01;
    translation_epsilon = 0.00005;
    max_correspondence = 0.03;
  }
  [[nodiscard]] static const OptionTable<TurntableAxisOptions>& table();
};

struct TurntableAxis {
  Vec3 point = Vec3::Zero();              // camera frame, m: on the table top (the guessed z = 0)
  Vec3 direction = Vec3::UnitZ();         // camera frame, unit, up out of the table
  Vec3 guessed_point = Vec3::Zero(), guessed_direction = Vec3::UnitZ();
  std::vector<double> step_deg;           // per pair: the table's turn the pair's alignment found
  std::vector<double> pair_rms;           // per pair, m: ICP pair RMS at the end
  std::vector<Eigen::Isometry3d> poses;   // rebuilt from the table angles about the estimated axis
  [[nodiscard]] double tilt_deg() const;  // between the guessed and the estimated direction
  [[nodiscard]] double shift() const;     // m, between the guessed and the estimated point
};

// Needs at least 2 views, reported poses of the form Rz(-angle) * pose_0
// (one fixed camera) and consecutive views that overlap. Throws tb::Error
// naming the value otherwise, or on options out of range.
[[nodiscard]] TurntableAxis estimate_turntable_axis(const std::vector<ScanView>& views,
                                                    const TurntableAxisOptions& options = {});

// The stage's options: the estimate's and the merge crop.
struct TurntableAxisStageOptions : TurntableAxisOptions, CropOptions {
  [[nodiscard]] static const OptionTable<TurntableAxisStageOptions>& table();
};

// The catalogue entry (methods/stage/catalogue.cpp).
[[nodiscard]] Stage reg_turntable_axis_stage();

}  // namespace tb
