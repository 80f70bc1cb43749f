// Doubles in the JSON traitbench writes for machines (the journal of work
// units, results.csv's `details`, measure's `details`), so that every value
// reads back bit for bit: a finite value is a JSON number (an integer when
// it is one and below 2^53 in magnitude, else the shortest round-trip
// text), NaN is null, and infinities are the strings "inf" and "-inf".
// (summary.json is a contract of its own: undefined values there are null.)
#pragma once

#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace tb {

[[nodiscard]] nlohmann::json json_number(double value);
// Throws tb::Error (Input) when `j` is none of the above.
[[nodiscard]] double number_from_json(const nlohmann::json& j);

// Named values (Measurement::details, StageReport::values) as one object.
[[nodiscard]] nlohmann::json json_numbers(const std::map<std::string, double>& values);
[[nodiscard]] std::map<std::string, double> numbers_from_json(const nlohmann::json& j);

}  // namespace tb
