// filter.box: a pass-through box (mvs-ornamentals II-D: "a spatial region
// filter that only keeps the points inside a 0.5 x 0.5 x 0.5 m cube defined
// in our plant coordinate system"; corn-kinect "direct filtering" of the
// background). Keeps x_min <= x <= x_max and the same for y, z (closed, like
// PCL's PassThrough and CropBox), in the sample's frame. Ours: the paper
// does not say where its cube sits, so the default box is infinite (keeps
// every point) and a pipeline sets the cube, e.g. x, y in [-0.25, 0.25],
// z in [z_rim, z_rim + 0.5] m. The kept points (with their colours, normals
// and labels) become the cloud; the removed ones go to parts["outside_box"].
//
// Throws tb::Error naming the value on an empty box (a minimum above its
// maximum, or NaN). Deterministic; O(n).
#pragma once

#include <limits>
#include <span>

#include "core/geometry.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"
#include "methods/stage/common/filter_split.hpp"

namespace tb {

inline constexpr const char* kPartOutsideBox = "outside_box";

struct BoxFilterOptions {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double x_min = -kInf, x_max = kInf;  // m, closed bounds in the sample's frame
  double y_min = -kInf, y_max = kInf;
  double z_min = -kInf, z_max = kInf;
  [[nodiscard]] static const OptionTable<BoxFilterOptions>& table();
};

[[nodiscard]] FilterSplit box_filter(std::span<const Vec3> points, const BoxFilterOptions& options = {});

// The catalogue entry (methods/stage/catalogue.cpp).
[[nodiscard]] Stage filter_box_stage();

}  // namespace tb
