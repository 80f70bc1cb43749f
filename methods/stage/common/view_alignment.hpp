// Aligning turntable views to each other by point-to-point ICP: the options
// reg.icp and reg.turntable_axis share (ViewIcpOptions: the ICP's own, the
// region of points that take part, the source subsampling), the points of a
// view that take part, and how well consecutive views agree at given poses.
//
// Why a region (ours): only points inside a vertical cylinder about the
// table's axis (radius 0.4 m, z in [-0.01, 2] m, the turntable frame; the
// synthetic presets' set-up region) take part in ICP: walls, backdrop and
// floor stand still in the lab while the table turns, so matching them
// would pull every view back towards the camera's frame. Why subsampling
// (ours): at most max_source_points points of each view (every k-th in
// pixel order) are moved onto the target, which keeps all its points; the
// pose found moves the whole view.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "core/geometry.hpp"
#include "core/sample.hpp"
#include "methods/options.hpp"
#include "methods/stage/common/point_to_point_icp.hpp"
#include "methods/stage/common/view_merge.hpp"

namespace tb {

struct ViewIcpOptions : IcpOptions {
  double icp_radius = 0.4;                 // m, the region's radius about the axis; 0: unlimited
  double icp_z_min = -0.01;                // m, turntable frame
  double icp_z_max = 2.0;                  // m
  std::size_t max_source_points = 20000;   // per view
  [[nodiscard]] static const OptionTable<ViewIcpOptions>& table();
  [[nodiscard]] TurntableRegion region() const noexcept { return {icp_radius, icp_z_min, icp_z_max}; }
};

// Every k-th of the points of `view` inside `region` at `pose` (moved by
// it), at most max_points of them.
[[nodiscard]] std::vector<Vec3> region_points(const ScanView& view, const Eigen::Isometry3d& pose,
                                              const TurntableRegion& region, std::size_t max_points);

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

}  // namespace tb
