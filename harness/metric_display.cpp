#include "harness/metric_display.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/format.hpp"
#include "harness/metrics.hpp"

namespace tb {

double in_display_unit(std::string_view metric, double si_value, const DisplayUnit& unit) {
  const MetricInfo* info = find_metric(metric);
  if (!info) fail_usage(fmt::format("unknown metric '{}'", metric));
  return info->unit_kind == "trait" ? si_value * unit.per_si : si_value;
}

std::string metric_text(std::string_view metric, double value, int significant) {
  const bool fixed = metric == "r2" || metric == "r2_identity" || metric == "pearson_r" || metric == "ccc";
  return fixed ? format_fixed(value, 4) : format_significant(value, significant);
}

std::string display_metric(std::string_view metric, double si_value, const DisplayUnit& unit, int significant) {
  return metric_text(metric, in_display_unit(metric, si_value, unit), significant);
}

}  // namespace tb
