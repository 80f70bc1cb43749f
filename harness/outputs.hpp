// The files a run writes (design.md, contract) and the table it prints:
//   results.csv   one row per sample x method x trait:
//                 sample_id,method,trait,truth,estimate,status,error,seconds (SI)
//   summary.csv   one row per method x trait: method,trait,unit,n,n_failed,
//                 n_no_truth,median_seconds, then every metric with _low/_high
//   summary.json  {"run": {...}, "summary": [{method, trait, unit, n, n_failed,
//                 metrics: {name: {value, low, high}}}], "by_group": [...]}
//   report.md     tables in display units and scatter plots (plots/*.png)
// Every file is written atomically and only after all of them are built, so
// a failure in building leaves the previous outputs as they were.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "harness/run.hpp"
#include "harness/summary.hpp"

namespace tb {

struct ReportContext {
  std::string title = "traitbench run";
  std::string command_line;        // as typed, for replaying the run
  BootstrapOptions bootstrap;
  std::string extra_report;  // markdown appended to report.md (a pipeline's section)
  std::vector<std::pair<std::string, std::string>> extra_files;  // relative path, bytes: written with the rest
};

[[nodiscard]] std::string results_csv(const RunResult& run);
[[nodiscard]] std::string summary_csv(const std::vector<SummaryRow>& summary);
[[nodiscard]] std::string summary_json(const RunResult& run, const std::vector<SummaryRow>& summary,
                                       const std::vector<SummaryRow>& by_group,
                                       const std::vector<CalibrationRow>& fits, const ReportContext& ctx);
// The terminal table: method, trait, n, failed, bias, MAE, RMSE, MAPE, R²,
// R² about identity, in display units.
[[nodiscard]] std::string summary_table(const std::vector<SummaryRow>& summary);

// Writes all outputs into `out` (created if needed) and returns the summary
// it computed. All contents are built before the first file is written;
// each file is replaced atomically; plots of earlier runs are removed.
std::vector<SummaryRow> write_run_outputs(const std::filesystem::path& out, const RunResult& run,
                                          const ReportContext& ctx);

// Display units for the edges (report, terminal): mm, cm², cm³, deg.
struct DisplayUnit {
  std::string name;
  double per_si;  // display value = SI value * per_si
};
[[nodiscard]] DisplayUnit display_unit(Trait trait);

}  // namespace tb
