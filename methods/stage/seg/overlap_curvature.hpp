// seg.overlap_curvature: mvs-ornamentals' removal of the points where leaves
// touch or overlap (II-F, III-C), the first of its two leaf segmentation
// stages after seg.stem_don (seg.region_growing is the second). Where leaves
// touch, the neighbourhood of a point spans two surfaces and is not flat.
// Per point (II-F): its k = 20 nearest neighbours, PCA, eigenvalues l1 >= l2
// >= l3, curvature s = l3 / (l1 + l2 + l3); points with curvature above 0.3
// are removed (III-C: "on all sample plants, we directly remove those points
// that have a curvature higher than 0.3"). The cloud keeps the rest; the
// removed points go to parts["overlap"], where seg.region_growing finds
// them.
//
// Where the paper is silent or unclear (ours):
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
//
// Implementation: one kNN table and a PCA per point
// (methods/stage/common/neighbourhood_pca.hpp). O(n log n + n k).
//
// Preconditions: finite points, at least k of them (the k nearest include
// the point). Throws tb::Error naming the value otherwise. Deterministic.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"

namespace tb {

inline constexpr const char* kPartOverlap = "overlap";  // the removed points

struct OverlapCurvatureOptions {
  int neighbours = 20;     // k, nearest points (the point included) of the PCA (mvs-ornamentals II-F)
  double threshold = 0.3;  // curvature above this: overlap (mvs-ornamentals III-C)
  bool normalized = true;  // compare 3 s (s's maximum 1/3 -> 1) instead of s (ours, see above)
  [[nodiscard]] static const OptionTable<OverlapCurvatureOptions>& table();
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

// The catalogue entry (methods/stage/catalogue.cpp).
[[nodiscard]] Stage seg_overlap_curvature_stage();

}  // namespace tb
