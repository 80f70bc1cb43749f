#include "harness/audit_tables.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/parse.hpp"

namespace tb {

AuditSheet::AuditSheet(const std::filesystem::path& dir, std::string name)
    : name_(std::move(name)), csv_(read_csv(dir / name_)) {}

std::string AuditSheet::text(std::size_t row, std::string_view column) const {
  const int c = csv_.column(column);
  if (c < 0) fail_input(fmt::format("audit: {}: no column '{}'", name_, column));
  return std::string(trim(csv_.rows[row][static_cast<std::size_t>(c)]));
}

std::optional<RoundedCell> AuditSheet::maybe_cell(std::size_t row, std::string_view column) const {
  const std::string t = text(row, column);
  if (t.empty()) return std::nullopt;
  const auto cell = parse_rounded(t);
  if (!cell)
    fail_input(fmt::format("audit: {} line {}: column '{}': '{}' is not a number (or its exponent is beyond +-{})",
                           name_, csv_.line_numbers[row], column, t, kMaxDecimalExponent));
  return cell;
}

RoundedCell AuditSheet::cell(std::size_t row, std::string_view column) const {
  const auto c = maybe_cell(row, column);
  if (!c) fail_input(fmt::format("audit: {} line {}: column '{}' is empty", name_, csv_.line_numbers[row], column));
  return *c;
}

const AuditSheet& AuditSheets::get(const std::string& name) {
  if (const auto e = errors_.find(name); e != errors_.end()) fail_input(e->second);
  if (const auto it = sheets_.find(name); it != sheets_.end()) return it->second;
  try {
    return sheets_.emplace(name, AuditSheet(dir_, name)).first->second;
  } catch (const Error& e) {
    errors_.emplace(name, e.what());
    throw;
  }
}

std::vector<RoundedCell> AuditRows::cells() const {
  std::vector<RoundedCell> out;
  for (const auto& c : columns) out.insert(out.end(), c.begin(), c.end());
  return out;
}

AuditRows gather(const AuditSheet& sheet, const std::function<bool(std::size_t)>& keep,
                 const std::vector<std::string>& columns, const std::string& group_column) {
  std::vector<std::string> keys;
  std::vector<std::pair<std::size_t, std::size_t>> picked;  // (group, row)
  for (std::size_t i = 0; i < sheet.rows(); ++i) {
    if (!keep(i)) continue;
    const std::string key = group_column.empty() ? std::string() : sheet.text(i, group_column);
    const auto it = std::find(keys.begin(), keys.end(), key);
    picked.emplace_back(static_cast<std::size_t>(it - keys.begin()), i);
    if (it == keys.end()) keys.push_back(key);
  }
  std::stable_sort(picked.begin(), picked.end(), [](auto& a, auto& b) { return a.first < b.first; });
  AuditRows rows;
  rows.columns.resize(columns.size());
  rows.groups.assign(keys.size(), 0);
  for (const auto& [group, i] : picked) {
    for (std::size_t k = 0; k < columns.size(); ++k) rows.columns[k].push_back(sheet.cell(i, columns[k]));
    ++rows.groups[group];
  }
  return rows;
}

}  // namespace tb
