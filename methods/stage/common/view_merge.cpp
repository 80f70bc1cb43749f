#include "methods/stage/common/view_merge.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/organ.hpp"
#include "methods/stage/common/point_to_point_icp.hpp"

namespace tb {

void check_region(const TurntableRegion& r, const char* who, const char* what) {
  if (!(r.radius >= 0.0) || !std::isfinite(r.radius))
    fail(fmt::format("{}: {} radius must be >= 0 m (0: unlimited), got {}", who, what, r.radius));
  if (!(r.z_min <= r.z_max) || !std::isfinite(r.z_min) || !std::isfinite(r.z_max))
    fail(fmt::format("{}: {} z range [{}, {}] m is empty", who, what, r.z_min, r.z_max));
}

const OptionTable<CropOptions>& CropOptions::table() {
  using O = CropOptions;
  static const auto t =
      OptionTable<O>()
          .option("crop_radius", &O::crop_radius, Range::closed(0, 100), "m",
                  "merged points kept within this distance of the turntable axis; 0 keeps all",
                  "ours: the views hold the lab too (walls, floor)")
          .option("crop_z_min", &O::crop_z_min, Range::closed(-1e3, 1e3), "m",
                  "merged points kept at or above this z (turntable frame)", "ours")
          .option("crop_z_max", &O::crop_z_max, Range::closed(-1e3, 1e3), "m", "merged points kept at or below this z",
                  "ours");
  return t;
}

std::optional<RegistrationResidual> registration_residual(const std::vector<ScanView>& views,
                                                          const std::vector<Eigen::Isometry3d>& poses,
                                                          const TurntableRegion& region) {
  if (views.empty() || poses.size() != views.size()) return std::nullopt;
  for (const auto& v : views)
    if (!v.true_pose) return std::nullopt;
  RegistrationResidual r;
  r.views = views.size();
  double rot2 = 0.0, tr2 = 0.0, pt2 = 0.0, plant2 = 0.0;
  bool labelled = true;
  for (const auto& v : views) labelled = labelled && v.cloud.has_labels();
  for (std::size_t i = 0; i < views.size(); ++i) {
    const auto& truth = *views[i].true_pose;
    const double a = rotation_angle_deg(truth.linear().transpose() * poses[i].linear());
    const double t = (poses[i].translation() - truth.translation()).norm();
    rot2 += a * a, tr2 += t * t;
    r.rotation_max_deg = std::max(r.rotation_max_deg, a);
    r.translation_max = std::max(r.translation_max, t);
    const auto& cloud = views[i].cloud;
    for (std::size_t k = 0; k < cloud.size(); ++k) {
      const Vec3& p = cloud.points[k];
      const Vec3 used = poses[i] * p;
      if (!region.contains(used)) continue;
      const double d2 = (used - truth * p).squaredNorm();
      pt2 += d2;
      ++r.points;
      if (labelled && organ::is_plant(cloud.labels[k])) plant2 += d2, ++r.plant_points;
    }
  }
  const auto n = static_cast<double>(views.size());
  r.rotation_rms_deg = std::sqrt(rot2 / n);
  r.translation_rms = std::sqrt(tr2 / n);
  r.point_rms = r.points ? std::sqrt(pt2 / static_cast<double>(r.points)) : 0.0;
  if (r.plant_points) r.plant_point_rms = std::sqrt(plant2 / static_cast<double>(r.plant_points));
  return r;
}

PointCloud merge_views(const std::vector<ScanView>& views, const std::vector<Eigen::Isometry3d>& poses,
                       const TurntableRegion& region) {
  if (poses.size() != views.size())
    fail(fmt::format("merge_views: {} poses for {} views", poses.size(), views.size()));
  PointCloud out;
  // Attributes are kept only when every view has them, so that the merged
  // cloud stays valid (one per point or none).
  bool colors = true, normals = true, labels = true;
  std::size_t total = 0;
  for (const auto& v : views) {
    colors = colors && v.cloud.has_colors();
    normals = normals && v.cloud.has_normals();
    labels = labels && v.cloud.has_labels();
    total += v.cloud.size();
  }
  out.points.reserve(total);
  for (std::size_t i = 0; i < views.size(); ++i) {
    const auto& c = views[i].cloud;
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Vec3 p = poses[i] * c.points[k];
      if (!region.contains(p)) continue;
      out.points.push_back(p);
      if (colors) out.colors.push_back(c.colors[k]);
      if (normals) out.normals.push_back(poses[i].linear() * c.normals[k]);
      if (labels) out.labels.push_back(c.labels[k]);
    }
  }
  return out;
}

void require_views(const Sample& sample, const char* who) {
  if (sample.views.empty())
    fail(fmt::format("{}: sample {} has no views (a multi-view scan: manifest column `views`, datasets/views.hpp)",
                     who, sample.id));
}

std::vector<Eigen::Isometry3d> reported_poses(const std::vector<ScanView>& views) {
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(views.size());
  for (const auto& v : views) poses.push_back(v.reported_pose);
  return poses;
}

void put_residual(StageReport& report, const RegistrationResidual& r, const std::string& suffix) {
  auto& v = report.values;
  v["rotation_rms_deg" + suffix] = r.rotation_rms_deg;
  v["rotation_max_deg" + suffix] = r.rotation_max_deg;
  v["translation_rms" + suffix] = r.translation_rms;
  v["translation_max" + suffix] = r.translation_max;
  v["point_rms" + suffix] = r.point_rms;
  if (r.plant_point_rms) v["plant_point_rms" + suffix] = *r.plant_point_rms;
}

std::string residual_text(const RegistrationResidual& r) {
  std::string s =
      fmt::format("rotation RMS {:.4f} deg (max {:.4f}), translation RMS {:.5f} m (max {:.5f}), point RMS {:.5f} m",
                  r.rotation_rms_deg, r.rotation_max_deg, r.translation_rms, r.translation_max, r.point_rms);
  if (r.plant_point_rms) s += fmt::format(" (plant points {:.5f} m)", *r.plant_point_rms);
  return s;
}

void report_residuals(const std::vector<ScanView>& views, const std::vector<Eigen::Isometry3d>& before,
                      const std::vector<Eigen::Isometry3d>& after, const TurntableRegion& region, StageReport& report,
                      std::string& note) {
  const auto r0 = registration_residual(views, before, region);
  const auto r1 = registration_residual(views, after, region);
  if (!r0 || !r1) return;
  put_residual(report, *r0, "_before");
  put_residual(report, *r1, "");
  note += "; residual before: " + residual_text(*r0) + "; after: " + residual_text(*r1);
}

}  // namespace tb
