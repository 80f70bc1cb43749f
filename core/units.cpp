#include "core/units.hpp"

#include <string>

#include "core/error.hpp"

namespace tb {

double metres_per(LengthUnit unit) noexcept {
  switch (unit) {
    case LengthUnit::Metre: return 1.0;
    case LengthUnit::Centimetre: return 0.01;
    case LengthUnit::Millimetre: return 0.001;
  }
  return 1.0;
}

std::string_view unit_name(LengthUnit unit) noexcept {
  switch (unit) {
    case LengthUnit::Metre: return "m";
    case LengthUnit::Centimetre: return "cm";
    case LengthUnit::Millimetre: return "mm";
  }
  return "m";
}

LengthUnit parse_length_unit(std::string_view text) {
  if (text == "m") return LengthUnit::Metre;
  if (text == "cm") return LengthUnit::Centimetre;
  if (text == "mm") return LengthUnit::Millimetre;
  fail_usage("unknown length unit '" + std::string(text) + "' (known: m, cm, mm)");
}

const std::vector<UnitInfo>& unit_table() {
  static const std::vector<UnitInfo> table{
      {"m", 1.0, "m", 1},     {"cm", 1e-2, "cm", 1},    {"mm", 1e-3, "mm", 1},    {"m2", 1.0, "m²", 2},
      {"cm2", 1e-4, "cm²", 2}, {"mm2", 1e-6, "mm²", 2}, {"m3", 1.0, "m³", 3},     {"cm3", 1e-6, "cm³", 3},
      {"mm3", 1e-9, "mm³", 3}, {"deg", 1.0, "deg", 0},  {"pct", 1.0, "%", 0}};
  return table;
}

const UnitInfo* find_unit(std::string_view name) noexcept {
  for (const auto& u : unit_table())
    if (u.name == name) return &u;
  return nullptr;
}

double si_per_unit(std::string_view name, std::string_view where) {
  if (const auto* u = find_unit(name)) return u->si_per_unit;
  std::string known;
  for (const auto& u : unit_table()) known += (known.empty() ? "" : ", ") + std::string(u.name);
  fail_input(std::string(where) + ": unknown unit '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace tb
