// The point sets the plant heights of lettuce-kinect 2.6.1 (eq. 8-9) are
// read from, shared by height.relative, height.absolute_soil and
// height.absolute_plant_bottom: the plant, the soil and the in-pot plant of
// a potted plant on a turntable (z up, z = 0 on the turntable surface,
// which is the pot bottom), as its segmentation stages leave them
// (filter.hsi_plant: the plant and "non_plant"; seg.pot_cone: "soil" and
// "in_pot_plant").
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/sample.hpp"

namespace tb {

// A height of the plant's top above a reference.
struct PlantHeight {
  double height = 0.0;        // m, the trait value
  double top_z = 0.0;         // m, h_R: the plant's greatest z
  double reference_z = 0.0;   // m, what is subtracted: 0 (pot bottom), h_S or h_P
  std::size_t reference_points = 0;  // points behind reference_z (plant, soil or in-pot plant)
};

// The plant's greatest z. Throws tb::Error when the plant is empty or that
// z is not finite.
[[nodiscard]] double plant_top_z(std::span<const Vec3> plant);

// The sample with the parts a height needs: `sample` itself when its stages
// have run (a part "non_plant", "soil" or "in_pot_plant" present; with
// `needs_pot`, "soil" and "in_pot_plant" both), else a copy in `owned`
// with filter.hsi_plant and (with `needs_pot`) seg.pot_cone applied with
// their defaults, said in `notes`. Without parts or colours, the whole
// cloud is the plant when the pot is not needed. Throws tb::Error when the
// frame is not z up, when the stages cannot run, or when one fails (its
// message inside).
[[nodiscard]] const Sample& potted_plant(const Sample& sample, bool needs_pot, std::optional<Sample>& owned,
                                         std::vector<std::string>& notes);

// The part `name` of the sample; throws tb::Error when there is none.
[[nodiscard]] const PointCloud& potted_plant_part(const Sample& sample, const char* name);

}  // namespace tb
