#include "harness/json_numbers.hpp"

#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace tb {

nlohmann::json json_number(double v) {
  if (std::isnan(v)) return nullptr;
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  // Counts read as counts ({"facets":3}); -0 stays a double to keep its sign.
  if (v == std::trunc(v) && std::abs(v) < 0x1p53 && !(v == 0.0 && std::signbit(v)))
    return static_cast<std::int64_t>(v);
  return v;
}

double number_from_json(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (j == "inf") return std::numeric_limits<double>::infinity();
  if (j == "-inf") return -std::numeric_limits<double>::infinity();
  fail_input(fmt::format("{} is not a number", j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
}

nlohmann::json json_numbers(const std::map<std::string, double>& values) {
  nlohmann::json o = nlohmann::json::object();
  for (const auto& [k, v] : values) o[k] = json_number(v);
  return o;
}

std::map<std::string, double> numbers_from_json(const nlohmann::json& j) {
  if (!j.is_object())
    fail_input(fmt::format("{} is not an object of numbers",
                           j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
  std::map<std::string, double> out;
  for (const auto& [k, v] : j.items()) out[k] = number_from_json(v);
  return out;
}

}  // namespace tb
