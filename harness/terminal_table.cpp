#include "harness/terminal_table.hpp"

#include <algorithm>

#include "harness/metric_display.hpp"

namespace tb {

std::string summary_table(const std::vector<SummaryRow>& summary) {
  const std::vector<std::string> metrics{"bias", "mae", "rmse", "mape", "r2", "r2_identity"};
  std::vector<std::vector<std::string>> cells;
  cells.push_back({"method", "trait", "unit", "n", "failed", "bias", "MAE", "RMSE", "MAPE %", "R²", "R²(y=x)"});
  for (const auto& s : summary) {
    const auto u = display_unit(s.trait);
    std::vector<std::string> row{s.method, std::string(trait_id(s.trait)), u.name, std::to_string(s.agreement.n),
                                 std::to_string(s.n_failed)};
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

}  // namespace tb
