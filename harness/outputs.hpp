// The folder a run writes (design.md, contract), built from its rows:
//   results.csv   per sample x method x trait (harness/results_file.hpp)
//   summary.csv   per method x trait, and summary.json with the run, groups
//   summary.json  and calibration fits (harness/summary_files.hpp)
//   report.md     tables in display units and scatter plots, plots/*.png
//                 (harness/report_md.hpp)
//   run.json      provenance: commit, dataset and truth hashes, methods and
//                 options, seed, libraries, machine (harness/run_provenance.hpp)
// plus the caller's extra files (a pipeline's). Every file is written
// atomically and only after all of them are built, so a failure in building
// leaves the previous outputs as they were. The table printed to the
// terminal is harness/terminal_table.hpp.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "harness/report_md.hpp"
#include "harness/result_rows.hpp"
#include "harness/results_file.hpp"
#include "harness/run_provenance.hpp"
#include "harness/summary.hpp"
#include "harness/summary_files.hpp"
#include "harness/terminal_table.hpp"

namespace tb {

struct ReportContext {
  std::string title = "traitbench run";
  std::string command_line;        // as typed, for replaying the run
  BootstrapOptions bootstrap;
  std::string extra_report;  // markdown appended to report.md (a pipeline's section)
  std::vector<std::pair<std::string, std::string>> extra_files;  // relative path, bytes: written with the rest
  RunProvenance provenance;  // for run.json
  std::vector<std::string> left_out;  // methods not run, each "id: why" (reports, near the top)
  // Methods run without their paper's pre-processing (preprocessing_notes,
  // harness/pipeline.hpp): reports, near the top.
  std::vector<std::string> without_preprocessing;
};

// Writes all outputs into `out` (created if needed) and returns the summary
// it computed. All contents are built before the first file is written;
// each file is replaced atomically; plots of earlier runs are removed.
std::vector<SummaryRow> write_run_outputs(const std::filesystem::path& out, const RunResult& run,
                                          const ReportContext& ctx);

}  // namespace tb
