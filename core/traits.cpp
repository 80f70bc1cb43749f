#include "core/traits.hpp"

#include <array>
#include <string>

#include "core/error.hpp"
#include "core/units.hpp"

namespace tb {
namespace {

using Q = Quantity;
using L = Level;

constexpr std::array<TraitInfo, 16> kTraits{{
    {Trait::LeafLength, "leaf_length", Q::Length, L::Leaf,
     "length of the flattened leaf blade from base (petiole junction) to tip along the midrib, "
     "petiole excluded",
     "eggplant-lw, mvs-ornamentals", 1e-3,
     "1 mm: the graduation of a ruler or tape, the finest a hand measurement of length resolves (ours: the papers do not name their instruments)"},
    {Trait::LeafWidth, "leaf_width", Q::Length, L::Leaf,
     "largest width of the flattened blade perpendicular to the midrib", "eggplant-lw, mvs-ornamentals", 1e-3,
     "1 mm: the graduation of a ruler or tape, the finest a hand measurement of length resolves (ours: the papers do not name their instruments)"},
    {Trait::LeafArea, "leaf_area", Q::Area, L::Leaf,
     "one-sided area of the blade surface (equal to the flattened area)",
     "mvs-ornamentals, corn-tof, corn-kinect", 5e-5,
     "0.5 cm2: about 1 % of a mid-sized (50 cm2) leaf, the order of the accuracy leaf-area meters state (ours)"},
    {Trait::LeafPerimeter, "leaf_perimeter", Q::Length, L::Leaf, "length of the blade boundary",
     "corn-kinect", 1e-3,
     "1 mm: the graduation of a ruler or tape, the finest a hand measurement of length resolves (ours: the papers do not name their instruments)"},
    {Trait::LeafInclination, "leaf_inclination", Q::Angle, L::Leaf,
     "angle between the leaf's mean normal and the zenith, 0-90 degrees", "mvs-ornamentals", 1.0,
     "1 degree: the graduation of a protractor (ours)"},
    {Trait::LeafAngle, "leaf_angle", Q::Angle, L::Leaf,
     "angle between the leaf plane near the stem and the stem axis", "corn-tof", 1.0,
     "1 degree: the graduation of a protractor (ours)"},
    {Trait::HeightRelative, "height_relative", Q::Length, L::Plant,
     "pot bottom (turntable surface) to the plant's top", "lettuce-kinect", 1e-3,
     "1 mm: the graduation of a ruler or tape, the finest a hand measurement of length resolves (ours: the papers do not name their instruments)"},
    {Trait::HeightAbsolute, "height_absolute", Q::Length, L::Plant,
     "stem base (soil surface) to the plant's top", "lettuce-kinect", 1e-3,
     "1 mm: the graduation of a ruler or tape, the finest a hand measurement of length resolves (ours: the papers do not name their instruments)"},
    {Trait::HeightExtent, "height_extent", Q::Length, L::Plant,
     "z range of the plant without its pot, stalk aligned with z", "corn-kinect", 1e-3,
     "1 mm: the graduation of a ruler or tape, the finest a hand measurement of length resolves (ours: the papers do not name their instruments)"},
    {Trait::StemHeight, "stem_height", Q::Length, L::Plant,
     "stem base to the top of the stem (bottom of the second leaf from the top)", "corn-tof", 1e-3,
     "1 mm: the graduation of a ruler or tape, the finest a hand measurement of length resolves (ours: the papers do not name their instruments)"},
    {Trait::StemMajorAxis, "stem_major_axis", Q::Length, L::Plant,
     "major axis of the elliptical stem cross-section (full axis, not half axis)",
     "corn-tof, corn-kinect", 1e-4,
     "0.1 mm: the resolution of a vernier calliper, the instrument of stem diameters (ours)"},
    {Trait::StemMinorAxis, "stem_minor_axis", Q::Length, L::Plant,
     "minor axis of the elliptical stem cross-section (full axis, not half axis)",
     "corn-tof, corn-kinect", 1e-4,
     "0.1 mm: the resolution of a vernier calliper, the instrument of stem diameters (ours)"},
    {Trait::TotalLeafArea, "total_leaf_area", Q::Area, L::Plant,
     "sum of one-sided areas of all leaves of a plant", "lettuce-kinect", 1e-4,
     "1 cm2: about 1 % of a small plant leaf area (ours)"},
    {Trait::ProjectedLeafArea, "projected_leaf_area", Q::Area, L::Plant,
     "area of the plant's vertical projection onto the ground plane", "lettuce-kinect", 1e-4,
     "1 cm2: about 1 % of a small plant projected area (ours)"},
    {Trait::VolumeTissue, "volume_tissue", Q::Volume, L::Plant,
     "volume of the leaf tissue itself (water displacement of the cut leaves)", "lettuce-kinect", 1e-6,
     "1 cm3: the 1 mL graduation of a measuring cylinder read in water displacement, the reference of lettuce-kinect (ours)"},
    {Trait::VolumeEnvelope, "volume_envelope", Q::Volume, L::Plant,
     "volume of the space the canopy encloses", "lettuce-kinect", 1e-6,
     "1 cm3: the 1 mL graduation of a measuring cylinder (ours)"},
}};

}  // namespace

std::span<const TraitInfo> all_traits() noexcept { return kTraits; }

const TraitInfo& trait_info(Trait trait) noexcept {
  return kTraits[static_cast<std::size_t>(trait)];
}

std::string_view trait_id(Trait trait) noexcept { return trait_info(trait).id; }

std::optional<Trait> find_trait(std::string_view id) noexcept {
  for (const auto& info : kTraits)
    if (info.id == id) return info.trait;
  return std::nullopt;
}

Trait parse_trait(std::string_view id) {
  if (auto t = find_trait(id)) return *t;
  std::string known;
  for (const auto& info : kTraits) known += (known.empty() ? "" : ", ") + std::string(info.id);
  fail_usage("unknown trait '" + std::string(id) + "' (known: " + known + ")");
}

std::string_view si_unit(Quantity quantity) noexcept {
  switch (quantity) {
    case Q::Length: return "m";
    case Q::Area: return "m2";
    case Q::Volume: return "m3";
    case Q::Angle: return "deg";
  }
  return "";
}

std::string_view level_name(Level level) noexcept { return level == L::Leaf ? "leaf" : "plant"; }

Level parse_level(std::string_view text) {
  if (text == "leaf") return L::Leaf;
  if (text == "plant") return L::Plant;
  fail_usage("unknown level '" + std::string(text) + "' (known: leaf, plant)");
}

int length_power(Quantity quantity) noexcept {
  switch (quantity) {
    case Q::Length: return 1;
    case Q::Area: return 2;
    case Q::Volume: return 3;
    case Q::Angle: return 0;
  }
  return 0;
}

DisplayUnit display_unit(Trait trait) {
  const auto unit_word = [&]() -> std::string_view {
    switch (trait_info(trait).quantity) {
      case Q::Length:
        // Plants are tens of centimetres tall; leaves are measured in mm.
        if (trait == Trait::HeightRelative || trait == Trait::HeightAbsolute || trait == Trait::HeightExtent ||
            trait == Trait::StemHeight)
          return "cm";
        return "mm";
      case Q::Area: return "cm2";
      case Q::Volume: return "cm3";
      case Q::Angle: return "deg";
    }
    return "deg";
  };
  const UnitInfo* u = find_unit(unit_word());
  // The table's SI factors are powers of ten whose reciprocals are exact.
  return {std::string(u->display), std::string(u->name), 1.0 / u->si_per_unit};
}

}  // namespace tb
