// seg.region_growing: mvs-ornamentals' individual leaf segmentation (II-F,
// III-C), the second of its two leaf stages after seg.stem_don: region
// growing on the overlap-free canopy (seg.overlap_curvature) into leaves
// (II-F, "point distance, the normal difference in angle, and curvature
// difference between the seed point and the searching point", its ref.
// [45]; corn-kinect's region growing, whose rule it states: start from the
// point of smallest curvature, add a neighbour whose normal is within the
// angle threshold of the seed's, and let it seed further growth only when
// its curvature is also below the threshold). This is PCL's RegionGrowing:
// points visited in increasing curvature; a region grows over each seed's
// `neighbours` nearest points; a neighbour joins when the angle between its
// normal and the current seed's (as lines: |cos|) is at most
// `smoothness_deg`, and becomes a seed when its curvature is below
// `curvature_threshold`; regions with fewer than `min_region` points are
// dropped. Each kept region is a predicted leaf, parts leaf_001, leaf_002,
// ... by decreasing size (ties: smallest point index first).
//
// Where the papers are silent (ours):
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
//       tests/methods/stage/seg/region_growing_test.cpp).
//   assigning back: the papers drop the overlap points (III-C). We give each
//       overlap point, and each point of a dropped small region, to the
//       region of its nearest region point when that is within
//       assign_radius (0.01 m; 0 = the papers' drop); the rest go to
//       parts["unsegmented"]. The cloud after seg.region_growing is the
//       canopy again: its input cloud plus parts["overlap"].
//
// Implementation: one kNN table and a PCA per point
// (methods/stage/common/neighbourhood_pca.hpp), growth by a breadth-first
// queue (sequential: region growing depends on the visiting order);
// grow_leaf_regions_pcl runs PCL's NormalEstimation and RegionGrowing with
// the same parameters, the reference for tests and benchmarks. O(n log n +
// n k).
//
// Preconditions: finite points, at least max(normal_neighbours, neighbours)
// of them. Throws tb::Error naming the value otherwise. Deterministic.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"

namespace tb {

inline constexpr const char* kPartUnsegmented = "unsegmented";  // canopy points put in no leaf

struct RegionGrowingOptions {
  int normal_neighbours = 20;         // k of the normals' and curvature's PCA
  int neighbours = 30;                // growth neighbourhood
  double smoothness_deg = 10.0;       // largest angle between a seed's and a neighbour's normal
  double curvature_threshold = 0.05;  // raw s below which a member seeds further growth
  int min_region = 100;               // regions with fewer points are dropped
  double assign_radius = 0.01;        // m, overlap and dropped points join the nearest region within this; 0 = drop
  [[nodiscard]] static const OptionTable<RegionGrowingOptions>& table();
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

// The catalogue entry (methods/stage/catalogue.cpp).
[[nodiscard]] Stage seg_region_growing_stage();

}  // namespace tb
