#include "methods/stage/reg/turntable_axis.hpp"

#include <tbb/parallel_for.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "core/turntable.hpp"
#include "methods/stage/common/point_to_point_icp.hpp"

namespace tb {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr const char* kId = "reg.turntable_axis";

}  // namespace

const OptionTable<TurntableAxisOptions>& TurntableAxisOptions::table() {
  static const auto t = OptionTable<TurntableAxisOptions>().include(ViewIcpOptions::table());
  return t;
}

const OptionTable<TurntableAxisStageOptions>& TurntableAxisStageOptions::table() {
  static const auto t =
      OptionTable<TurntableAxisStageOptions>().include(TurntableAxisOptions::table()).include(CropOptions::table());
  return t;
}

double TurntableAxis::tilt_deg() const {
  return std::acos(std::clamp(direction.dot(guessed_direction), -1.0, 1.0)) / kDeg;
}

double TurntableAxis::shift() const { return (point - guessed_point).norm(); }

TurntableAxis estimate_turntable_axis(const std::vector<ScanView>& views, const TurntableAxisOptions& o) {
  TurntableAxisOptions::table().check(o);
  const TurntableRegion region = o.region();
  check_region(region, kId, "icp region");
  if (views.size() < 2) fail(fmt::format("needs at least 2 views, got {}", views.size()));
  TurntableAxis axis;
  // The guessed axis in the camera frame: the turntable frame's z axis
  // through its origin, seen from view 0's camera (turntable -> camera).
  const Eigen::Isometry3d to_camera = views[0].reported_pose.inverse() *
                                      Eigen::Isometry3d(Eigen::AngleAxisd(-views[0].table_angle_deg * kDeg, Vec3::UnitZ()));
  axis.guessed_point = to_camera * Vec3::Zero();
  axis.guessed_direction = to_camera.linear() * Vec3::UnitZ();
  const std::size_t pairs = views.size() - 1;
  std::vector<Vec3> dirs(pairs), points(pairs);
  std::vector<char> ok(pairs, 0);
  axis.step_deg.assign(pairs, 0.0);
  axis.pair_rms.assign(pairs, 0.0);
  tbb::parallel_for(std::size_t{0}, pairs, [&](std::size_t i) {
    const auto& ti = views[i].reported_pose;
    const auto& tj = views[i + 1].reported_pose;
    const IcpTarget target(region_points(views[i], ti, region, std::numeric_limits<std::size_t>::max()));
    const auto src = region_points(views[i + 1], tj, region, o.max_source_points);
    const IcpResult r = icp_point_to_point(src, target, o);
    if (r.correspondences < kIcpMinCorrespondences) return;
    axis.pair_rms[i] = r.rms;
    // Camera-frame motion of the table from view i to view i + 1.
    const Eigen::Isometry3d m = (r.transform * tj).inverse() * ti;
    const Eigen::AngleAxisd aa(Eigen::Quaterniond(m.linear()).normalized());
    Vec3 a = aa.axis();
    double angle = aa.angle() / kDeg;
    if (a.dot(axis.guessed_direction) < 0.0) a = -a, angle = -angle;
    axis.step_deg[i] = angle;
    if (std::abs(angle) < 1e-3) return;  // no turn: no axis
    Eigen::Matrix<double, 4, 3> lhs;
    Eigen::Vector4d rhs;
    lhs.topRows<3>() = Eigen::Matrix3d::Identity() - m.linear();
    rhs.head<3>() = m.translation();
    lhs.row(3) = a.transpose();
    rhs[3] = a.dot(axis.guessed_point);
    points[i] = lhs.colPivHouseholderQr().solve(rhs);
    dirs[i] = a;
    ok[i] = 1;
  });
  Vec3 dir = Vec3::Zero();
  std::size_t used = 0;
  for (std::size_t i = 0; i < pairs; ++i)
    if (ok[i]) dir += dirs[i], ++used;
  if (used == 0)
    fail(fmt::format("no pair of consecutive views could be aligned (too few pairs within {} m)",
                     o.max_correspondence));
  axis.direction = dir.normalized();
  // Each pair's point moved along its own axis onto the plane through the
  // guessed point normal to the mean axis, then averaged.
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < pairs; ++i) {
    if (!ok[i]) continue;
    const double s = dirs[i].dot(axis.direction);
    const double along = (axis.guessed_point - points[i]).dot(axis.direction) / (std::abs(s) > 1e-9 ? s : 1.0);
    sum += points[i] + along * dirs[i];
  }
  axis.point = sum / static_cast<double>(used);
  axis.poses.reserve(views.size());
  for (const auto& v : views) axis.poses.push_back(turntable_pose_from_axis(axis.point, axis.direction, v.table_angle_deg));
  return axis;
}

