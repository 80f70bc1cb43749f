// Multi-view registration of turntable scans (methods.md, "Stages":
// multi-view registration, turntable angle about a calibrated axis, then
// ICP). Reads Sample::views (each view's cloud in its camera frame and the
// pose the rig reported, camera -> turntable frame; datasets/views.hpp) and
// writes the merged cloud to Sample::cloud, every point attribute kept.
//
//   reg.turntable  corn-tof 2.1.3 ("we rotated each individual point cloud
//       into rough alignment with each other using the turning angle ...
//       TRANSFORM(P, ROTATION_y(theta_i), p0)", p0 calibrated once);
//       lettuce-kinect 2.2 (18 views at 20 deg, the turntable frame from
//       markers); corn-kinect (10 views at 36 deg). Each view is moved by
//       its reported pose (which is the table's angle about the calibrated
//       axis: the reader builds it so, datasets/views.hpp) and all are
//       concatenated in view order.
//   reg.icp  corn-tof 2.1.4 and 3.1: fine alignment by point-to-point ICP
//       (PCL's "basic ICP") with at most m = 100 iterations, rotation
//       threshold r = 0.256 deg and translation threshold t = 0.0003 m,
//       which we read as PCL's convergence test: a view's ICP stops when one
//       iteration's update rotates by less than r and moves by less than t
//       (the paper's "ICP will not rotate the source point cloud by an angle
//       more than r" describes those epsilons). Read literally, the same
//       sentence caps each view's correction at r and t: limit_correction
//       = true (the rotation of a view's correction, per round in the
//       all-others scheme, scaled down to r, its translation to t).
//   reg.turntable_axis  (ours) estimates the turntable axis from the views
//       themselves when it was not calibrated: see estimate_turntable_axis.
//
// Residuals (when every view has a true pose): for the poses a stage used,
// per view the rotation error (angle of R_true^T R_used, deg) and the
// translation error (|t_used - t_true|, the camera centre's displacement,
// m), their RMS and maximum over views, and the RMS over the merged points
// of |T_used p - T_true p| (each point's distance from where the true pose
// puts it). Exact poses give zeros exactly.
//
// Where the papers are silent (ours):
//   scheme: corn-tof 2.1.4 adds views one by one to the growing model:
//       the target is view 0 (at its reported pose), then each view in turn
//       is aligned to the accumulated target and added to it (sequential =
//       true, the default). The alternative (sequential = false, ours)
//       aligns each view to the merge of all the others, every view at once
//       from the previous round's poses, for `rounds` rounds: the
//       sequential scheme keeps view 0's pose error for the whole model and
//       carries each early view's residual into every later one; against
//       all the others the errors of N independent reported poses average
//       out (the model drifts by about 1/sqrt(N) of one view's error instead
//       of one view's), no view is privileged, and the views run in parallel
//       (TBB) while staying deterministic (each view reads only the previous
//       round's poses).
//   max correspondence distance 0.02 m: pairs farther apart are not matched.
//       It must exceed the rough alignment's error (a 1 deg error of a pose
//       moves points 0.75-1 m from the camera by 13-17 mm) and stay below
//       the gaps between distinct surfaces that must not pair (lettuce
//       leaves a few cm apart, the pot wall and the plant).
//   icp region: only points inside a vertical cylinder about the table's
//       axis (radius 0.4 m, z in [-0.01, 2] m, the turntable frame; the
//       synthetic presets' set-up region) take part in ICP: walls, backdrop
//       and floor stand still in the lab while the table turns, so matching
//       them would pull every view back towards the camera's frame.
//   source subsampling: at most max_source_points points of each view
//       (every k-th in pixel order) are moved onto the target, which keeps
//       all its points; the pose found moves the whole view.
//   rounds 3, stopping early when no view moved by more than r and t in a
//       round; each view's correction scaled by (N-1)/N (in the small-motion
//       limit this puts every view on the others' mean pose in one round;
//       unscaled, two views would swap places).
//
// Accuracy (measured, tests/methods/stage_registration_test.cpp): point-to-
// point ICP on depth-grid samples converges slowly where surfaces are
// planar or rotationally symmetric; with the paper's epsilons three rounds
// take a 1 deg + 5 mm pose error's point displacement from 12.9 to 9.7 mm
// on constructed boxes and to 11.5 mm on a synthetic lettuce; finer
// epsilons (0.01 deg, 0.01 mm) and six rounds to 6.9 mm on the boxes. PCL's
// IterativeClosestPoint gives the same pair results to its float rounding.
// The sequential scheme drifts: each view's small pair error is passed on
// to every later view, about the table's axis, where the pot and table
// constrain nothing. Boxes (1 deg, 5 mm per view): rotation RMS 1.0 ->
// 3.1 deg (all-others: down); a synthetic lettuce (18 views, 0.5 deg,
// 2 mm): 0.5 -> 1.6 deg (all-others: 0.49); corn-tof's 72 SR4000 views:
// 0.5 -> 5-7.5 deg (results/corn-tof-pipeline).
//   merge crop: crop_radius > 0 keeps only the merged points inside that
//       cylinder and z range (default: keep everything, as the views are).
//
// After reg.icp (and reg.turntable_axis) each view's reported_pose holds the
// pose the stage settled on, so that a later stage continues from it.
// Deterministic: no random choice; TBB work is split so that results do not
// depend on scheduling.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "core/sample.hpp"

