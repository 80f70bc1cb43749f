// mvs-ornamentals' individual leaf segmentation (II-F, III-C), in two
// stages that follow seg.stem_don on the canopy:
//
// seg.overlap_curvature: where leaves touch or overlap, the neighbourhood
//   of a point spans two surfaces and is not flat. Per point (II-F): its
//   k = 20 nearest neighbours, PCA, eigenvalues l1 >= l2 >= l3, curvature
//   s = l3 / (l1 + l2 + l3); points with curvature above 0.3 are removed
//   (III-C: "on all sample plants, we directly remove those points that have
//   a curvature higher than 0.3"). The cloud keeps the rest; the removed
//   points go to parts["overlap"].
//
// seg.region_growing: region growing on the overlap-free canopy into leaves
//   (II-F, "point distance, the normal difference in angle, and curvature
//   difference between the seed point and the searching point", its ref.
//   [45]; corn-kinect's region growing, whose rule it states: start from the
//   point of smallest curvature, add a neighbour whose normal is within the
//   angle threshold of the seed's, and let it seed further growth only when
//   its curvature is also below the threshold). This is PCL's RegionGrowing:
//   points visited in increasing curvature; a region grows over each seed's
//   `neighbours` nearest points; a neighbour joins when the angle between
//   its normal and the current seed's (as lines: |cos|) is at most
//   `smoothness_deg`, and becomes a seed when its curvature is below
//   `curvature_threshold`; regions with fewer than `min_region` points are
//   dropped. Each kept region is a predicted leaf, parts leaf_001, leaf_002,
//   ... by decreasing size (ties: smallest point index first).
//
// Where the papers are silent or unclear (ours):
//   normalised curvature: III-C says overlap points "generally have a large
//       curvature value that lies in the interval of [0.4, 0.6]" and Fig. 5
//       shows "normalized curvature", but l3 / (l1 + l2 + l3) is at most 1/3:
//       the 0.3 must be on a normalised scale. We divide by the maximum 1/3,
//       as III-B does for the DoN (normalized = true, the default; removed
//       where s > 0.1); normalized = false compares s itself (removes only
//       near-isotropic neighbourhoods). The reading fits the paper's
//       interval: on the contact line, exactly, a fold of one leaf (two
//       half-planes at 90 deg) has s = 0.085 (normalised 0.26, kept), a leaf
//       resting on another at 90 deg (T) 0.132 (0.40, removed), two crossing
//       leaves (X) 0.25 (0.75, removed).
//   the k neighbours include the point itself (PCL's k search).
//   region growing parameters (neither paper prints them): normals and
//       curvature from the same k = 20 PCA as the overlap test; growth over
//       the 30 nearest points (PCL's default); smoothness 10 deg and seed
//       curvature 0.05 (raw s): MVS noise of 0.5 mm at 1 mm spacing tilts
//       k = 20 normals by several degrees (PCL's tutorial 3 deg fragments
//       leaves), and a flat noisy leaf has s ~ 0.02-0.05 while the points on
//       a crease between two leaves exceed it; min_region 100 points (a
//       leaf of the papers' plants has thousands). Measured on two touching
//       leaves (40-90 deg) every setting of 10/30 neighbours, 3/5/10 deg and
//       seed curvature 0.01/0.02/0.05 gives the two leaves at IoU >= 0.97;
//       on the synthetic Maranta chain (DoN 0.09) only seed curvature 0.05
//       grows leaves at all (MVS noise), and 10 deg with 30 neighbours finds
//       19 of 23 against 9 at 5 deg (DISABLED_ sweep in
//       tests/methods/stage_leaf_regions_test.cpp).
//   assigning back: the papers drop the overlap points (III-C). We give each
//       overlap point, and each point of a dropped small region, to the
//       region of its nearest region point when that is within
//       assign_radius (0.01 m; 0 = the papers' drop); the rest go to
//       parts["unsegmented"]. The cloud after seg.region_growing is the
//       canopy again: its input cloud plus parts["overlap"].
//
// Implementation: one nanoflann kNN table (TBB over points, Morton order),
// PCA per point, growth by a breadth-first queue (sequential: region
// growing depends on the visiting order); grow_leaf_regions_pcl runs PCL's
// NormalEstimation and RegionGrowing with the same parameters, the
// reference for tests and benchmarks. O(n log n + n k).
//
// Preconditions: finite points, at least k of them for the curvature (k
// nearest include the point). Throws tb::Error naming the stage and the
// value otherwise. Deterministic.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace tb {

