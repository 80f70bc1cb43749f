#include "methods/height/relative.hpp"

#include <optional>

namespace tb {

PlantHeight height_relative(std::span<const Vec3> plant) {
  PlantHeight h;
  h.top_z = plant_top_z(plant);
  h.height = h.top_z;  // z = 0 is the pot bottom (2.6.1)
  h.reference_points = plant.size();
  return h;
}

Method height_relative_method() {
  return make_method<HeightRelativeOptions>(
      {.id = "height.relative",
       .level = Level::Plant,
       .traits = {Trait::HeightRelative},
       .citation = {"lettuce-kinect", "2.6.1, Figure 7"},
       .summary = "greatest z of the plant: pot bottom (turntable, z = 0) to the plant's top"},
      [](const Sample& sample, const HeightRelativeOptions&) {
        Measurement out;
        std::optional<Sample> owned;
        const Sample& s = potted_plant(sample, false, owned, out.notes);
        const PlantHeight h = height_relative(s.cloud.points);
        out.values[Trait::HeightRelative] = h.height;
        out.details["top_z_m"] = h.top_z;
        out.details["plant_points"] = static_cast<double>(h.reference_points);
        return out;
      });
}

}  // namespace tb
