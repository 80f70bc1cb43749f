#include "methods/common/potted_plant.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "methods/common/vertical.hpp"
#include "methods/stage.hpp"
#include "methods/stage/filter/hsi_plant.hpp"
#include "methods/stage/seg/pot_cone.hpp"

namespace tb {
namespace {

bool segmented(const Sample& s) {
  return s.parts.count(kPartNonPlant) || s.parts.count(kPartSoil) || s.parts.count(kPartInPotPlant);
}

void run_stage(Sample& sample, const char* stage, std::vector<std::string>& notes) {
  try {
    const StageReport report = apply_stage(builtin_stages().get(stage), sample, StageCall{});
    notes.push_back(fmt::format("no {} parts: ran {} with its defaults", stage, stage));
    notes.insert(notes.end(), report.notes.begin(), report.notes.end());
  } catch (const Error& e) {
    throw Error(e.kind(), fmt::format("running {} on the scan: {}", stage, e.what()));
  }
}

}  // namespace

double plant_top_z(std::span<const Vec3> plant) {
  if (plant.empty()) fail("the plant cloud is empty");
  double top = plant[0].z();
  for (const auto& p : plant) top = std::max(top, p.z());
  if (!std::isfinite(top)) fail(fmt::format("the plant's greatest z is {}", top));
  return top;
}

const Sample& potted_plant(const Sample& sample, bool needs_pot, std::optional<Sample>& owned,
                           std::vector<std::string>& notes) {
  require_z_up(sample.frame, "the turntable frame, z up with the pot bottom at z = 0");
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
    fail(fmt::format("the sample has no '{}' and '{}' parts and its cloud no colours, so filter.hsi_plant cannot "
                     "separate the plant from the pot and soil",
                     kPartSoil, kPartInPotPlant));
  }
  owned = sample;
  if (!split) run_stage(*owned, "filter.hsi_plant", notes);
  if (needs_pot) {
    if (!owned->parts.count(kPartNonPlant))
      fail(fmt::format("the sample has a plant but no '{}' part for seg.pot_cone", kPartNonPlant));
    run_stage(*owned, "seg.pot_cone", notes);
  }
  return *owned;
}

const PointCloud& potted_plant_part(const Sample& sample, const char* name) {
  const auto it = sample.parts.find(name);
  if (it == sample.parts.end()) fail(fmt::format("the sample has no '{}' part", name));
  return it->second;
}

}  // namespace tb