namespace tb {

class StageCatalogue;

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

// How far a set of poses is from the true ones (see the header comment).
struct RegistrationResidual {
  std::size_t views = 0;
  double rotation_rms_deg = 0.0, rotation_max_deg = 0.0;  // lower is better
  double translation_rms = 0.0, translation_max = 0.0;    // m, lower is better
  double point_rms = 0.0;                                 // m, over the merged points
  std::size_t points = 0;                                 // merged points the point RMS is over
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

// ---- point-to-point ICP (our implementation: nanoflann k-d tree, TBB) ----

struct IcpOptions {
  int max_iterations = 100;             // m (corn-tof 3.1), [1, 100000]
  double rotation_epsilon_deg = 0.256;  // r: converged when an update turns less (corn-tof 3.1), > 0
  double translation_epsilon = 0.0003;  // t, m: ... and moves less (corn-tof 3.1), > 0
  double max_correspondence = 0.02;     // m, farther pairs are not matched (ours, see above), > 0
  std::size_t min_correspondences = 3;  // fewer: stop, not converged (three points fix a rigid motion)
};

// A target of ICP: points in a k-d tree, each optionally in a group (a view)
// that a query can exclude. Immutable after construction; queries are
// thread safe.
class IcpTarget {
 public:
  // `groups` empty, or one group id per point.
  explicit IcpTarget(std::vector<Vec3> points, std::vector<int> groups = {});
  ~IcpTarget();
  IcpTarget(const IcpTarget&) = delete;
  IcpTarget& operator=(const IcpTarget&) = delete;

