#include "methods/height/lettuce_height.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"

namespace tb {
namespace {

double top_of(std::span<const Vec3> plant, const char* id) {
  if (plant.empty()) fail(fmt::format("{}: the plant cloud is empty", id));
  double top = plant[0].z();
  for (const auto& p : plant) top = std::max(top, p.z());
  if (!std::isfinite(top)) fail(fmt::format("{}: the plant's greatest z is {}", id, top));
  return top;
}

}  // namespace

LettuceHeight height_relative(std::span<const Vec3> plant) {
  LettuceHeight h;
  h.top_z = top_of(plant, "height.relative");
  h.height = h.top_z;  // z = 0 is the pot bottom (2.6.1)
  h.reference_points = plant.size();
  return h;
}

LettuceHeight height_absolute_soil(std::span<const Vec3> plant, std::span<const Vec3> soil,
                                   const HeightAbsoluteSoilOptions& options) {
  constexpr const char* kId = "height.absolute_soil";
  if (options.min_soil_points < 1)
    fail(fmt::format("{}: min_soil_points must be >= 1, got {}", kId, options.min_soil_points));
  if (soil.size() < static_cast<std::size_t>(options.min_soil_points))
    fail(fmt::format("{}: {} soil points, fewer than MinSoilPoints = {}: no soil height (lettuce-kinect 2.6.1)", kId,
                     soil.size(), options.min_soil_points));
  LettuceHeight h;
  h.top_z = top_of(plant, kId);
  double sum = 0.0;
  for (const auto& p : soil) sum += p.z();
  h.reference_z = sum / static_cast<double>(soil.size());
  h.reference_points = soil.size();
  h.height = h.top_z - h.reference_z;  // eq. 8
  return h;
}

LettuceHeight height_absolute_plant_bottom(std::span<const Vec3> plant, std::span<const Vec3> in_pot_plant) {
  constexpr const char* kId = "height.absolute_plant_bottom";
  if (in_pot_plant.empty()) fail(fmt::format("{}: no in-pot plant points: no plant bottom (eq. 9)", kId));
  LettuceHeight h;
  h.top_z = top_of(plant, kId);
  double bottom = in_pot_plant[0].z();
  for (const auto& p : in_pot_plant) bottom = std::min(bottom, p.z());
  h.reference_z = bottom;
  h.reference_points = in_pot_plant.size();
  h.height = h.top_z - h.reference_z;  // eq. 9
  return h;
}

}  // namespace tb
