#include "harness/outputs.hpp"

#include <fmt/format.h>
#include <set>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "harness/report_html.hpp"

namespace tb {

namespace fs = std::filesystem;

std::vector<SummaryRow> write_run_outputs(const fs::path& out, const RunResult& run, const ReportContext& ctx) {
  // Everything is computed and encoded first, so that a failure (a plot, an
  // encoding) leaves the previous outputs untouched rather than half replaced.
  const auto summary = summarize(run, ctx.bootstrap, false);
  bool has_groups = false;
  for (const auto& r : run.rows) has_groups = has_groups || !r.group.empty();
  const auto by_group = has_groups ? summarize(run, ctx.bootstrap, true) : std::vector<SummaryRow>{};
  const auto fits = calibrate(run);
  const auto plots = report_plots(run);

  std::vector<std::pair<std::string, std::string>> files;  // relative path, bytes
  for (const auto& p : plots) files.emplace_back(p.file, p.png);
  files.emplace_back("results.csv", results_csv(run));
  files.emplace_back("summary.csv", summary_csv(summary));
  files.emplace_back("summary.json", summary_json(run, summary, by_group, fits, ctx));
  files.emplace_back("report.md", report_md(run, summary, by_group, fits, ctx, plots));
  files.emplace_back("report.html", report_html(run, summary,
                                                {.title = ctx.title, .command_line = ctx.command_line,
                                                 .seed = run.seed, .bootstrap_resamples = ctx.bootstrap.resamples,
                                                 .left_out = ctx.left_out,
                                                 .without_preprocessing = ctx.without_preprocessing}));
  files.emplace_back("run.json", run_json(run, ctx.provenance, ctx.command_line, ctx.bootstrap.resamples));
  for (const auto& f : ctx.extra_files) files.push_back(f);

  std::error_code ec;
  fs::create_directories(out / "plots", ec);
  if (ec) fail_input(fmt::format("cannot create output folder {}: {}", (out / "plots").string(), ec.message()));
  for (const auto& [file, bytes] : files) write_file_atomic(out / file, bytes);
  // Plots of an earlier run into the same folder, of traits this run has
  // not, would sit beside this report as if they were its own.
  std::set<std::string> written;
  for (const auto& [file, bytes] : files) written.insert(file);
  for (const auto& e : fs::directory_iterator(out / "plots", ec))
    if (e.path().extension() == ".png" && !written.count("plots/" + e.path().filename().string()))
      fs::remove(e.path(), ec);
  return summary;
}

}  // namespace tb
