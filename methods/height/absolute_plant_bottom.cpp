#include "methods/height/absolute_plant_bottom.hpp"

#include <algorithm>
#include <optional>

#include "core/error.hpp"
#include "methods/stage/seg/pot_cone.hpp"

namespace tb {

PlantHeight height_absolute_plant_bottom(std::span<const Vec3> plant, std::span<const Vec3> in_pot_plant) {
  if (in_pot_plant.empty()) fail("no in-pot plant points: no plant bottom (eq. 9)");
  PlantHeight h;
  h.top_z = plant_top_z(plant);
  double bottom = in_pot_plant[0].z();
  for (const auto& p : in_pot_plant) bottom = std::min(bottom, p.z());
  h.reference_z = bottom;
  h.reference_points = in_pot_plant.size();
  h.height = h.top_z - h.reference_z;  // eq. 9
  return h;
}

Method height_absolute_plant_bottom_method() {
  return make_method<HeightAbsolutePlantBottomOptions>(
      {.id = "height.absolute_plant_bottom",
       .level = Level::Plant,
       .traits = {Trait::HeightAbsolute},
       .citation = {"lettuce-kinect", "2.6.1, eq. 9"},
       .summary = "relative height minus the least z of the in-pot plant points"},
      [](const Sample& sample, const HeightAbsolutePlantBottomOptions&) {
        Measurement out;
        std::optional<Sample> owned;
        const Sample& s = potted_plant(sample, true, owned, out.notes);
        const PlantHeight h =
            height_absolute_plant_bottom(s.cloud.points, potted_plant_part(s, kPartInPotPlant).points);
        out.values[Trait::HeightAbsolute] = h.height;
        out.details["top_z_m"] = h.top_z;
        out.details["bottom_z_m"] = h.reference_z;
        out.details["in_pot_points"] = static_cast<double>(h.reference_points);
        return out;
      });
}

}  // namespace tb
