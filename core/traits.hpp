// The traits traitbench measures, each with the written definition that the
// synthetic truth uses and that every method is scored against
// (../shared/spec/methods.md, "Traits and their definitions").
// Values are SI: m, m², m³; angles in degrees.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace tb {

enum class Trait {
  LeafLength,
  LeafWidth,
  LeafArea,
  LeafPerimeter,
  LeafInclination,
  LeafAngle,
  HeightRelative,
  HeightAbsolute,
  HeightExtent,
  StemHeight,
  StemMajorAxis,
  StemMinorAxis,
  TotalLeafArea,
  ProjectedLeafArea,
  VolumeTissue,
  VolumeEnvelope,
};

// What kind of quantity a trait is, which fixes its SI unit.
enum class Quantity { Length, Area, Volume, Angle };

enum class Level { Leaf, Plant };

struct TraitInfo {
  Trait trait;
  std::string_view id;          // contract name, e.g. "leaf_area"
  Quantity quantity;
  Level level;
  std::string_view definition;  // the definition the truth uses
  std::string_view source;      // paper key(s) the definition follows
  // The smallest difference that matters in practice, SI: what `compare`
  // takes as its tolerance and `select` as its region of practical
  // equivalence unless told otherwise; `negligible_basis` says why.
  double negligible;
  std::string_view negligible_basis;
};

// Every trait, in the order of the enum.
[[nodiscard]] std::span<const TraitInfo> all_traits() noexcept;
[[nodiscard]] const TraitInfo& trait_info(Trait trait) noexcept;
[[nodiscard]] std::string_view trait_id(Trait trait) noexcept;
// nullopt when `id` is not a trait id.
[[nodiscard]] std::optional<Trait> find_trait(std::string_view id) noexcept;
// Throws tb::Error (Usage) listing the known trait ids.
[[nodiscard]] Trait parse_trait(std::string_view id);

// "m", "m2", "m3", "deg" (ASCII, as written in CSV headers and JSON).
[[nodiscard]] std::string_view si_unit(Quantity quantity) noexcept;
[[nodiscard]] std::string_view level_name(Level level) noexcept;
[[nodiscard]] Level parse_level(std::string_view text);

// Power of length a quantity carries (1, 2, 3; 0 for angles): converting a
// value from a length unit with metres_per = s multiplies it by s^power.
[[nodiscard]] int length_power(Quantity quantity) noexcept;

// The unit a person reads a trait in (report, terminal table, plots): mm for
// lengths but cm for plant heights, cm² for areas, cm³ for volumes, degrees;
// an entry of the one unit table (core/units.hpp).
struct DisplayUnit {
  std::string name;   // "cm²", as shown
  std::string ascii;  // "cm2", where only ASCII can be drawn (plot fonts)
  double per_si;      // display value = SI value * per_si
};
[[nodiscard]] DisplayUnit display_unit(Trait trait);

}  // namespace tb
