// height.relative: lettuce-kinect's relative plant height (2.6.1, Figure
// 7), h_R = the greatest z of the (denoised) plant: pot bottom to the
// plant's top, in the turntable frame (z up, z = 0 on the turntable
// surface, which is the pot bottom). Trait height_relative.
//
// The plant is the sample's cloud once a stage has segmented it (a part
// "non_plant", "soil" or "in_pot_plant" present); a sample without those
// parts (a raw scene scan) gets filter.hsi_plant run on a copy with its
// defaults, said in the notes; an uncoloured cloud without parts is taken
// as the plant, and the notes say so (methods/common/potted_plant.hpp).
//
// Preconditions: z up; a non-empty plant. Throws tb::Error naming the value
// otherwise. Deterministic, O(n).
#pragma once

#include <span>

#include "core/geometry.hpp"
#include "methods/common/potted_plant.hpp"
#include "methods/method.hpp"

namespace tb {

using HeightRelativeOptions = NoOptions;  // the paper's method has no parameters

[[nodiscard]] PlantHeight height_relative(std::span<const Vec3> plant);

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method height_relative_method();

}  // namespace tb
