// Multi-view scans on disk, read into the Sample's raw views (core/sample.hpp
// ScanView: each view's cloud in its camera frame, the pose the rig reported,
// camera -> turntable frame, and the true pose where known), for the
// registration stages (methods/stage/common/view_merge.hpp). Two layouts of a
// views directory, told apart by the file they hold:
//
// 1. poses.csv: what `traitbench synth --write-views` writes (harness/synth.hpp)
//      view_NN.ply    view NN's cloud, camera frame (x right, y down, z
//                     forward), metres, with its colours and labels
//      poses.csv      view,table_angle_deg,true_RC...,reported_RC...: one row
//                     per view, the 3x4 camera -> turntable matrices row by
//                     row (true_00, true_01, ..., true_23, then reported_*);
//                     the true_* columns may be absent (no truth) or empty.
//    NN is the view column, two digits at least (view_00.ply ...).
//
// 2. views.csv: raw depth frames of a real rig, described where they lie (a
//    dataset script writes this file without copying the frames). One row
//    per view, columns (header required, any order):
//      view             integer, unique
//      depth            16-bit greyscale PNG, absolute or relative to the
//                       views.csv folder; 0 = no return
//      fx,fy,cx,cy      pinhole intrinsics of the depth camera, pixels
//      table_angle_deg  the table's rotation at this view, counter-clockwise
//                       seen from above (about +axis), from view 0
//      axis_x,axis_y,axis_z     a point of the turntable axis on the table's
//                               top, in the camera frame, metres
//      axis_dx,axis_dy,axis_dz  the axis direction, camera frame, pointing up
//                               out of the table (any length but zero)
//    optional:
//      depth_unit_m     metres per depth count (default 0.001: millimetres,
//                       the Kinect's)
//      pixel_offset     where a pixel's ray passes, in pixels from its
//                       corner (default 0.5: its centre, the synthetic
//                       cameras' convention; 0 for OpenCV-style intrinsics
//                       whose pixel centres are integral)
//      min_depth_m,max_depth_m  depths outside are dropped (default 0, inf)
//    Lines starting with '#' are comments.
//    The reported pose of view i is the turntable frame of lettuce-kinect 2.2
//    turned by the table's angle: origin the axis point, z the axis, y the
//    camera's optical axis projected on the table plane (view 0 looks along
//    +y), x = y cross z; the camera is fixed in the lab, so in the turntable
//    frame it sits at -table_angle_deg about z:
//      pose_i = Rz(-angle_i) * pose_0.
//    The axis may differ per row (it is read per row) but is normally the
//    same; no true pose.
//
// A directory holding both files is refused (ambiguous). Errors: tb::Error
// (Input) "views: <file>: ..." naming the file, the row (line) and the value.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <vector>

#include "core/geometry.hpp"
#include "core/sample.hpp"
#include "core/turntable.hpp"

namespace tb {

// A 16-bit depth image, row-major (row * width + column).
struct DepthImage {
  int width = 0, height = 0;
  std::vector<std::uint16_t> depth;  // counts; 0 = no return
};

// Reads a 16-bit greyscale PNG (8-bit greyscale is widened; colour or alpha
// images are refused). Throws tb::Error (Input) "depth png reader: <path>: ...".
[[nodiscard]] DepthImage read_depth_png(const std::filesystem::path& path);

struct DepthIntrinsics {
  double fx = 0.0, fy = 0.0;  // focal lengths, pixels, > 0
  double cx = 0.0, cy = 0.0;  // principal point, pixels
  double pixel_offset = 0.5;  // ray through (column + offset, row + offset)
  double depth_unit = 0.001;  // m per count, > 0
  double min_depth = 0.0;     // m; depths below are dropped
  double max_depth = std::numeric_limits<double>::infinity();  // m; depths above are dropped
};

// The camera-frame cloud of a depth image (x right, y down, z forward, m):
// pixel (u, v) at depth z is z * ((u + offset - cx) / fx, (v + offset - cy) / fy, 1),
// in pixel order, no attributes. Throws tb::Error (Input) naming `what` on
// intrinsics out of range.
[[nodiscard]] PointCloud depth_to_cloud(const DepthImage& image, const DepthIntrinsics& intrinsics,
                                        const std::string& what = "depth image");

// Poses of views.csv rows: core/turntable.hpp turntable_pose_from_axis.

// Reads a views directory of either layout, views in the file's row order.
[[nodiscard]] std::vector<ScanView> read_views(const std::filesystem::path& dir);

// The two layouts on their own (the file itself, not its folder).
[[nodiscard]] std::vector<ScanView> read_synth_views(const std::filesystem::path& poses_csv);
[[nodiscard]] std::vector<ScanView> read_depth_views(const std::filesystem::path& views_csv);

}  // namespace tb
