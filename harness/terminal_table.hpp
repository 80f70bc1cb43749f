// The table `traitbench run` and `merge` print after writing a run: per
// method x trait, n, failures, bias, MAE, RMSE, MAPE, R² and R² about the
// identity, in display units (harness/metric_display.hpp), columns aligned.
#pragma once

#include <string>
#include <vector>

#include "harness/summary.hpp"

namespace tb {

[[nodiscard]] std::string summary_table(const std::vector<SummaryRow>& summary);

}  // namespace tb