Stage reg_turntable_axis_stage() {
  return make_stage<TurntableAxisStageOptions>(
      {.id = kId,
       .citation = {"corn-tof", "2.1.3 (the axis the paper calibrated, here estimated: ours)"},
       .summary = "turntable axis from the screw motions of consecutive views aligned by ICP; poses rebuilt about it"},
      [](Sample& sample, const TurntableAxisStageOptions& o, StageReport& report) {
        require_views(sample, kId);
        const TurntableRegion crop = o.crop();
        check_region(crop, kId, "crop");
        const auto before = reported_poses(sample.views);
        const TurntableAxis axis = estimate_turntable_axis(sample.views, o);
        // The table's turn the data show against the angles given: a sign
        // mismatch means the angles run the other way (views.csv: counter-
        // clockwise seen from above is positive).
        double found = 0.0, given = 0.0;
        for (std::size_t i = 0; i + 1 < sample.views.size(); ++i) {
          found += axis.step_deg[i];
          given += sample.views[i + 1].table_angle_deg - sample.views[i].table_angle_deg;
        }
        if (found * given < 0.0)
          fail(fmt::format("the views turn by {:.3g} deg in all by the data but {:.3g} deg by their table angles: the "
                           "angles run the other way (counter-clockwise seen from above is positive)",
                           found, given));
        for (std::size_t v = 0; v < sample.views.size(); ++v) sample.views[v].reported_pose = axis.poses[v];
        sample.cloud = merge_views(sample.views, axis.poses, crop);
        sample.mesh.reset();
        auto& val = report.values;
        val["views"] = static_cast<double>(sample.views.size());
        val["points"] = static_cast<double>(sample.cloud.size());
        for (int k = 0; k < 3; ++k) {
          val[std::string("axis_point_") + "xyz"[k]] = axis.point[k];
          val[std::string("axis_direction_") + "xyz"[k]] = axis.direction[k];
        }
        val["axis_tilt_deg"] = axis.tilt_deg();
        val["axis_shift"] = axis.shift();
        val["step_mean_deg"] = found / static_cast<double>(sample.views.size() - 1);
        double rms2 = 0.0;
        for (double r : axis.pair_rms) rms2 += r * r;
        val["pair_rms"] = std::sqrt(rms2 / static_cast<double>(axis.pair_rms.size()));
        std::string note = fmt::format(
            "{}: axis through ({:.4f}, {:.4f}, {:.4f}) m along ({:.4f}, {:.4f}, {:.4f}) (camera frame), {:.3f} deg and "
            "{:.4f} m from the guess; mean step {:.3f} deg; consecutive pair RMS {:.5f} m",
            kId, axis.point.x(), axis.point.y(), axis.point.z(), axis.direction.x(), axis.direction.y(),
            axis.direction.z(), axis.tilt_deg(), axis.shift(), val["step_mean_deg"], val["pair_rms"]);
        report_residuals(sample.views, before, axis.poses, crop, report, note);
        report.notes.push_back(note);
      });
}

}  // namespace tb
