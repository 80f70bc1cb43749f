// height.stem: corn-tof's stem height (2.4.1), h3 = MINIMUM-Y-VALUE(P_{N_l
// - 1}) - y0: the lowest point of the second leaf from the top minus the
// stem base; the leaves sorted by their lowest point (the paper's y is
// vertical, here z), the top leaf being the one whose lowest point is
// highest. y0 is "the bottom-most point in the point cloud" (the plant,
// pot removed): the default. Trait stem_height.
//
// Where the paper is silent (ours): the predicted leaves are the sample's
// parts "leaf_001".. (a leaf segmentation stage, e.g. seg.corn_leaf_cut);
// a sample without them is refused unless use_labels = true, which takes
// the true organ labels of a synthetic cloud instead (a test of the
// measurement apart from the segmentation; methods/common/plant_organs.hpp);
// base_from_stem = true takes y0 from the stem part's lowest point instead
// of the cloud's (a drooping leaf tip can hang below the stem base).
//
// Preconditions: z up; at least two leaves. Throws tb::Error naming the
// value otherwise. Deterministic, O(n).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "methods/method.hpp"

namespace tb {

struct StemHeightOptions {
  bool use_labels = false;      // no leaf parts: take the true organ labels (ours)
  bool base_from_stem = false;  // y0 = lowest stem-part point instead of the cloud's (ours)
  [[nodiscard]] static const OptionTable<StemHeightOptions>& table();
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

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method height_stem_method();

}  // namespace tb
