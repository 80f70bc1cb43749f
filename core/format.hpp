// The one number formatter: how traitbench writes a double into a data file
// (the shortest text that reads back as the same double) and into a table a
// person reads (significant digits, or fixed decimals). A value that is not
// finite is written as `missing` (empty in data files, "–" in tables).
#pragma once

#include <string>
#include <string_view>

namespace tb {

// Shortest round-trip text ("0.1", "1e-09"); "" when not finite.
[[nodiscard]] std::string format_shortest(double v);
// printf "%.<digits>g"; `missing` when not finite.
[[nodiscard]] std::string format_significant(double v, int digits, std::string_view missing = "–");
// printf "%.<decimals>f"; `missing` when not finite.
[[nodiscard]] std::string format_fixed(double v, int decimals, std::string_view missing = "–");

}  // namespace tb
