// Length units. Everything inside traitbench is SI (metres, square metres,
// cubic metres, degrees for angles); a file's declared unit is converted on
// reading and never again.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tb {

enum class LengthUnit { Metre, Centimetre, Millimetre };

// Metres per one unit: 1, 0.01, 0.001.
[[nodiscard]] double metres_per(LengthUnit unit) noexcept;

// "m", "cm", "mm".
[[nodiscard]] std::string_view unit_name(LengthUnit unit) noexcept;

// Parses "m", "cm", "mm", and nothing else (not "metres", "Millimeter"...:
// one spelling per unit, the one every message names); throws tb::Error
// (Usage) naming the text and the accepted values otherwise.
[[nodiscard]] LengthUnit parse_length_unit(std::string_view text);

// The one unit table: the unit words of tables, manifests and the command
// line for lengths, areas, volumes and angles (and "pct" for percentages),
// with SI per unit and the name shown to a reader.
struct UnitInfo {
  std::string_view name;     // "cm2"
  double si_per_unit;        // 1e-4
  std::string_view display;  // "cm²"
  int length_power;          // 1, 2, 3; 0 for angles and percentages
};
// Every known unit, lengths first.
[[nodiscard]] const std::vector<UnitInfo>& unit_table();
// nullptr when `name` is not a known unit word.
[[nodiscard]] const UnitInfo* find_unit(std::string_view name) noexcept;
// SI per one `name`; throws tb::Error (Input) naming the unit and `where`
// and listing the known ones.
[[nodiscard]] double si_per_unit(std::string_view name, std::string_view where);

}  // namespace tb
