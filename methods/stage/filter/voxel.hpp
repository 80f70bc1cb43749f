// The cleanup stages that turn a raw scan into plant points (methods.md,
// "Stages"): pass-through box, colour, statistical and radius outlier
// removal, and voxel simplification. Each is a plain function on points or a
// cloud (callable on one view's cloud) plus a registered stage that edits a
// Sample: the kept points (with their colours, normals and labels) become
// the cloud, the removed ones go to a named part.
//
// filter.box (mvs-ornamentals II-D: "a spatial region filter that only keeps
//     the points inside a 0.5 x 0.5 x 0.5 m cube defined in our plant
//     coordinate system"; corn-kinect "direct filtering" of the background).
//     Keeps x_min <= x <= x_max and the same for y, z (closed, like PCL's
//     PassThrough and CropBox), in the sample's frame. Ours: the paper does
//     not say where its cube sits, so the default box is infinite (keeps
//     every point) and a pipeline sets the cube, e.g. x, y in [-0.25, 0.25],
//     z in [z_rim, z_rim + 0.5] m. Removed -> parts["outside_box"].
//
// filter.colour (mvs-ornamentals II-D: a point whose colour "is very close to
//     the bright white or the pure black" is removed). Ours: near white is
//     min(R, G, B) >= white_min (default 220: all three channels within 14 %
//     of saturation, so the colour is both bright and grey: chroma <= 35),
//     near black is max(R, G, B) <= black_max (default 30: 12 % of full
//     scale). A green leaf (about (70, 140, 50)) stays from 0.22 of its
//     brightness (green channel 31) to 4.4 times it (blue channel 219), so
//     shading and highlights do not remove leaf points; the synthetic pot
//     (40, 40, 42), soil and a bright yellow stay too
//     (tests/methods/stage_filters_test.cpp). Removed ->
//     parts["colour_removed"]. Needs one colour per point.
//
// filter.statistical_outlier (corn-tof 2.1.2, 2.1.5, after Rusu et al. 2008;
//     corn-kinect "statistical filtering"). The semantics of PCL's
//     StatisticalOutlierRemoval: d_i = mean distance from point i to its k
//     nearest other points (coincident points count, at distance 0); mu, sd =
//     mean and sample standard deviation (n - 1) of the d_i over all points;
//     keep d_i <= mu + alpha sd. Defaults: corn-tof's per-view pass (3.1: k =
//     10, alpha = 10, "removing an average of 0.2 % of the points"); its merged
//     pass (2.1.5, 3.1) uses k = 30, alpha = 0.05 ("18 % of the points"):
//     pipelines set that. Ours: a nanoflann k-d tree over a Morton-ordered
//     copy, queries in parallel (TBB); everything in double where PCL works in
//     float, so a point whose d_i lies within float rounding (about 1e-5
//     relative for coordinates of 0.5 m and spacings of 1 mm) of the threshold
//     can fall the other way; otherwise the kept set is PCL's exactly
//     (tested). per_view = 1 filters every view's cloud instead (corn-tof
//     filters each view before merging; the views' removed points are
//     dropped and counted in the report: they are in camera frames). On
//     simulated SR4000 scans the per-view pass removes 0.12 % (paper 0.2 %)
//     and the merged pass 11 % (paper 18 %), keeping 93-94 % of the plant
//     and removing 99 % of the flying pixels. Removed -> parts["outliers"].
//
// filter.radius_outlier (mvs-ornamentals II-D, ref. 45; eggplant-lw 2.1,
//     ref. 43: PCL's RadiusOutlierRemoval). Keeps a point when at least
//     min_neighbours other points lie within radius (closed: distance <=
//     radius, as PCL's dense path compares the (min_neighbours + 1)-th
//     nearest distance, the point itself first). Ours (neither paper prints
//     them): radius 0.005 m, min_neighbours 5. On a surface sampled at
//     spacing s a disk of radius r holds about pi r^2 / s^2 points: 20 at
//     mvs-ornamentals' Maranta (s = 2 mm), 300 at its Dieffenbachia (0.5 mm),
//     8-20 at Kinect spacings of 2-3 mm; a leaf edge keeps half of that; 5
//     removes isolated points and clumps of up to 5 while keeping edges at
//     the coarsest of those spacings. Removed -> parts["outliers"].
//
// filter.voxel (corn-kinect 2.(2), "bounding box method", spacing 0.0078).
//     PCL's VoxelGrid: a grid of cubes of edge `spacing` anchored at the
//     origin of the sample's frame (voxel of x is floor(x / spacing)), one
//     output point per occupied voxel at the centroid of its points, voxels
//     in PCL's output order (z slowest, then y, then x). Ours: what the
//     other attributes become: colour = mean per channel, rounded; normal =
//     mean, renormalised (a zero mean keeps the normal of the voxel's first
//     point); label = the most frequent, ties to the smaller label. PCL's
//     int32 voxel-index overflow (it refuses small spacings on large extents)
//     does not exist here: keys are 64-bit (up to 1.8e19 voxels in the
//     cloud's box). The merged points leave nothing
//     to put in a part; report values say how many went in.
//
// Every function throws tb::Error naming its stage and the offending value on
// bad options (ranges below), an empty cloud, non-finite points, missing
// colours, or k >= n. Deterministic whatever the thread count: each point's
// result depends only on its neighbourhood, gathered in a fixed order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry.hpp"

