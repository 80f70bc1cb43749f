// Plant heights of the two maize papers.
//
//   height.stem    corn-tof 2.4.1: h3 = MINIMUM-Y-VALUE(P_{N_l - 1}) - y0,
//                  the lowest point of the second leaf from the top minus
//                  the stem base; the leaves sorted by their lowest point
//                  (the paper's y is vertical, here z), the top leaf being
//                  the one whose lowest point is highest. y0 is "the
//                  bottom-most point in the point cloud" (the plant, pot
//                  removed): the default. Trait stem_height.
//   height.extent  corn-kinect, "Height measurement of corn": the stalk
//                  turned along z, the pot removed, z_max - z_min of the
//                  plant. Trait height_extent.
//
// Where the papers are silent (ours):
//   height.stem reads the predicted leaves from the sample's parts
//       "leaf_001".. (a leaf segmentation stage, e.g. seg.corn_leaf_cut)
//       and refuses a sample without them, unless use_labels = true, which
//       takes the true organ labels of a synthetic cloud instead (a test of
//       the measurement apart from the segmentation); base_from_stem = true
//       takes y0 from the stem part's lowest point instead of the cloud's
//       (a drooping leaf tip can hang below the stem base).
//   height.extent's stalk direction: the first PCA axis of the stem part
//       when the sample has one (use_stem); else, with lower_height > 0,
//       of the plant points within lower_height of the lowest point; else
//       (the default) the sample's z, the turntable axis (on synthetic
//       maize the lower 0.1 m is mostly leaf: its PCA axis leaned 5-15
//       degrees and the extent was off by 3-12 %); "turned along z" is a
//       projection on that direction; the
//       pot: points within cut_height of the lowest point along the stalk
//       are dropped (0: the cloud is the plant already, the default);
//   height.extent's plant: the cloud and the stem part (with_stem): a stem
//       segmentation that takes the stem out of the cloud (seg.stem_ellipse,
//       seg.stem_don) leaves the leaves there, and the stalk's foot is the
//       plant's bottom (a part that is a subset of the cloud, as
//       seg.corn_leaf_cut's, changes nothing).
//
// Preconditions: z up; height.stem at least two leaves. Throws tb::Error
// naming the method and the value otherwise. Deterministic, O(n).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/geometry.hpp"

namespace tb {

class MethodCatalogue;

struct StemHeightOptions {
  bool use_labels = false;      // no leaf parts: take the true organ labels (ours)
  bool base_from_stem = false;  // y0 = lowest stem-part point instead of the cloud's (ours)
};

struct StemHeightResult {
  double height = 0.0;         // m, the trait
  double leaf_bottom_z = 0.0;  // m, lowest point of the second leaf from the top
  double base_z = 0.0;         // m, y0
  std::size_t leaves = 0;      // N_l
  std::size_t leaf = 0;        // index (into the given leaves) of the second from the top
};

// `leaves`: the leaf point sets in any order; `base`: the points y0 is the
// lowest of (the plant, or the stem).
[[nodiscard]] StemHeightResult height_stem(const std::vector<std::span<const Vec3>>& leaves,
                                           std::span<const Vec3> base);

struct HeightExtentOptions {
  bool use_stem = true;       // the stem part gives the stalk direction when present (ours)
  bool with_stem = true;      // the plant is the cloud and the stem part (ours)
  double lower_height = 0.0;  // m, > 0: else PCA of the plant points this close to the bottom; 0: z, [0, 100] (ours)
  double cut_height = 0.0;    // m, drop points this close to the bottom along the stalk (the pot), [0, 100] (ours)
};

struct HeightExtentResult {
  double height = 0.0;           // m, the trait
  Vec3 stalk = Vec3::UnitZ();    // unit stalk direction, up
  double tilt_deg = 0.0;         // angle of the stalk from +z
  std::size_t kept = 0;          // points left after the pot cut
};

// `axis_points`: the points whose first PCA axis is the stalk.
[[nodiscard]] HeightExtentResult height_extent(std::span<const Vec3> plant, std::span<const Vec3> axis_points,
                                               const HeightExtentOptions& options = {});

// height.stem and height.extent (plant level).
void register_height_corn(MethodCatalogue& registry);

}  // namespace tb
