// `traitbench check --dataset DIR [--extents]`: the checks of
// datasets/check.hpp, printed one finding each (errors and warnings, in
// manifest order), then a count. Exit 0 when clean or warnings only, 1 when
// errors were found, 2 when there is no dataset to check. And
// check_dataset_or_stop, the same checks as `run` (and `select`) runs them
// before any work.
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/format.hpp"
#include "datasets/check.hpp"
#include "harness/commands/commands.hpp"

namespace tb {

int check_command(const CheckArgs& a) {
  CheckReport report;
  try {
    report = check_dataset(a.dataset);
  } catch (const Error& e) {
    fmt::print(stderr, "traitbench check: {}\n", e.what());
    return 2;
  }
  for (const auto& f : report.findings) fmt::print("{}\n", finding_text(f));
  if (a.extents) {
    fmt::print("{}sample_id\tline\tpoints\tbox_m\tdiagonal_m\n", report.findings.empty() ? "" : "\n");
    for (const auto& e : report.extents)
      fmt::print("{}\t{}\t{}\t{} {} {}\t{}\n", e.sample_id, e.line, e.points, format_significant(e.box[0], 4),
                 format_significant(e.box[1], 4), format_significant(e.box[2], 4), format_significant(e.diagonal(), 4));
  }
  fmt::print("{}{}: {} rows, {} files read: {} errors, {} warnings\n", report.findings.empty() ? "" : "\n",
             report.manifest.string(), report.rows, report.files, report.errors(), report.warnings());
  return report.errors() > 0 ? 1 : 0;
}

void check_dataset_or_stop(const std::filesystem::path& dir, bool no_check) {
  if (no_check) return;
  const CheckReport report = check_dataset(dir);
  std::string errors;
  for (const auto& f : report.findings) {
    if (f.severity == CheckFinding::Severity::Warning)
      fmt::print(stderr, "{}\n", finding_text(f));
    else
      errors += finding_text(f) + "\n";
  }
  if (!errors.empty())
    fail_input(fmt::format("{}: {} errors found before the run (traitbench check --dataset {}; --no-check runs "
                           "anyway):\n{}",
                           report.manifest.string(), report.errors(), dir.string(), errors.substr(0, errors.size() - 1)));
}

}  // namespace tb