namespace tb {

class StageCatalogue;
struct ScanView;

inline constexpr const char* kPartOutsideBox = "outside_box";
inline constexpr const char* kPartColourRemoved = "colour_removed";
inline constexpr const char* kPartOutliers = "outliers";

// The kept and removed indices of a filter, each ascending, together all of
// the input.
struct FilterSplit {
  std::vector<std::size_t> kept;
  std::vector<std::size_t> removed;
};

// --- filter.box ---
struct BoxFilterOptions {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double x_min = -kInf, x_max = kInf;  // m, closed bounds in the sample's frame; default keeps all (ours)
  double y_min = -kInf, y_max = kInf;  // m
  double z_min = -kInf, z_max = kInf;  // m
};
[[nodiscard]] FilterSplit box_filter(std::span<const Vec3> points, const BoxFilterOptions& options = {});

// --- filter.colour ---
struct ColourFilterOptions {
  int white_min = 220;  // near white: min(R, G, B) >= this, [0, 256]; 256 removes no white (ours)
  int black_max = 30;   // near black: max(R, G, B) <= this, [-1, 255]; -1 removes no black (ours)
};
[[nodiscard]] bool is_near_white(const Rgb& c, const ColourFilterOptions& options = {}) noexcept;
[[nodiscard]] bool is_near_black(const Rgb& c, const ColourFilterOptions& options = {}) noexcept;
// Throws when the cloud has no colours (or not one per point).
[[nodiscard]] FilterSplit colour_filter(const PointCloud& cloud, const ColourFilterOptions& options = {});

// --- filter.statistical_outlier ---
struct StatisticalOutlierOptions {
  int k = 10;          // neighbours, [1, 10000] (corn-tof 3.1, per view; merged pass 30)
  double alpha = 10;   // standard deviations above the mean, [-100, 1000] (corn-tof 3.1, per view; merged 0.05)
  bool per_view = false;  // filter every view's cloud (camera frame) instead of the merged cloud (ours)
};
struct StatisticalOutlierResult {
  FilterSplit split;
  std::vector<double> mean_distance;  // d_i per input point, m
  double mean = 0.0, sd = 0.0;        // mu and sd of the d_i, m
  double threshold = 0.0;             // mu + alpha sd, m
};
[[nodiscard]] StatisticalOutlierResult statistical_outlier(std::span<const Vec3> points, int k, double alpha);
// Only the kept indices, ascending.
[[nodiscard]] std::vector<std::size_t> statistical_outlier_keep(std::span<const Vec3> points, int k, double alpha);

// --- filter.radius_outlier ---
struct RadiusOutlierOptions {
  double radius = 0.005;   // m, (0, 10] (ours; see above)
  int min_neighbours = 5;  // other points within radius needed to stay, [0, 10000] (ours)
};
// Kept: at least min_neighbours other points within `radius` (closed).
[[nodiscard]] FilterSplit radius_outlier(std::span<const Vec3> points, double radius, int min_neighbours);
[[nodiscard]] std::vector<std::size_t> radius_outlier_keep(std::span<const Vec3> points, double radius,
                                                           int min_neighbours);

// --- filter.voxel ---
struct VoxelFilterOptions {
  double spacing = 0.0078;  // m, voxel edge, [1e-6, 100] (corn-kinect, "simplification spacing is 0.0078")
};
struct VoxelResult {
  PointCloud cloud;                      // one point per occupied voxel, PCL's order
  std::vector<std::size_t> voxel_of;     // per input point: its output point
  std::vector<std::size_t> counts;       // per output point: input points merged
};
[[nodiscard]] VoxelResult voxel_filter(const PointCloud& cloud, double spacing);

// The stages above; called by register_filter_stages.
void register_filter_box(StageCatalogue& registry);
void register_filter_colour(StageCatalogue& registry);
void register_filter_statistical_outlier(StageCatalogue& registry);
void register_filter_radius_outlier(StageCatalogue& registry);
void register_filter_voxel(StageCatalogue& registry);

// Shared with smooth.mls and filter.mie: checks that a cloud is usable
// (attributes one per point, points finite, not empty when `need_points`),
// naming `stage` in the error.
void check_cloud(const PointCloud& cloud, const char* stage);
void check_points(std::span<const Vec3> points, const char* stage);

namespace stage_internal {

// A k-d tree (nanoflann, L2, double) over a Morton-ordered copy of the
// points: neighbouring queries touch neighbouring memory (3x faster kNN at
// 1M points, methods/common/graph.hpp). Positions returned are in the sorted
// order; `order()[pos]` is the input index. Thread safe for concurrent
// queries. Results are deterministic: the tree is built the same way from
// the same points.
class SpatialIndex {
 public:
  explicit SpatialIndex(std::span<const Vec3> points);
  ~SpatialIndex();
  SpatialIndex(const SpatialIndex&) = delete;
  SpatialIndex& operator=(const SpatialIndex&) = delete;

  [[nodiscard]] std::size_t size() const noexcept { return sorted_.size(); }
  [[nodiscard]] const std::vector<std::uint32_t>& order() const noexcept { return order_; }
  [[nodiscard]] std::span<const Vec3> sorted() const noexcept { return sorted_; }

  // The k nearest (the query's own point among them when it is one of the
  // points), nearest first; returns how many were found (min(k, n)).
  std::size_t knn(const Vec3& query, std::size_t k, std::uint32_t* positions, double* squared_distances) const;
  // Every point strictly closer than sqrt(radius_sq), in the tree's fixed
  // traversal order (not sorted): (position, squared distance).
  void within(const Vec3& query, double radius_sq, std::vector<std::pair<std::uint32_t, double>>& out) const;

 private:
  struct Tree;
  std::vector<std::uint32_t> order_;
  std::vector<Vec3> sorted_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace stage_internal
}  // namespace tb
