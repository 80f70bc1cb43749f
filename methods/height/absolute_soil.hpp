// height.absolute_soil: lettuce-kinect's absolute plant height from the
// soil (2.6.1, eq. 8), h_AS = h_R - h_S: the relative height h_R (the
// plant's greatest z, height.relative) minus h_S, the mean z of the soil
// points; no value when there are fewer than MinSoilPoints (Table 2) soil
// points. Trait height_absolute (the stem base taken at the soil surface).
// The frame is the turntable's: z up, z = 0 on the pot bottom.
//
// The plant is the sample's cloud and the soil its part "soil" once the
// stages have run (filter.hsi_plant, seg.pot_cone); a sample without those
// parts gets them run on a copy with their defaults, said in the notes
// (methods/common/potted_plant.hpp).
//
// Preconditions: z up; a non-empty plant; at least min_soil_points soil
// points. Throws tb::Error naming the count otherwise. Deterministic, O(n).
#pragma once

#include <span>

#include "core/geometry.hpp"
#include "methods/common/potted_plant.hpp"
#include "methods/method.hpp"

namespace tb {

struct HeightAbsoluteSoilOptions {
  int min_soil_points = 10;  // MinSoilPoints
  [[nodiscard]] static const OptionTable<HeightAbsoluteSoilOptions>& table();
};

[[nodiscard]] PlantHeight height_absolute_soil(std::span<const Vec3> plant, std::span<const Vec3> soil,
                                               const HeightAbsoluteSoilOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method height_absolute_soil_method();

}  // namespace tb
