#include "harness/terminal_table.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "harness/failure_groups.hpp"
#include "harness/metric_display.hpp"

namespace tb {

std::string summary_table(const std::vector<SummaryRow>& summary) {
  const std::vector<std::string> metrics{"bias", "mae", "rmse", "mape", "r2", "r2_identity"};
  // Coverage columns only where a pipeline left true organs unfound or
  // found spurious ones.
  const bool covered = std::any_of(summary.begin(), summary.end(),
                                   [](const SummaryRow& s) { return s.n_unmatched > 0 || s.n_spurious > 0; });
  std::vector<std::vector<std::string>> cells;
  cells.push_back({"method", "trait", "unit", "n", "failed"});
  if (covered) cells.back().insert(cells.back().end(), {"found/true", "spurious"});
  cells.back().insert(cells.back().end(), {"bias", "MAE", "RMSE", "MAPE %", "R²", "R²(y=x)"});
  for (const auto& s : summary) {
    const auto u = display_unit(s.trait);
    std::vector<std::string> row{s.method, std::string(trait_id(s.trait)), u.name, std::to_string(s.agreement.n),
                                 std::to_string(s.n_failed)};
    if (covered) {
      row.push_back(fmt::format("{}/{}", s.n_matched(), s.n_truth));
      row.push_back(std::to_string(s.n_spurious));
    }
    for (const auto& name : metrics) row.push_back(display_metric(name, s.agreement.at(name).value, u));
    cells.push_back(std::move(row));
  }
  // Column widths in code points (the header has ² and %).
  const auto width = [](const std::string& s) {
    std::size_t w = 0;
    for (unsigned char c : s) w += (c & 0xC0) != 0x80;
    return w;
  };
  std::vector<std::size_t> widths(cells.front().size(), 0);
  for (const auto& row : cells)
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], width(row[c]));
  std::string out;
  for (std::size_t r = 0; r < cells.size(); ++r) {
    for (std::size_t c = 0; c < cells[r].size(); ++c) {
      const auto pad = std::string(widths[c] - width(cells[r][c]), ' ');
      out += c < 3 ? cells[r][c] + pad : pad + cells[r][c];
      out += c + 1 < cells[r].size() ? "  " : "\n";
    }
    if (r == 0) {
      std::size_t total = 0;
      for (auto w : widths) total += w + 2;
      out += std::string(total - 2, '-') + "\n";
    }
  }
  return out;
}

std::string failure_summary(const RunResult& run, std::size_t max_lines) {
  const auto groups = failure_groups(run);
  if (groups.empty()) return {};
  std::size_t rows = 0;
  for (const auto& g : groups) rows += g.rows;
  std::string s = fmt::format("failed: {} of {} rows, by method and reason:\n", rows, run.rows.size());
  for (std::size_t i = 0; i < std::min(groups.size(), max_lines); ++i) {
    const auto& g = groups[i];
    s += fmt::format("  {} ({} sample{}): {}{}\n", g.method.empty() ? "sample not read" : g.method, g.samples.size(),
                     g.samples.size() == 1 ? "" : "s", g.reason, g.varies ? " (# differs by sample)" : "");
  }
  if (groups.size() > max_lines) s += fmt::format("  ... and {} more reasons in report.md\n", groups.size() - max_lines);
  return s;
}

}  // namespace tb
