#include "core/format.hpp"

#include <cmath>
#include <fmt/format.h>

namespace tb {

std::string format_shortest(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

std::string format_significant(double v, int digits, std::string_view missing) {
  return std::isfinite(v) ? fmt::format("{:.{}g}", v, digits) : std::string(missing);
}

std::string format_fixed(double v, int decimals, std::string_view missing) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals) : std::string(missing);
}

}  // namespace tb
