#include "methods/height/absolute_soil.hpp"

#include <fmt/format.h>
#include <optional>

#include "core/error.hpp"
#include "methods/stage/seg/pot_cone.hpp"

namespace tb {

const OptionTable<HeightAbsoluteSoilOptions>& HeightAbsoluteSoilOptions::table() {
  using O = HeightAbsoluteSoilOptions;
  static const auto t = OptionTable<O>().option("min_soil_points", &O::min_soil_points, Range::closed(1, 1e9), "count",
                                                "MinSoilPoints: fewer soil points give no soil height",
                                                "lettuce-kinect 2.6.1, Table 2");
  return t;
}

PlantHeight height_absolute_soil(std::span<const Vec3> plant, std::span<const Vec3> soil,
                                 const HeightAbsoluteSoilOptions& options) {
  HeightAbsoluteSoilOptions::table().check(options);
  if (soil.size() < static_cast<std::size_t>(options.min_soil_points))
    fail(fmt::format("{} soil points, fewer than MinSoilPoints = {}: no soil height (lettuce-kinect 2.6.1)",
                     soil.size(), options.min_soil_points));
  PlantHeight h;
  h.top_z = plant_top_z(plant);
  double sum = 0.0;
  for (const auto& p : soil) sum += p.z();
  h.reference_z = sum / static_cast<double>(soil.size());
  h.reference_points = soil.size();
  h.height = h.top_z - h.reference_z;  // eq. 8
  return h;
}

Method height_absolute_soil_method() {
  return make_method<HeightAbsoluteSoilOptions>(
      {.id = "height.absolute_soil",
       .level = Level::Plant,
       .traits = {Trait::HeightAbsolute},
       .citation = {"lettuce-kinect", "2.6.1, eq. 8"},
       .summary = "relative height minus the mean z of the soil points (none below MinSoilPoints)"},
      [](const Sample& sample, const HeightAbsoluteSoilOptions& o) {
        Measurement out;
        std::optional<Sample> owned;
        const Sample& s = potted_plant(sample, true, owned, out.notes);
        const PlantHeight h = height_absolute_soil(s.cloud.points, potted_plant_part(s, kPartSoil).points, o);
        out.values[Trait::HeightAbsolute] = h.height;
        out.details["top_z_m"] = h.top_z;
        out.details["soil_z_m"] = h.reference_z;
        out.details["soil_points"] = static_cast<double>(h.reference_points);
        return out;
      });
}

}  // namespace tb
