// The audit's output (audit.hpp): an aligned table for the terminal and a
// JSON array, one row per figure.
#include "harness/audit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>

#include "core/format.hpp"

namespace tb {
namespace {

// Recomputed values as the audit shows them: fixed decimals, "-" when not finite.
std::string number(double v, int decimals) { return format_fixed(v, decimals, "-"); }

}  // namespace

std::string_view audit_status_name(AuditStatus status) noexcept {
  switch (status) {
    case AuditStatus::Match: return "match";
    case AuditStatus::Mismatch: return "mismatch";
    case AuditStatus::NoRows: return "no_rows";
    case AuditStatus::Unreadable: return "unreadable";
  }
  return "unknown";
}

std::size_t audit_failures(const std::vector<AuditRow>& rows) noexcept {
  return static_cast<std::size_t>(std::count_if(rows.begin(), rows.end(), [](const AuditRow& r) {
    return r.status == AuditStatus::Mismatch || r.status == AuditStatus::Unreadable;
  }));
}

std::string audit_text(const std::vector<AuditRow>& rows) {
  struct Line {
    std::array<std::string, 10> cells;
    std::string note;
  };
  std::vector<Line> lines;
  lines.push_back({{"paper", "table", "quantity", "published", "recomputed", "rows allow", "P", "P/Pmax", "status",
                   "definition"},
                  {}});
  std::array<std::size_t, 4> counts{};
  for (const auto& r : rows) {
    ++counts[static_cast<std::size_t>(r.status)];
    const int dec = display_decimals(r.published_text);
    const bool figure = r.status == AuditStatus::Match || r.status == AuditStatus::Mismatch;
    Line line{{r.paper, r.table, r.quantity, r.published_text.empty() ? "-" : r.published_text,
               figure ? number(r.recomputed, dec) : "-",
               figure ? fmt::format("[{}, {}]", number(r.recomputed_range.low, dec),
                                    number(r.recomputed_range.high, dec))
                      : "-",
               figure ? fmt::format("{:.3f}", r.probability) : "-",
               figure && std::isfinite(r.relative_probability) ? fmt::format("{:.3f}", r.relative_probability) : "-",
               std::string(audit_status_name(r.status)), r.definition.empty() ? "-" : r.definition},
              r.note};
    lines.push_back(std::move(line));
  }
  std::array<std::size_t, 10> width{};
  for (const auto& l : lines)
    for (std::size_t c = 0; c < width.size(); ++c) width[c] = std::max(width[c], l.cells[c].size());
  std::string out;
  for (const auto& l : lines) {
    std::string text;
    for (std::size_t c = 0; c < width.size(); ++c)
      text += fmt::format("{:<{}}", l.cells[c], c + 1 < width.size() ? width[c] + 2 : 0);
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out += text + "\n";
    if (!l.note.empty()) out += "    " + l.note + "\n";
  }
  out += fmt::format("{} rows: {} match, {} mismatch, {} no rows, {} unreadable\n", rows.size(),
                     counts[static_cast<std::size_t>(AuditStatus::Match)],
                     counts[static_cast<std::size_t>(AuditStatus::Mismatch)],
                     counts[static_cast<std::size_t>(AuditStatus::NoRows)],
                     counts[static_cast<std::size_t>(AuditStatus::Unreadable)]);
  return out;
}

nlohmann::json audit_json(const std::vector<AuditRow>& rows) {
  const auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json candidates = nlohmann::json::array();
    for (const auto& c : r.candidates)
      candidates.push_back({{"definition", c.definition},
                            {"recomputed", num(c.recomputed)},
                            {"recomputed_low", num(c.range.low)},
                            {"recomputed_high", num(c.range.high)},
                            {"probability", num(c.probability)},
                            {"relative_probability", num(c.relative_probability)},
                            {"consistent", c.consistent},
                            {"explanation_only", c.explanation_only}});
    out.push_back({{"paper", r.paper},
                   {"table", r.table},
                   {"quantity", r.quantity},
                   {"published_text", r.published_text},
                   {"published", num(r.published)},
                   {"recomputed", num(r.recomputed)},
                   {"recomputed_low", num(r.recomputed_range.low)},
                   {"recomputed_high", num(r.recomputed_range.high)},
                   {"definition", r.definition},
                   {"match", r.match},
                   {"status", audit_status_name(r.status)},
                   {"probability", num(r.probability)},
                   {"relative_probability", num(r.relative_probability)},
                   {"note", r.note},
                   {"candidates", std::move(candidates)}});
  }
  return out;
}

}  // namespace tb
