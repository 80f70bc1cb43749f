#include "methods/height/lettuce_height.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <optional>

#include "core/error.hpp"
#include "methods/method.hpp"
#include "methods/stage.hpp"
#include "methods/stage/filter/hsi_plant.hpp"
#include "methods/stage/seg/pot_cone.hpp"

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

namespace {

const OptionBinder<HeightAbsoluteSoilOptions>& soil_binder() {
  static const OptionBinder<HeightAbsoluteSoilOptions> b = [] {
    OptionBinder<HeightAbsoluteSoilOptions> o;
    o.option("min_soil_points", &HeightAbsoluteSoilOptions::min_soil_points, 1, 1e9, "count",
             "MinSoilPoints: fewer soil points give no soil height", "lettuce-kinect 2.6.1, Table 2");
    return o;
  }();
  return b;
}

bool segmented(const Sample& s) {
  return s.parts.count(kPartNonPlant) || s.parts.count(kPartSoil) || s.parts.count(kPartInPotPlant);
}

void run_stage(Sample& sample, const char* method, const char* stage, std::vector<std::string>& notes) {
  try {
    const StageReport report = apply_stage(builtin_stages().get(stage), sample, StageCall{});
    notes.push_back(fmt::format("no {} parts: ran {} with its defaults", stage, stage));
    notes.insert(notes.end(), report.notes.begin(), report.notes.end());
  } catch (const Error& e) {
    throw Error(e.kind(), fmt::format("{}: running {} on the scan: {}", method, stage, e.what()));
  }
}

// The sample with the parts a height needs: `sample` itself when its stages
// have run, else a copy in `owned` with the missing stages applied.
const Sample& prepared(const Sample& sample, const char* method, bool needs_pot, std::optional<Sample>& owned,
                       std::vector<std::string>& notes) {
  if ((sample.frame.up - Vec3::UnitZ()).norm() > 1e-9)
    fail(fmt::format("{}: needs the turntable frame, z up with the pot bottom at z = 0; the sample's up is ({}, {}, {})",
                     method, sample.frame.up.x(), sample.frame.up.y(), sample.frame.up.z()));
  const bool split = segmented(sample);
  const bool pot = sample.parts.count(kPartSoil) && sample.parts.count(kPartInPotPlant);
  if (split && (!needs_pot || pot)) {
    notes.push_back("plant and parts from the sample's stages");
    return sample;
  }
  if (!split && !sample.cloud.has_colors()) {
    if (!needs_pot) {
      notes.push_back("no parts and no colours: the whole cloud taken as the plant");
      return sample;
    }
    fail(fmt::format("{}: the sample has no '{}' and '{}' parts and its cloud no colours, so filter.hsi_plant cannot "
                     "separate the plant from the pot and soil",
                     method, kPartSoil, kPartInPotPlant));
  }
  owned = sample;
  if (!split) run_stage(*owned, method, "filter.hsi_plant", notes);
  if (needs_pot) {
    if (!owned->parts.count(kPartNonPlant))
      fail(fmt::format("{}: the sample has a plant but no '{}' part for seg.pot_cone", method, kPartNonPlant));
    run_stage(*owned, method, "seg.pot_cone", notes);
  }
  return *owned;
}

const PointCloud& part(const Sample& s, const char* name, const char* method) {
  const auto it = s.parts.find(name);
  if (it == s.parts.end()) fail(fmt::format("{}: the sample has no '{}' part", method, name));
  return it->second;
}

Method height_method(const char* id, Trait trait, const char* section, const char* summary) {
  Method m;
  m.id = id;
  m.level = Level::Plant;
  m.traits = {trait};
  m.citation = {"lettuce-kinect", section};
  m.summary = summary;
  return m;
}

}  // namespace

void register_height_lettuce(MethodCatalogue& registry) {
  {
    Method m = height_method("height.relative", Trait::HeightRelative, "2.6.1, Figure 7",
                             "greatest z of the plant: pot bottom (turntable, z = 0) to the plant's top");
    m.measure = [](const Sample& sample, const MethodCall& call) {
      check_known_keys({}, call.settings);
      Measurement out;
      std::optional<Sample> owned;
      const Sample& s = prepared(sample, "height.relative", false, owned, out.notes);
      const LettuceHeight h = height_relative(s.cloud.points);
      out.values[Trait::HeightRelative] = h.height;
      out.notes.push_back(fmt::format("top z {:.4f} m of {} plant points", h.top_z, h.reference_points));
      return out;
    };
    registry.add(std::move(m));
  }
  {
    Method m = height_method("height.absolute_soil", Trait::HeightAbsolute, "2.6.1, eq. 8",
                             "relative height minus the mean z of the soil points (none below MinSoilPoints)");
    m.options = soil_binder().specs();
    m.measure = [](const Sample& sample, const MethodCall& call) {
      const auto o = soil_binder().apply("height.absolute_soil", call.settings);
      Measurement out;
      std::optional<Sample> owned;
      const Sample& s = prepared(sample, "height.absolute_soil", true, owned, out.notes);
      const LettuceHeight h = height_absolute_soil(s.cloud.points, part(s, kPartSoil, "height.absolute_soil").points, o);
      out.values[Trait::HeightAbsolute] = h.height;
      out.notes.push_back(fmt::format("top z {:.4f} m, soil mean z {:.4f} m of {} soil points", h.top_z, h.reference_z,
                                      h.reference_points));
      return out;
    };
    registry.add(std::move(m));
  }
  {
    Method m = height_method("height.absolute_plant_bottom", Trait::HeightAbsolute, "2.6.1, eq. 9",
                             "relative height minus the least z of the in-pot plant points");
    m.measure = [](const Sample& sample, const MethodCall& call) {
      check_known_keys({}, call.settings);
      Measurement out;
      std::optional<Sample> owned;
      const Sample& s = prepared(sample, "height.absolute_plant_bottom", true, owned, out.notes);
      const LettuceHeight h =
          height_absolute_plant_bottom(s.cloud.points, part(s, kPartInPotPlant, "height.absolute_plant_bottom").points);
      out.values[Trait::HeightAbsolute] = h.height;
      out.notes.push_back(fmt::format("top z {:.4f} m, in-pot plant bottom z {:.4f} m of {} points", h.top_z,
                                      h.reference_z, h.reference_points));
      return out;
    };
    registry.add(std::move(m));
  }
}

}  // namespace tb
