// reg.icp: fine multi-view registration of turntable scans by point-to-point
// ICP (corn-tof 2.1.4 and 3.1: PCL's "basic ICP" with at most m = 100
// iterations, rotation threshold r = 0.256 deg and translation threshold
// t = 0.0003 m), which we read as PCL's convergence test: a view's ICP stops
// when one iteration's update rotates by less than r and moves by less than
// t (the paper's "ICP will not rotate the source point cloud by an angle
// more than r" describes those epsilons: m, r and t are exactly the defaults
// of PCL's DefaultConvergenceCriteria, max_iterations_(100),
// rotation_threshold_(0.99999) "0.256 degrees", translation_threshold_(3e-4
// * 3e-4) "0.0003 meters", documented there as the allowed difference
// between two consecutive transformations). Read literally, the same sentence
// caps each view's correction at r and t: limit_correction = true (the
// rotation of a view's correction, per round in the all-others scheme,
// scaled down to r, its translation to t). Reads Sample::views from their
// reported poses (reg.turntable's rough alignment) and writes the merged
// cloud to Sample::cloud, every point attribute kept; with true poses the
// report carries the residual before and after
// (methods/stage/common/view_merge.hpp).
//
// Where the paper is silent (ours):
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
//   max correspondence distance 0.02 m: pairs farther apart are not matched
//       (PCL's default: no limit). It must exceed the rough alignment's error
//       (a 1 deg error of a pose moves points 0.75-1 m from the camera by
//       13-17 mm) and stay below the gaps between distinct surfaces that must
//       not pair (lettuce leaves a few cm apart, the pot wall and the plant).
//       Among those: the mixed pixels at the silhouettes of the pot and the
//       table stand still in the camera's frame, so those of two views dh
//       apart lie r dh apart in the turntable frame (r from the axis); the
//       sequential scheme pairs them across consecutive views and each view
//       turns back towards the one before. corn-tof's 72 views at 5 deg put
//       them 7 mm apart at the pot's radius: its pipeline pairs within 7 mm
//       (harness/pipelines/corn-tof.yaml; at 2 cm the views drifted 5-8 deg
//       even from exact poses, results/corn-tof-pipeline/ABLATION.md).
//   icp region and source subsampling: methods/stage/common/view_alignment.hpp.
//   rounds 3, stopping early when no view moved by more than r and t in a
//       round; each view's correction scaled by (N-1)/N (in the small-motion
//       limit this puts every view on the others' mean pose in one round;
//       unscaled, two views would swap places).
//   merge crop: as reg.turntable's (CropOptions).
//
// Accuracy (measured, tests/methods/stage/reg/icp_test.cpp): point-to-point
// ICP on depth-grid samples converges slowly where surfaces are planar or
// rotationally symmetric; with the paper's epsilons three rounds take a
// 1 deg + 5 mm pose error's point displacement from 12.9 to 9.7 mm on
// constructed boxes and to 11.5 mm on a synthetic lettuce; finer epsilons
// (0.01 deg, 0.01 mm) and six rounds to 6.9 mm on the boxes. PCL's
// IterativeClosestPoint gives the same pair results to its float rounding.
// The sequential scheme drifts: each view's small pair error is passed on
// to every later view, about the table's axis, where the pot and table
// constrain nothing. Boxes (1 deg, 5 mm per view): rotation RMS 1.0 ->
// 3.1 deg (all-others: down); a synthetic lettuce (18 views, 0.5 deg,
// 2 mm): 0.5 -> 1.6 deg (all-others: 0.49); corn-tof's 72 SR4000 views:
// 0.5 -> 5-7.5 deg at 2 cm, 0.76-0.95 deg at 7 mm
// (results/corn-tof-pipeline/ABLATION.md).
//
// After reg.icp each view's reported_pose holds the pose the stage settled
// on, so that a later stage continues from it. Deterministic: no random
// choice; TBB work is split so that results do not depend on scheduling.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/sample.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"
#include "methods/stage/common/point_to_point_icp.hpp"
#include "methods/stage/common/view_alignment.hpp"
#include "methods/stage/common/view_merge.hpp"

namespace tb {

// The registration of all views: the pair ICP, its region and subsampling
// (ViewIcpOptions), and the scheme.
struct MultiViewIcpOptions : ViewIcpOptions {
  bool sequential = true;         // corn-tof 2.1.4's one-by-one scheme; false: all-others (ours)
  bool limit_correction = false;  // cap each view's correction at r and t (corn-tof read literally)
  int rounds = 3;                 // the all-others scheme only (ours)
  [[nodiscard]] static const OptionTable<MultiViewIcpOptions>& table();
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
// scheme above). Throws tb::Error naming the value on options out of range.
[[nodiscard]] MultiViewIcpReport register_views_icp(const std::vector<ScanView>& views,
                                                    const std::vector<Eigen::Isometry3d>& initial,
                                                    const MultiViewIcpOptions& options = {});

// The stage's options: the registration's and the merge crop.
struct IcpStageOptions : MultiViewIcpOptions, CropOptions {
  [[nodiscard]] static const OptionTable<IcpStageOptions>& table();
};

// The catalogue entry (methods/stage/catalogue.cpp).
[[nodiscard]] Stage reg_icp_stage();

}  // namespace tb