  [[nodiscard]] std::size_t size() const noexcept;
  [[nodiscard]] const std::vector<Vec3>& points() const noexcept;
  // Index of the nearest point closer than sqrt(max_sq) whose group is not
  // `exclude` (-1: exclude none), or -1 when there is none.
  [[nodiscard]] long nearest(const Vec3& q, double max_sq, int exclude = -1) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct IcpResult {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();  // source -> target, the initial guess included
  int iterations = 0;            // updates made
  bool converged = false;        // the last update was below both epsilons
  std::size_t correspondences = 0;  // pairs in the last iteration
  double rms = 0.0;              // m, RMS pair distance in the last iteration, before its update (lower is better)
};

// Point-to-point ICP (Besl-McKay; Rusinkiewicz-Levoy's basic variant as in
// PCL's IterativeClosestPoint): each iteration pairs every source point,
// moved by the current transform, with its nearest target point within
// max_correspondence (not in group `exclude`), and updates the transform by
// the least-squares rigid motion of the pairs (Umeyama, no scale). Stops
// when an update is below both epsilons, after max_iterations updates, or
// with fewer than min_correspondences pairs. Throws tb::Error naming
// `who` on options out of range.
[[nodiscard]] IcpResult icp_point_to_point(std::span<const Vec3> source, const IcpTarget& target,
                                           const IcpOptions& options = {},
                                           const Eigen::Isometry3d& initial = Eigen::Isometry3d::Identity(),
                                           int exclude = -1, const char* who = "icp");

// ---- the registration of all views ----

struct MultiViewIcpOptions {
  IcpOptions icp;
  TurntableRegion region{0.4, -0.01, 2.0};  // points that take part (ours, see above)
  int rounds = 3;                           // [1, 100] (ours; the all-others scheme only)
  std::size_t max_source_points = 20000;    // per view (ours)
  bool sequential = true;                   // corn-tof 2.1.4's one-by-one scheme; false: all-others (ours)
  bool limit_correction = false;            // cap each view's correction at r and t (corn-tof read literally)
};

struct MultiViewIcpReport {
  std::vector<Eigen::Isometry3d> poses;  // refined, camera -> turntable
  int rounds = 0;                        // rounds run
  std::vector<int> iterations;           // per view, summed over rounds
  std::vector<double> rms;               // per view, the last round's pair RMS, m
  std::size_t unregistered = 0;          // views left at their pose (too few pairs)
};

// Refines `initial` (one pose per view): sequentially, each view against
// the views before it, or each against the merge of the others (see the
// scheme above).
[[nodiscard]] MultiViewIcpReport register_views_icp(const std::vector<ScanView>& views,
                                                    const std::vector<Eigen::Isometry3d>& initial,
                                                    const MultiViewIcpOptions& options = {});

// How well consecutive views (i, i + 1 in view order) agree at `poses`: per
// pair, over view i + 1's points in `region` (every k-th, at most
// max_points), the RMS distance to the nearest point of view i within
// max_distance, and the fraction of points that found one.
struct PairAlignment {
  double rms = 0.0;      // m, lower is better
  double overlap = 0.0;  // [0, 1]
};
[[nodiscard]] std::vector<PairAlignment> consecutive_alignment(const std::vector<ScanView>& views,
                                                               const std::vector<Eigen::Isometry3d>& poses,
                                                               const TurntableRegion& region, double max_distance,
                                                               std::size_t max_points = 20000);

// ---- the turntable axis from the data (reg.turntable_axis, ours) ----
//
// When the axis was not calibrated, the views' reported poses come from a
// guessed axis (views.csv). Each consecutive pair is aligned by ICP in the
// turntable frame (view i + 1 onto view i, points in `region`); the aligned
// pair gives the camera-frame motion M = T'_{i+1}^-1 T_i of the table between
// the two views, a rotation about the axis. Its screw axis (direction: the
// rotation axis of M, sign towards the guessed one; point: least squares of
// (I - R) c = t, pinned to the plane through the guessed point normal to
// the axis so that z = 0 stays at the guessed table top) is averaged over
// the pairs, and every pose is rebuilt from the views' table angles about
// the estimated axis (core/turntable.hpp turntable_pose_from_axis). The
// camera is fixed in the lab: one camera frame for all views.
// Limit (measured, tests/methods/stage_registration_test.cpp): a pair's
// misalignment below the sample spacing is not resolved by point-to-point
// ICP, so a small tilt of the guessed axis (2 deg between views 20 deg
// apart: ~2 mm at 0.2 m) stays; on the real sorghum frames the estimate
// moved the axis by 2.2 deg and 13 mm and consecutive views agreed better
// (results/sorghum-kinect2/README.md).
struct TurntableAxisOptions {
  IcpOptions icp{100, 0.01, 0.00005, 0.03, 3};  // pair ICP: finer epsilons than reg.icp's, 3 cm pairs (ours)
  TurntableRegion region{0.4, -0.01, 2.0};       // as reg.icp's
  std::size_t max_source_points = 20000;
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
// (one fixed camera) and consecutive views that overlap.
[[nodiscard]] TurntableAxis estimate_turntable_axis(const std::vector<ScanView>& views,
                                                    const TurntableAxisOptions& options = {});

// The stages reg.turntable, reg.icp, reg.turntable_axis.
void register_registration_stages_impl(StageCatalogue& registry);

}  // namespace tb
