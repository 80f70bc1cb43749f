// Reading the paper tables for the audit (audit.hpp): one CSV of
// ../shared/paper-tables as printed cells, every error naming the file and,
// where there is one, the line and the column; and the per-item rows a figure
// is recomputed from, gathered column by column and grouped by sample.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/csv.hpp"
#include "harness/audit_engine.hpp"

namespace tb {

// One CSV of the paper tables.
class AuditSheet {
 public:
  // Throws tb::Error (Input) when the file cannot be read.
  AuditSheet(const std::filesystem::path& dir, std::string name);

  [[nodiscard]] std::size_t rows() const { return csv_.rows.size(); }
  [[nodiscard]] bool has(std::string_view column) const { return csv_.column(column) >= 0; }
  [[nodiscard]] const std::vector<std::string>& header() const { return csv_.header; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] std::size_t line(std::size_t row) const { return csv_.line_numbers[row]; }

  // The cell's text, spaces trimmed; throws when there is no such column.
  [[nodiscard]] std::string text(std::size_t row, std::string_view column) const;
  // nullopt for an empty cell (a figure not printed, or lost from the source);
  // throws when the text is not a number.
  [[nodiscard]] std::optional<RoundedCell> maybe_cell(std::size_t row, std::string_view column) const;
  // Throws when the cell is empty too.
  [[nodiscard]] RoundedCell cell(std::size_t row, std::string_view column) const;

 private:
  std::string name_;
  CsvTable csv_;
};

// Sheets read once. A sheet that could not be read throws the same error
// every time it is asked for, so every figure that needs it reports it.
class AuditSheets {
 public:
  explicit AuditSheets(std::filesystem::path dir) : dir_(std::move(dir)) {}

  const AuditSheet& get(const std::string& name);

 private:
  std::filesystem::path dir_;
  std::map<std::string, AuditSheet> sheets_;
  std::map<std::string, std::string> errors_;
};

// The rows gathered for a figure, column by column, grouped by sample.
struct AuditRows {
  std::vector<std::vector<RoundedCell>> columns;  // columns[k][i]
  std::vector<std::size_t> groups;                // rows per sample, in order

  [[nodiscard]] std::size_t n() const { return columns.empty() ? 0 : columns[0].size(); }
  [[nodiscard]] AuditLayout layout() const { return {n(), columns.size(), groups}; }
  // Column after column, as check_figure takes them.
  [[nodiscard]] std::vector<RoundedCell> cells() const;
};

// The rows of `sheet` that `keep` selects, the given columns, grouped by
// `group_column` (in order of first appearance; "" for one group).
[[nodiscard]] AuditRows gather(const AuditSheet& sheet, const std::function<bool(std::size_t)>& keep,
                               const std::vector<std::string>& columns, const std::string& group_column = {});

}  // namespace tb
