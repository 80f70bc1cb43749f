// The stem axis a leaf angle is measured against (corn-tof 2.4.3: the
// centre line L of the stem model), shared by angle.ransac_plane and
// angle.skeleton: from the leaf sample's part "stem_axis" (the slice-ellipse
// centres, kPartStemAxis) when there is one, else from its part "stem"
// (ours), and the leaf's junction with it.
#pragma once

#include <cstddef>
#include <span>
#include <string>

#include "core/geometry.hpp"
#include "core/sample.hpp"
#include "methods/common/line.hpp"
#include "methods/options.hpp"

namespace tb {

// How a leaf method finds the stem axis; a base of its options struct, the
// table include()d.
struct StemAxisOptions {
  double stem_window = 0.05;  // m, 0 = all stem points (ours)
  bool centre_line = true;    // the stem centre line L when the sample has it (corn-tof 2.4.3)
  [[nodiscard]] static const OptionTable<StemAxisOptions>& table();
};

// The leaf's junction with the stem: the index of the leaf point nearest
// the axis (the first of equals; 0 for an empty leaf).
[[nodiscard]] std::size_t leaf_junction(std::span<const Vec3> leaf, const Line3& axis);

// The PCA line of `stem` (ours; corn-tof 2.4.3 uses the centre line L of
// its stem cylinder); with window > 0, refitted to the stem points within
// `window` along it of the leaf's junction with it, when at least 10 of
// them are there. Throws tb::Error naming `method` with fewer than 3 stem
// points.
[[nodiscard]] Line3 stem_axis_near_leaf(std::span<const Vec3> stem, std::span<const Vec3> leaf, double window,
                                        const Vec3& up, const std::string& method);

// The stem axis of a leaf sample: with `centre_line` and a part
// "stem_axis" of at least 2 distinct points, their PCA line (the line
// through both when there are 2), which is the paper's L (2.4.3); else
// stem_axis_near_leaf of the part "stem" with stem_window. `source` (when
// not null) receives which one was used. Throws tb::Error naming `method`
// when the sample has neither.
[[nodiscard]] Line3 leaf_stem_axis(const Sample& leaf, const StemAxisOptions& options, const std::string& method,
                                   std::string* source = nullptr);

}  // namespace tb
