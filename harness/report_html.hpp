// report.html (design.md, "Runs"): the run as one self-contained page that
// opens offline and makes no network request. Charts are Vega-Lite
// specifications drawn in the browser by vega-embed, both compiled into the
// binary (third_party/vega) and inlined into the page; the data sit in the
// page as one JSON block, values in display units (mm, cm², cm³, deg, as
// display_unit in outputs.hpp).
//
// What the page shows, from the top:
//   - the run (title, dataset, samples, methods, seed, wall time, command);
//   - failures, grouped by method and reason with counts and sample ids,
//     and what was not scored (rows without truth, methods with no rows);
//   - per trait: the summary metrics with their 95 % intervals; estimate
//     against truth per method with the identity line and the least-squares
//     fit (the summary's slope and intercept); Bland–Altman per method
//     (difference against mean, bias and limits of agreement); signed error
//     by group when the samples have groups; time per sample per method;
//     sweep curves (signed error and MAPE) when the context has sweeps of
//     the trait; a trait no row has truth for shows its estimates only;
//   - runtime scaling over input size when the context has benchmark timings.
// Every tooltip names the sample. Strings from users' files (sample ids,
// groups, error messages, paths, the title) are escaped for HTML, and the
// JSON block cannot end its <script> element early.
//
// In the page, <body> gets data-charts="N" (the chart containers),
// data-charts-rendered (how many drew), data-charts-failed and
// data-blocked-loads (loads the page's Content-Security-Policy refused) once
// every chart has drawn or failed: tests/harness/report_html_test.cpp reads
// them back from headless Chromium.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/traits.hpp"
#include "harness/run.hpp"
#include "harness/summary.hpp"

namespace tb {

// One setting of a parameter sweep: how one method did at x.
struct SweepPoint {
  std::string method;
  double x = 0.0;                                              // the swept value, in SweepSeries::x_title's unit
  double signed_error = std::numeric_limits<double>::quiet_NaN();  // mean of estimate − truth, SI (the trait's unit)
  double mape = std::numeric_limits<double>::quiet_NaN();          // %, mean |e| / truth
};

// A parameter sweep of one trait: signed error and MAPE against the swept
// value, one curve per method.
struct SweepSeries {
  std::string name;      // what was swept, the charts' title ("voxel size")
  std::string x_title;   // x-axis title with its unit ("voxel edge (mm)")
  Trait trait = Trait::LeafLength;
  bool log_x = false;    // a logarithmic x axis (sweeps over orders of magnitude)
  std::vector<SweepPoint> points = {};
};

// One benchmark measurement: a method's time on an input of `points` points.
struct BenchmarkTiming {
  std::string method;
  std::size_t points = 0;
  double seconds = 0.0;  // per call (Google Benchmark's real time per iteration)
};

// What the page shows besides the run and its summary. Every field is
// optional and has a default member initialiser (GCC 12 then does not warn
// about the fields a designated initialiser leaves out); new fields go at
// the end, so that such callers keep compiling. A selection ranking
// (`traitbench select`) is to come here as one more field.
struct ReportHtmlContext {
  std::string title = "traitbench run";
  std::string command_line = {};                  // as typed, for replaying the run
  std::optional<std::uint64_t> seed = {};         // the run's --seed; run.seed when absent
  std::optional<int> bootstrap_resamples = {};    // named beside the intervals when given
  std::vector<SweepSeries> sweeps = {};           // shown in their trait's section, in this order
  std::vector<BenchmarkTiming> timings = {};      // the runtime-scaling chart; none: no chart
  std::vector<std::string> left_out = {};         // methods not run, each "id: why"
  std::vector<std::string> without_preprocessing = {};  // methods run without their paper's pre-processing
};

// The whole page, UTF-8 (invalid bytes in users' strings become U+FFFD).
// `summary` is summarize(run, ...) without groups (rows of a group are
// skipped). Pure: call it from any thread.
[[nodiscard]] std::string report_html(const RunResult& run, const std::vector<SummaryRow>& summary,
                                      const ReportHtmlContext& ctx = {});

}  // namespace tb
