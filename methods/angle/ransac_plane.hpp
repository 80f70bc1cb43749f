// angle.ransac_plane: corn-tof's leaf angle (Chaivivatrakul et al. 2014,
// 2.4.3; parameters 3.4). A plane is fitted by RANSAC (Hartley and
// Zisserman) to the leaf points within `radius` of the stem's centre line:
// three points are drawn, the plane through them counted for inliers, and
// the best plane kept, for k iterations with
//
//   k = log(1 - p) / log(1 - w³),
//
// w the best inlier ratio seen so far (updated on each iteration), starting
// from max_iterations and never above it. leaf_angle is the angle between
// that plane and the stem axis: asin(|n . a|) for the plane's unit normal n
// and the axis direction a, 0-90 degrees (the synthetic truth's definition,
// synthetic/leaf_blade.hpp, over the true surface within the same radius).
// The radius, p and the most iterations are the paper's (3.4).
//
// Where the paper is silent (ours):
//   the stem axis is the paper's L, the slice-ellipse centre line
//       (stem.slice_ellipse), when the leaf sample carries its plant's part
//       "stem_axis" (kPartStemAxis: seg.corn_leaf_cut writes the centres,
//       the pipeline hands them to each leaf; centre_line = true). Without
//       it (another segmentation, or centre_line = false) the axis is the
//       PCA line of the part "stem"'s points within stem_window (0.05 m)
//       along the axis of the leaf's junction (ours; leaf_stem_axis,
//       methods/common/stem_axis.hpp);
//   inlier distance 0.005 m (the paper fits MLS-smoothed points);
//   refine = true: the kept plane is refitted by least squares (PCA) to its
//       inliers, as PCL's SACSegmentation does with optimize coefficients
//       (the paper used PCL's plane fitting, Table A.4);
//   a degenerate sample (collinear points) counts as an iteration.
//
// Preconditions: at least 3 leaf points within the radius, not collinear;
// a stem centre line or at least 3 stem points. Throws tb::Error naming the
// value otherwise. Deterministic given the seed. Cost O(k n).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "core/geometry.hpp"
#include "methods/common/line.hpp"
#include "methods/common/stem_axis.hpp"
#include "methods/method.hpp"

namespace tb {

struct RansacPlaneOptions : StemAxisOptions {
  double radius = 0.05;            // m, leaf points this close to the stem axis
  double probability = 0.99;       // p
  int max_iterations = 500;
  double inlier_distance = 0.005;  // m (ours)
  bool refine = true;              // least-squares refit to the inliers (ours, PCL's default)
  [[nodiscard]] static const OptionTable<RansacPlaneOptions>& table();
};

struct RansacPlaneResult {
  double leaf_angle = 0.0;       // deg, 0-90
  Vec3 normal = Vec3::UnitZ();   // unit plane normal
  Line3 axis;                    // the stem axis used
  std::size_t near_points = 0;   // leaf points within the radius
  std::size_t inliers = 0;       // of the kept plane
  std::size_t iterations = 0;    // RANSAC iterations run
};

[[nodiscard]] RansacPlaneResult angle_ransac_plane(std::span<const Vec3> leaf, const Line3& axis,
                                                   const RansacPlaneOptions& options, std::uint64_t seed);

// Number of RANSAC iterations k for inlier ratio w (corn-tof 2.4.3), capped.
[[nodiscard]] double ransac_iterations(double probability, double inlier_ratio, int max_iterations);

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method angle_ransac_plane_method();

}  // namespace tb
