// How a metric value is shown to a person (report.md, the terminal table):
// trait-valued metrics in the trait's display unit (core/traits.hpp),
// percentages and dimensionless ones as they are; correlation-like metrics
// (r2, r2_identity, pearson_r, ccc) with four fixed decimals, because they
// matter in the third and fourth (0.99995 must not print as 1), the others
// with significant digits; "–" when undefined. Data files write SI values
// with format_shortest instead (core/format.hpp).
#pragma once

#include <string>
#include <string_view>

#include "core/traits.hpp"

namespace tb {

// `si_value` of `metric` in `unit` (unchanged for percent and dimensionless
// metrics). Throws tb::Error (Usage) for an unknown metric name.
[[nodiscard]] double in_display_unit(std::string_view metric, double si_value, const DisplayUnit& unit);

// The text of a metric value already in display units.
[[nodiscard]] std::string metric_text(std::string_view metric, double value, int significant = 4);

// metric_text(metric, in_display_unit(metric, si_value, unit), significant).
[[nodiscard]] std::string display_metric(std::string_view metric, double si_value, const DisplayUnit& unit,
                                         int significant = 4);

}  // namespace tb
