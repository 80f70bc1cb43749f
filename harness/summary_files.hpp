// summary.csv and summary.json of a run (design.md, contract), per method x
// trait, SI units, numbers as the shortest round-trip text:
//   summary.csv   method,trait,unit,n,n_failed,n_no_truth,median_seconds,
//                 then every metric with _low/_high (its bootstrap interval)
//   summary.json  {"run": {...}, "summary": [{method, trait, unit, n,
//                 n_failed, n_no_truth, median_seconds, metrics: {name:
//                 {value, low, high}}}], "by_group": [...], "calibration":
//                 [...]}; undefined values are null; a row with crashed,
//                 timeout or memory failures adds failed_by_status
//                 {status: count}
#pragma once

#include <string>
#include <vector>

#include "harness/summary.hpp"

namespace tb {

struct ReportContext;  // harness/outputs.hpp

[[nodiscard]] std::string summary_csv(const std::vector<SummaryRow>& summary);
[[nodiscard]] std::string summary_json(const RunResult& run, const std::vector<SummaryRow>& summary,
                                       const std::vector<SummaryRow>& by_group,
                                       const std::vector<CalibrationRow>& fits, const ReportContext& ctx);

}  // namespace tb
