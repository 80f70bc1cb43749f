// height.absolute_plant_bottom: lettuce-kinect's absolute plant height from
// the plant's bottom (2.6.1, eq. 9), h_AP = h_R - h_P: the relative height
// h_R (the plant's greatest z, height.relative) minus h_P, the least z of
// the in-pot plant points (the outer leaves may hang lower than the stem
// base, hence in-pot only). Trait height_absolute. The frame is the
// turntable's: z up, z = 0 on the pot bottom.
//
// The plant is the sample's cloud and the in-pot plant its part
// "in_pot_plant" once the stages have run (filter.hsi_plant, seg.pot_cone);
// a sample without those parts gets them run on a copy with their
// defaults, said in the notes (methods/common/potted_plant.hpp).
//
// Preconditions: z up; a non-empty plant; at least one in-pot plant point.
// Throws tb::Error otherwise. Deterministic, O(n).
#pragma once

#include <span>

#include "core/geometry.hpp"
#include "methods/common/potted_plant.hpp"
#include "methods/method.hpp"

namespace tb {

using HeightAbsolutePlantBottomOptions = NoOptions;  // the paper's method has no parameters

[[nodiscard]] PlantHeight height_absolute_plant_bottom(std::span<const Vec3> plant,
                                                       std::span<const Vec3> in_pot_plant);

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method height_absolute_plant_bottom_method();

}  // namespace tb
