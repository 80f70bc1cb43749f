// Turntable views merged into one cloud, and how far the poses used are from
// the true ones: what the registration stages (reg.turntable, reg.icp,
// reg.turntable_axis) share. Each view's cloud is in its camera frame with
// the pose the rig reported (camera -> turntable frame, datasets/views.hpp);
// the merged cloud keeps every point attribute.
//
// Residuals (when every view has a true pose): for the poses a stage used,
// per view the rotation error (angle of R_true^T R_used, deg) and the
// translation error (|t_used - t_true|, the camera centre's displacement,
// m), their RMS and maximum over views, and the RMS over the merged points
// of |T_used p - T_true p| (each point's distance from where the true pose
// puts it). Exact poses give zeros exactly.
//
// Merge crop (CropOptions, ours): crop_radius > 0 keeps only the merged
// points inside that cylinder about the table's axis and z range (default:
// keep everything, as the views are).
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/sample.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"

namespace tb {

// A vertical cylinder about the turntable frame's z axis; radius 0 = no
// limit sideways.
struct TurntableRegion {
  double radius = 0.0;  // m, >= 0; 0: unlimited
  double z_min = -1e3;  // m
  double z_max = 1e3;   // m, >= z_min
  [[nodiscard]] bool contains(const Vec3& p) const noexcept {
    return p.z() >= z_min && p.z() <= z_max && (radius <= 0.0 || p.head<2>().squaredNorm() <= radius * radius);
  }
};

// Throws tb::Error "<who>: <what> ..." when the radius is negative or not
// finite, or the z range is empty.
void check_region(const TurntableRegion& region, const char* who, const char* what);

// The merge crop of the registration stages.
struct CropOptions {
  double crop_radius = 0.0;  // m, merged points kept within this distance of the axis; 0 = all
  double crop_z_min = -1e3;  // m
  double crop_z_max = 1e3;   // m
  [[nodiscard]] static const OptionTable<CropOptions>& table();
  [[nodiscard]] TurntableRegion crop() const noexcept { return {crop_radius, crop_z_min, crop_z_max}; }
};

// How far a set of poses is from the true ones (see above).
struct RegistrationResidual {
  std::size_t views = 0;
  double rotation_rms_deg = 0.0, rotation_max_deg = 0.0;  // lower is better
  double translation_rms = 0.0, translation_max = 0.0;    // m, lower is better
  double point_rms = 0.0;                                 // m, over the merged points
  std::size_t points = 0;                                 // merged points the point RMS is over
  // The same over the plant's own points (organ::is_plant: stem, leaves,
  // petioles), when the views carry labels: the walls, floor and pot, far
  // from the axis or a large share of the points, weigh on point_rms.
  std::optional<double> plant_point_rms;                  // m
  std::size_t plant_points = 0;
};

// The residual of `poses` (one per view) against the views' true poses;
// nullopt when any view lacks one. Points: those `region` keeps.
[[nodiscard]] std::optional<RegistrationResidual> registration_residual(const std::vector<ScanView>& views,
                                                                        const std::vector<Eigen::Isometry3d>& poses,
                                                                        const TurntableRegion& region = {});

// Every view's points moved by its pose, concatenated in view order,
// attributes kept (normals turned), only the points `region` keeps.
[[nodiscard]] PointCloud merge_views(const std::vector<ScanView>& views, const std::vector<Eigen::Isometry3d>& poses,
                                     const TurntableRegion& region = {});

// Throws tb::Error "<who>: sample <id> has no views ..." when the sample
// has none.
void require_views(const Sample& sample, const char* who);

// Each view's reported pose, in view order.
[[nodiscard]] std::vector<Eigen::Isometry3d> reported_poses(const std::vector<ScanView>& views);

// Report values rotation_rms_deg<suffix>, ..., point_rms<suffix>.
void put_residual(StageReport& report, const RegistrationResidual& residual, const std::string& suffix);
// "rotation RMS ... deg (max ...), translation RMS ... m (max ...), point RMS ... m".
[[nodiscard]] std::string residual_text(const RegistrationResidual& residual);
// When every view has a true pose: the residuals of the poses `before` and
// `after` a stage moved them, as report values (suffix "_before" and none)
// and appended to `note` ("; residual before: ...; after: ...").
void report_residuals(const std::vector<ScanView>& views, const std::vector<Eigen::Isometry3d>& before,
                      const std::vector<Eigen::Isometry3d>& after, const TurntableRegion& region, StageReport& report,
                      std::string& note);

}  // namespace tb
