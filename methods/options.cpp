#include "methods/options.hpp"

#include <cmath>
#include <fmt/format.h>

#include "core/parse.hpp"

namespace tb {

void add_setting(Settings& settings, const std::string& key_equals_value) {
  const auto eq = key_equals_value.find('=');
  if (eq == std::string::npos || eq == 0)
    fail_usage("--set expects key=value, got '" + key_equals_value + "'");
  settings[key_equals_value.substr(0, eq)] = key_equals_value.substr(eq + 1);
}

std::string Range::text() const {
  return fmt::format("{}{}, {}{}", min_open ? '(' : '[', min, max, max_open ? ')' : ']');
}

const char* option_type_name(OptionType type) noexcept {
  switch (type) {
    case OptionType::Real: return "real";
    case OptionType::Integer: return "integer";
    case OptionType::Boolean: return "boolean";
  }
  return "real";
}

double parse_option_value(const OptionSpec& spec, const std::string& text) {
  double value = 0.0;
  if (spec.type == OptionType::Boolean) {
    if (text == "true" || text == "1" || text == "yes" || text == "on") return 1.0;
    if (text == "false" || text == "0" || text == "no" || text == "off") return 0.0;
    fail_usage(fmt::format("option {} expects true or false, got '{}'", spec.key, text));
  }
  if (!parse_double(text, value) || !std::isfinite(value))
    fail_usage(fmt::format("option {} expects a number, got '{}'", spec.key, text));
  if (spec.type == OptionType::Integer && value != std::floor(value))
    fail_usage(fmt::format("option {} expects an integer, got '{}'", spec.key, text));
  if (!spec.range.contains(value))
    fail_usage(fmt::format("option {} = {} is outside its valid range {}", spec.key, text, spec.range.text()));
  return value;
}

void check_option_value(const OptionSpec& spec, double value) {
  if (!std::isfinite(value) || !spec.range.contains(value))
    fail(fmt::format("option {} = {} is outside its valid range {}", spec.key, value, spec.range.text()));
}

void check_default(const OptionSpec& spec) {
  if (!spec.range.contains(spec.default_value))
    fail_usage(fmt::format("option {}: its default {} is outside its own range {}", spec.key, spec.default_value,
                           spec.range.text()));
}

void check_known_keys(const std::vector<OptionSpec>& specs, const Settings& settings) {
  for (const auto& [key, value] : settings) {
    bool known = false;
    for (const auto& s : specs) known = known || s.key == key;
    if (known) continue;
    std::string list;
    for (const auto& s : specs) list += (list.empty() ? "" : ", ") + s.key;
    fail_usage(fmt::format("unknown option '{}' (known: {})", key,
                           list.empty() ? "none, this method has no options" : list));
  }
}

void validate_settings(const std::string& owner, const std::vector<OptionSpec>& specs, const Settings& settings) {
  try {
    check_known_keys(specs, settings);
    for (const auto& spec : specs)
      if (auto v = settings.find(spec.key); v != settings.end()) (void)parse_option_value(spec, v->second);
  } catch (const Error& e) {
    throw Error(e.kind(), owner + ": " + e.what());
  }
}

}  // namespace tb
