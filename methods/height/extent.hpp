// height.extent: corn-kinect's plant height ("Height measurement of corn",
// Fig. 10): the stalk turned along z, the pot removed, z_max - z_min of the
// plant. Trait height_extent.
//
// Where the paper is silent (ours):
//   the stalk direction: the first PCA axis of the stem part when the
//       sample has one (use_stem); else, with lower_height > 0, of the plant
//       points within lower_height of the lowest point; else (the default)
//       the sample's z, the turntable axis (on synthetic maize the lower
//       0.1 m is mostly leaf: its PCA axis leaned 5-15 degrees and the
//       extent was off by 3-12 %); "turned along z" is a projection on that
//       direction;
//   the pot: points within cut_height of the lowest point along the stalk
//       are dropped (0: the cloud is the plant already, the default);
//   the plant: the cloud and the stem part (with_stem): a stem
//       segmentation that takes the stem out of the cloud (seg.stem_ellipse,
//       seg.stem_don) leaves the leaves there, and the stalk's foot is the
//       plant's bottom (a part that is a subset of the cloud, as
//       seg.corn_leaf_cut's, changes nothing).
//
// Preconditions: z up; a non-empty plant. Throws tb::Error naming the value
// otherwise. Deterministic, O(n).
#pragma once

#include <cstddef>
#include <span>

#include "core/geometry.hpp"
#include "methods/method.hpp"

namespace tb {

struct HeightExtentOptions {
  bool use_stem = true;       // the stem part gives the stalk direction when present (ours)
  bool with_stem = true;      // the plant is the cloud and the stem part (ours)
  double lower_height = 0.0;  // m, > 0: else PCA of the plant points this close to the bottom; 0: z (ours)
  double cut_height = 0.0;    // m, drop points this close to the bottom along the stalk (the pot) (ours)
  [[nodiscard]] static const OptionTable<HeightExtentOptions>& table();
};

struct HeightExtentResult {
  double height = 0.0;           // m, the trait
  Vec3 stalk = Vec3::UnitZ();    // unit stalk direction, up
  double tilt_deg = 0.0;         // angle of the stalk from +z
  std::size_t kept = 0;          // points left after the pot cut
};

// `axis_points`: the points whose first PCA axis is the stalk (none: z).
[[nodiscard]] HeightExtentResult height_extent(std::span<const Vec3> plant, std::span<const Vec3> axis_points,
                                               const HeightExtentOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method height_extent_method();

}  // namespace tb
