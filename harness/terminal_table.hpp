// The table `traitbench run` and `merge` print after writing a run: per
// method x trait, n, failures, bias, MAE, RMSE, MAPE, R² and R² about the
// identity, in display units (harness/metric_display.hpp), columns aligned;
// and why rows failed, grouped.
#pragma once

#include <string>
#include <vector>

#include "harness/result_rows.hpp"
#include "harness/summary.hpp"

namespace tb {

[[nodiscard]] std::string summary_table(const std::vector<SummaryRow>& summary);

// Why rows failed, one line per method and reason with its sample count
// (harness/failure_groups.hpp), at most `max_lines` lines; empty when none
// failed.
[[nodiscard]] std::string failure_summary(const RunResult& run, std::size_t max_lines = 10);

}  // namespace tb
