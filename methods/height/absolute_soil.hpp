// Plant heights of lettuce-kinect 2.6.1 (Figure 7, eq. 8-9), from the point
// sets that its segmentation stages separate (filter.hsi_plant: the plant;
// seg.pot_cone: soil and in-pot plant). The frame is the turntable's: z up,
// z = 0 on the turntable surface, which is the pot bottom.
//
//   height.relative              h_R  = max z of the (denoised) plant: pot
//                                       bottom to the plant's top; trait
//                                       height_relative.
//   height.absolute_soil         h_AS = h_R - h_S (eq. 8), h_S the mean z
//                                       of the soil points; no value when
//                                       there are fewer than MinSoilPoints
//                                       (10, Table 2) soil points; trait
//                                       height_absolute (stem base taken at
//                                       the soil surface).
//   height.absolute_plant_bottom h_AP = h_R - h_P (eq. 9), h_P the least z
//                                       of the in-pot plant points (the
//                                       outer leaves may hang lower than the
//                                       stem base, hence in-pot only); trait
//                                       height_absolute.
//
// Preconditions: a non-empty plant; for eq. 8 at least min_soil_points soil
// points, for eq. 9 at least one in-pot plant point. Throws tb::Error naming
// the method and the count otherwise. Deterministic, O(n).
//
#pragma once

#include <cstddef>
#include <span>

#include "core/geometry.hpp"

namespace tb {

class MethodCatalogue;

struct HeightAbsoluteSoilOptions {
  int min_soil_points = 10;  // MinSoilPoints, fewest soil points for eq. 8, [1, 1e9] (lettuce-kinect 2.6.1, Table 2)
};

struct LettuceHeight {
  double height = 0.0;        // m, the trait value
  double top_z = 0.0;         // m, h_R: the plant's greatest z
  double reference_z = 0.0;   // m, what is subtracted: 0 (pot bottom), h_S or h_P
  std::size_t reference_points = 0;  // points behind reference_z (plant, soil or in-pot plant)
};

[[nodiscard]] LettuceHeight height_relative(std::span<const Vec3> plant);
[[nodiscard]] LettuceHeight height_absolute_soil(std::span<const Vec3> plant, std::span<const Vec3> soil,
                                                 const HeightAbsoluteSoilOptions& options = {});
[[nodiscard]] LettuceHeight height_absolute_plant_bottom(std::span<const Vec3> plant,
                                                         std::span<const Vec3> in_pot_plant);

// height.relative, height.absolute_soil, height.absolute_plant_bottom. The
// plant is the sample's cloud once a stage has segmented it (a part
// "non_plant", "soil" or "in_pot_plant" present), soil and in-pot plant its
// parts "soil" and "in_pot_plant". A sample without those parts (a raw
// scene scan) gets filter.hsi_plant and, for the absolute heights,
// seg.pot_cone run on a copy with their defaults, said in the notes;
// height.relative on an uncoloured cloud without parts takes the whole
// cloud as the plant, and says so. The frame must be z up.
void register_height_lettuce(MethodCatalogue& registry);

}  // namespace tb