class StageCatalogue;

inline constexpr const char* kPartOverlap = "overlap";          // seg.overlap_curvature's removed points
inline constexpr const char* kPartUnsegmented = "unsegmented";  // canopy points seg.region_growing put in no leaf

struct OverlapCurvatureOptions {
  int neighbours = 20;     // k, nearest points (the point included) of the PCA, [3, 1000] (mvs-ornamentals II-F)
  double threshold = 0.3;  // curvature above this: overlap, (0, 1] (mvs-ornamentals III-C)
  bool normalized = true;  // compare 3 s (s's maximum 1/3 -> 1) instead of s (ours, see above)
};

struct OverlapCurvatureResult {
  std::vector<std::size_t> kept;     // ascending indices
  std::vector<std::size_t> overlap;  // ascending indices, curvature above the threshold
  std::vector<float> curvature;      // per point, as compared (normalised when the options say)
};

// s = l3 / (l1 + l2 + l3) of the k nearest points (the point included) of
// every point, times 3 when `normalized`. Throws tb::Error naming `who`
// when k < 3 or there are fewer than k points.
[[nodiscard]] std::vector<float> point_curvature(std::span<const Vec3> points, int k, bool normalized,
                                                 const std::string& who);

[[nodiscard]] OverlapCurvatureResult remove_overlap_curvature(std::span<const Vec3> points,
                                                              const OverlapCurvatureOptions& options = {});

struct RegionGrowingOptions {
  int normal_neighbours = 20;        // k of the normals' and curvature's PCA, [3, 1000] (ours: II-F's k)
  int neighbours = 30;               // growth neighbourhood, [1, 1000] (ours: PCL's default)
  double smoothness_deg = 10.0;      // largest angle between a seed's and a neighbour's normal, (0, 90] (ours)
  double curvature_threshold = 0.05; // raw s below which a member seeds further growth, (0, 1] (ours)
  int min_region = 100;              // regions with fewer points are dropped, [1, 1e9] (ours)
  double assign_radius = 0.01;       // m, overlap and dropped points join the nearest region within this; 0 = drop, [0, 1] (ours)
};

// Regions as index lists into the points, by decreasing size (ties:
// smallest first index). Points in no kept region are in `unassigned`,
// ascending.
struct LeafRegions {
  std::vector<std::vector<std::size_t>> regions;  // each ascending
  std::vector<std::size_t> unassigned;
};

// Region growing (PCL RegionGrowing semantics, see above), ours.
[[nodiscard]] LeafRegions grow_leaf_regions(std::span<const Vec3> points, const RegionGrowingOptions& options = {});

// The same with PCL's NormalEstimation (k search) and RegionGrowing.
[[nodiscard]] LeafRegions grow_leaf_regions_pcl(std::span<const Vec3> points,
                                                const RegionGrowingOptions& options = {});

// For every query point, the index of the region holding the nearest
// region point when it is closer than `radius` (m), else -1. `regions`
// index into `points`.
[[nodiscard]] std::vector<int> nearest_region(std::span<const Vec3> points, const LeafRegions& regions,
                                              std::span<const Vec3> queries, double radius);

void register_seg_overlap_curvature(StageCatalogue& registry);
void register_seg_region_growing(StageCatalogue& registry);

}  // namespace tb
