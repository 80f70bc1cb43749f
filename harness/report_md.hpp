// report.md of a run and the plots it shows: per trait (in its display
// unit) a table of every method's agreement with 95 % bootstrap intervals,
// breakdowns by group, calibration fits, and a scatter of estimate against
// truth (plots/<trait>.png); then what the methods said about how they
// measured ("Method notes": their qualitative notes; "Method details": each
// typed diagnostic's median and range over samples), the failures, and the
// caller's extra section (a pipeline's).
#pragma once

#include <string>
#include <vector>

#include "harness/summary.hpp"

namespace tb {

struct ReportContext;  // harness/outputs.hpp

struct ReportPlot {
  Trait trait = Trait::LeafLength;
  std::string file;  // relative to the run folder: "plots/leaf_length.png"
  std::string png;   // the encoded picture
};

// One plot per trait that has a succeeded row with truth, in trait order.
[[nodiscard]] std::vector<ReportPlot> report_plots(const RunResult& run);

[[nodiscard]] std::string report_md(const RunResult& run, const std::vector<SummaryRow>& summary,
                                    const std::vector<SummaryRow>& by_group, const std::vector<CalibrationRow>& fits,
                                    const ReportContext& ctx, const std::vector<ReportPlot>& plots);

}  // namespace tb
