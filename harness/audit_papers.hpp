// The audit's knowledge of the papers as data (audit.hpp says what the audit
// does with it): which table holds which printed figures, which per-item rows
// each is recomputed from, how those rows group, and which definitions to
// try. Built in from harness/audit/papers.yaml; an audit.yaml placed beside
// the paper tables replaces it (`traitbench audit DIR` reads DIR/audit.yaml
// when there is one).
//
// File format (YAML):
//   papers:                          # in the order the audit lists them
//     - paper: corn-tof              # its tables are corn-tof_<table>.csv
//       checks:                      # in order; each is a summary or an each_row check
//         - summary: table3_summary  # a printed figure per row and printed column
//           label: "{trait}"         #   names the row's figures when they cannot be read
//           printed: [published_r2, "published_*"]   # the header's columns that match,
//                                    #   in header order; {name}: the column less published_
//           quantity: "{trait} {name}"   # the figure's name (default: label)
//           empty_cell: skip         #   skip (default) | unreadable
//           counts: NOTE             #   a printed count such as 21/23 is a NoRows figure with NOTE
//           note: {column: note, wordings: {"": rounded, "stated as below this bound": below,
//                  "stated as no higher than this bound": at_most}}   # only these are read
//           kind: "{name}"           #   which of `kinds` a figure is (default "{name}")
//           rows: [ROWS, ...]        #   the per-item rows behind a summary row (or per kind)
//           without_rows: NOTE       #   the NoRows note when they are none
//           otherwise: NOTE          #   the NoRows note of a figure no kind describes
//           kinds:
//             r2:                    # a kind: family (default its key), rows, without_rows,
//               family: r2           #   note: "{method} over both samples" (the note must
//               try: [DEFINITION, ...]  #   match it, binding {method}), from_summary:
//                                    #   {cells: [columns of the summary row], try: [...]}
//                                    #   (recomputed from those when there are no rows)
//         - each_row: table1_stem    # a figure per row (the paper's printed per-row errors)
//           label: "(per-row error_pct)"
//           columns: "{method}_error_pct"   # once per header column of this form (optional)
//           cells: [truth, estimate]        # the row's cells, in order
//           figures:
//             - {quantity: "{trait} plant {plant} error_pct", family: row error_pct,
//                printed: published_error_pct, empty_cell: unreadable, try: [DEFINITION, ...]}
//   ROWS:        {when: {trait: "leaf_angle_{method}"},   # applies when these match (binding names)
//                 sheet: table2_leaf_angle, needs: "{method}",   # no rows when the sheet lacks it
//                 where: {trait: "{trait}", "{species}_{sample}": "{species}"},
//                 columns: [truth, "{method}"], group_by: sample,
//                 none: "no rows for {species}"}      # no rows is an error saying so
//   DEFINITION:  {definition: TEXT, term: TERM, aggregate: mean}     # over the rows
//                {definition: TEXT, metric: r2}                      # of columns 1 and 2
//                {definition: TEXT, count: rows}                     # the number of rows
//                with explains: TEXT (reuses the paper's printed column TEXT: explains a
//                figure, never decides it), or in each_row figures
//                explains: {printed: published_abs_error, against: abs_error}
//                (names the printed value, and says so when the row's own cells contradict it)
// TERM, aggregate and metric names: harness/audit_engine.hpp. Texts with
// {name} are patterns: {name} stands for a name bound before (by `when`,
// `note` or `columns`), else for the row's cell in that column; matching, it
// takes one or more letters, digits or underscores, as many as it can.
// Unknown keys, wrong types and unknown names are refused with the file,
// the line and the key.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "harness/audit_engine.hpp"

namespace tb {

// ---- patterns: "{trait} plant {plant}"

using AuditBindings = std::map<std::string, std::string>;
// The pattern with each {name} replaced by lookup(name).
[[nodiscard]] std::string expand_pattern(std::string_view pattern,
                                         const std::function<std::string(const std::string&)>& lookup);
// The names the pattern binds when `text` matches it whole; nullopt otherwise.
[[nodiscard]] std::optional<AuditBindings> match_pattern(std::string_view pattern, std::string_view text);
// The pattern as a reader sees it in a message: "<method> over both samples".
[[nodiscard]] std::string pattern_for_reader(std::string_view pattern);

// ---- the knowledge

struct AuditDefinition {
  std::string definition;  // the text the audit reports
  const RowTerm* term = nullptr;
  Aggregate aggregate = Aggregate::Mean;
  const PairMetric* metric = nullptr;  // instead of term
  bool count = false;                  // instead of term: the number of rows
  std::string explains;                // fixed text naming the printed column it reuses
  std::string explains_printed;        // or (each_row): the printed column it reuses,
  const RowTerm* explains_against = nullptr;  // checked against this term of the row's cells
  [[nodiscard]] std::size_t columns() const noexcept;  // how many row columns it reads
};

struct AuditRowSource {
  std::vector<std::pair<std::string, std::string>> when;   // binding name -> pattern it must match
  std::string sheet;                                        // table name, less the paper prefix
  std::string needs;                                        // pattern of a column
  std::vector<std::pair<std::string, std::string>> where;  // item-row column (or pattern) -> summary pattern
  std::vector<std::string> columns;                         // patterns
  std::string group_by;
  std::string none;                                         // pattern; "" : no rows is fine
};

struct AuditKind {
  std::string family;  // pattern
  std::string note;    // pattern the note must match; "" : the check's wordings
  std::vector<AuditRowSource> rows;  // empty: the check's
  std::string without_rows;          // "" : the check's
  std::vector<std::string> summary_cells;  // from_summary
  std::vector<AuditDefinition> summary_definitions;
  std::vector<AuditDefinition> definitions;
};

struct AuditSummaryCheck {
  std::string table, label, quantity, kind = "{name}";
  std::vector<std::string> printed;  // column globs
  bool skip_empty = true;
  std::string counts;
  std::string note_column;
  std::vector<std::pair<std::string, PrintedFigure::Kind>> note_wordings;
  std::vector<AuditRowSource> rows;
  std::string without_rows, otherwise;
  std::vector<std::pair<std::string, AuditKind>> kinds;
  [[nodiscard]] const AuditKind* find_kind(const std::string& key) const;
};

struct AuditRowFigure {
  std::string quantity, family, printed;
  bool skip_empty = false;
  std::vector<AuditDefinition> definitions;
};

struct AuditRowCheck {
  std::string table, label;
  std::string columns;               // pattern over the header; "" : once
  std::vector<std::string> cells;    // patterns
  std::vector<AuditRowFigure> figures;
};

struct AuditPaper {
  std::string paper;
  std::vector<std::variant<AuditSummaryCheck, AuditRowCheck>> checks;
};

struct AuditPlan {
  std::string source;  // the file it was read from
  std::vector<AuditPaper> papers;
};

// Throws tb::Error (Input) "audit: NAME:LINE: KEY: problem".
[[nodiscard]] AuditPlan parse_audit_plan(std::string_view text, const std::string& name);
[[nodiscard]] AuditPlan read_audit_plan(const std::filesystem::path& file);
// harness/audit/papers.yaml as built into the binary.
[[nodiscard]] const AuditPlan& builtin_audit_plan();
// DIR/audit.yaml when there is one, else the built-in plan.
[[nodiscard]] AuditPlan audit_plan_for(const std::filesystem::path& dir);

}  // namespace tb
