// Reading the audit's paper knowledge (audit_papers.hpp describes the format)
// with core/yaml.hpp, and the {name} patterns it is written in.
#include "harness/audit_papers.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>
#include <regex>

#include "core/error.hpp"
#include "core/yaml.hpp"
#include "harness/embedded_files.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;
using yaml::Value;

constexpr std::string_view kBuiltinFile = "harness/audit/papers.yaml";

bool is_name(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; });
}

// Calls each(literal, name) along the pattern: a literal part, then the name
// in braces that follows it ("" at the end). False when a brace is left open
// or a name is not letters, digits and underscores.
template <class F>
bool walk_pattern(std::string_view pattern, F&& each) {
  std::size_t at = 0;
  for (;;) {
    const std::size_t open = pattern.find('{', at);
    if (open == std::string_view::npos) {
      each(pattern.substr(at), std::string_view());
      return pattern.find('}', at) == std::string_view::npos;
    }
    const std::size_t close = pattern.find('}', open);
    if (close == std::string_view::npos) return false;
    const std::string_view name = pattern.substr(open + 1, close - open - 1);
    const std::string_view literal = pattern.substr(at, open - at);
    if (!is_name(name) || literal.find('}') != std::string_view::npos) return false;
    each(literal, name);
    at = close + 1;
  }
}

bool valid_pattern(std::string_view text) {
  return walk_pattern(text, [](std::string_view, std::string_view) {});
}

std::string pattern_problem(std::string_view text) {
  return fmt::format("'{}': a pattern's braces hold a name of letters, digits and underscores", text);
}

std::string checked_pattern(const Value& v) {
  const std::string text = v.as<std::string>();
  if (!valid_pattern(text)) v.fail(pattern_problem(text));
  return text;
}

std::vector<std::string> checked_patterns(const Value& v) {
  std::vector<std::string> out;
  for (const auto& item : v.items()) out.push_back(checked_pattern(item));
  return out;
}

// A mapping of patterns to patterns, in the order of the file.
std::vector<std::pair<std::string, std::string>> pattern_map(const Value& v) {
  (void)v.as<std::map<std::string, std::string>>();
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [key, value] : v.entries()) {
    if (!valid_pattern(key)) value.fail(pattern_problem(key));
    out.emplace_back(key, checked_pattern(value));
  }
  return out;
}

std::string name_list(const auto& table) {
  std::string out;
  for (const auto& x : table) out += (out.empty() ? "" : ", ") + std::string(x.name);
  return out;
}

AuditDefinition read_definition(const Value& v, bool in_row_figure) {
  v.expect_keys({"definition", "term", "aggregate", "metric", "count", "explains"});
  AuditDefinition d;
  d.definition = v.required<std::string>("definition");
  const int ways = v.has("term") + v.has("metric") + v.has("count");
  if (ways != 1) v.fail("needs one of term, metric or count");
  if (const auto term = v.find("term")) {
    d.term = find_row_term(term->as<std::string>());
    if (!d.term) term->fail(fmt::format("unknown term '{}' (known: {})", term->as<std::string>(), name_list(row_terms())));
  }
  if (const auto aggregate = v.find("aggregate")) {
    if (!d.term) aggregate->fail("an aggregate goes with a term");
    const auto how = parse_aggregate(aggregate->as<std::string>());
    if (!how) aggregate->fail(fmt::format("unknown aggregate '{}' (known: {})", aggregate->as<std::string>(), aggregate_names()));
    d.aggregate = *how;
  }
  if (const auto metric = v.find("metric")) {
    d.metric = find_pair_metric(metric->as<std::string>());
    if (!d.metric)
      metric->fail(fmt::format("unknown metric '{}' (known: {})", metric->as<std::string>(), name_list(pair_metrics())));
  }
  if (const auto count = v.find("count"))
    if (count->as<std::string>() != "rows") count->fail("expected 'rows'");
  d.count = v.has("count");
  if (const auto explains = v.find("explains")) {
    if (explains->is_scalar()) {
      d.explains = explains->as<std::string>();
    } else {
      if (!in_row_figure) explains->fail("a printed cell of the row itself is explained in each_row figures only");
      explains->expect_keys({"printed", "against"});
      d.explains_printed = checked_pattern(explains->at("printed"));
      const Value against = explains->at("against");
      d.explains_against = find_row_term(against.as<std::string>());
      if (!d.explains_against) against.fail(fmt::format("unknown term '{}'", against.as<std::string>()));
    }
    if (d.explains.empty() && d.explains_printed.empty()) explains->fail("names the printed column it reuses");
  }
  return d;
}

std::vector<AuditDefinition> read_definitions(const Value& v, bool in_row_figure) {
  std::vector<AuditDefinition> out;
  for (const auto& item : v.items()) out.push_back(read_definition(item, in_row_figure));
  if (out.empty()) v.fail("needs at least one definition to try");
  return out;
}

// Every definition reads no more columns than the cells it is given.
void check_columns(const Value& at, const std::vector<AuditDefinition>& definitions, std::size_t columns) {
  for (const auto& d : definitions) {
    const std::size_t need = std::max(d.columns(), d.explains_against ? d.explains_against->columns : 0);
    if (need > columns)
      at.fail(fmt::format("'{}' reads {} columns, its rows have {}", d.definition, need, columns));
  }
}

AuditRowSource read_row_source(const Value& v) {
  v.expect_keys({"when", "sheet", "needs", "where", "columns", "group_by", "none"});
  AuditRowSource r;
  if (const auto when = v.find("when")) r.when = pattern_map(*when);
  r.sheet = v.required<std::string>("sheet");
  if (const auto needs = v.find("needs")) r.needs = checked_pattern(*needs);
  if (const auto where = v.find("where")) r.where = pattern_map(*where);
  r.columns = checked_patterns(v.at("columns"));
  if (r.columns.empty() || r.columns.size() > kMaxAuditColumns)
    v.fail_at("columns", fmt::format("expected 1 to {} columns", kMaxAuditColumns));
  r.group_by = v.get<std::string>("group_by", "");
  if (const auto none = v.find("none")) r.none = checked_pattern(*none);
  return r;
}

std::vector<AuditRowSource> read_row_sources(const Value& v) {
  std::vector<AuditRowSource> out;
  for (const auto& item : v.one_or_list()) out.push_back(read_row_source(item));
  return out;
}

bool read_skip_empty(const Value& v, bool fallback) {
  const auto e = v.find("empty_cell");
  if (!e) return fallback;
  const std::string s = e->as<std::string>();
  if (s != "skip" && s != "unreadable") e->fail("'" + s + "': expected skip or unreadable");
  return s == "skip";
}

AuditKind read_kind(const Value& v, const AuditSummaryCheck& check, const std::string& key) {
  v.expect_keys({"family", "note", "rows", "without_rows", "from_summary", "try"});
  AuditKind k;
  k.family = v.has("family") ? checked_pattern(v.at("family")) : key;
  if (const auto note = v.find("note")) {
    if (check.note_column.empty()) note->fail("the check reads no note column");
    k.note = checked_pattern(*note);
  }
  if (const auto rows = v.find("rows")) k.rows = read_row_sources(*rows);
  k.without_rows = v.get<std::string>("without_rows", "");
  const Value tries = v.at("try");
  k.definitions = read_definitions(tries, false);
  const auto& sources = k.rows.empty() ? check.rows : k.rows;
  if (sources.empty()) v.fail("no rows to recompute it from: give rows here or for the check");
  for (const auto& s : sources) check_columns(tries, k.definitions, s.columns.size());
  if (const auto from = v.find("from_summary")) {
    from->expect_keys({"cells", "try"});
    k.summary_cells = from->required<std::vector<std::string>>("cells");
    if (k.summary_cells.empty() || k.summary_cells.size() > kMaxAuditColumns)
      from->fail_at("cells", fmt::format("expected 1 to {} columns", kMaxAuditColumns));
    k.summary_definitions = read_definitions(from->at("try"), false);
    check_columns(from->at("try"), k.summary_definitions, k.summary_cells.size());
  }
  return k;
}

AuditSummaryCheck read_summary_check(const Value& v) {
  v.expect_keys({"summary", "label", "printed", "quantity", "empty_cell", "counts", "note", "kind", "rows",
                 "without_rows", "otherwise", "kinds"});
  AuditSummaryCheck c;
  c.table = v.required<std::string>("summary");
  c.label = checked_pattern(v.at("label"));
  c.printed = v.required<std::vector<std::string>>("printed");
  if (c.printed.empty()) v.fail_at("printed", "needs at least one column");
  c.quantity = v.has("quantity") ? checked_pattern(v.at("quantity")) : c.label;
  c.skip_empty = read_skip_empty(v, true);
  c.counts = v.get<std::string>("counts", "");
  if (const auto note = v.find("note")) {
    note->expect_keys({"column", "wordings"});
    c.note_column = note->required<std::string>("column");
    (void)note->at("wordings").as<std::map<std::string, std::string>>();
    for (const auto& [wording, kind] : note->at("wordings").entries()) {
      const std::string k = kind.as<std::string>();
      if (k != "rounded" && k != "below" && k != "at_most") kind.fail("'" + k + "': expected rounded, below or at_most");
      c.note_wordings.emplace_back(wording, k == "below"     ? PrintedFigure::Kind::Below
                                            : k == "at_most" ? PrintedFigure::Kind::AtMost
                                                             : PrintedFigure::Kind::Rounded);
    }
  }
  if (v.has("kind")) c.kind = checked_pattern(v.at("kind"));
  if (const auto rows = v.find("rows")) c.rows = read_row_sources(*rows);
  c.without_rows = v.get<std::string>("without_rows", "no per-item rows printed");
  c.otherwise = v.get<std::string>("otherwise", "no recomputation known for this figure");
  for (const auto& [key, kind] : v.at("kinds").entries()) c.kinds.emplace_back(key, read_kind(kind, c, key));
  return c;
}

AuditRowFigure read_row_figure(const Value& v, std::size_t cells) {
  v.expect_keys({"quantity", "family", "printed", "empty_cell", "try"});
  AuditRowFigure f;
  f.quantity = checked_pattern(v.at("quantity"));
  f.family = checked_pattern(v.at("family"));
  f.printed = checked_pattern(v.at("printed"));
  f.skip_empty = read_skip_empty(v, false);
  f.definitions = read_definitions(v.at("try"), true);
  check_columns(v.at("try"), f.definitions, cells);
  return f;
}

AuditRowCheck read_row_check(const Value& v) {
  v.expect_keys({"each_row", "label", "columns", "cells", "figures"});
  AuditRowCheck c;
  c.table = v.required<std::string>("each_row");
  c.label = v.required<std::string>("label");
  if (const auto columns = v.find("columns")) c.columns = checked_pattern(*columns);
  c.cells = checked_patterns(v.at("cells"));
  if (c.cells.empty() || c.cells.size() > kMaxAuditColumns)
    v.fail_at("cells", fmt::format("expected 1 to {} columns", kMaxAuditColumns));
  for (const auto& f : v.at("figures").items()) c.figures.push_back(read_row_figure(f, c.cells.size()));
  return c;
}

AuditPaper read_paper(const Value& v) {
  v.expect_keys({"paper", "checks"});
  AuditPaper p;
  p.paper = v.required<std::string>("paper");
  for (const auto& check : v.at("checks").items()) {
    check.expect_map();
    if (check.has("summary") == check.has("each_row")) check.fail("expected a summary or an each_row check");
    if (check.has("summary")) p.checks.emplace_back(read_summary_check(check));
    else p.checks.emplace_back(read_row_check(check));
  }
  return p;
}

AuditPlan read_plan(const yaml::Document& document) {
  const Value root(document);
  root.expect_keys({"papers"});
  AuditPlan plan;
  plan.source = document.name;
  for (const auto& paper : root.at("papers").items()) plan.papers.push_back(read_paper(paper));
  return plan;
}

}  // namespace

std::string expand_pattern(std::string_view pattern, const std::function<std::string(const std::string&)>& lookup) {
  std::string out;
  (void)walk_pattern(pattern, [&](std::string_view literal, std::string_view name) {
    out += literal;
    if (!name.empty()) out += lookup(std::string(name));
  });
  return out;
}

std::optional<AuditBindings> match_pattern(std::string_view pattern, std::string_view text) {
  std::string expression;
  std::vector<std::string> names;
  (void)walk_pattern(pattern, [&](std::string_view literal, std::string_view name) {
    for (const char c : literal) {
      if (std::string_view("\\^$.|?*+()[]{}").find(c) != std::string_view::npos) expression += '\\';
      expression += c;
    }
    if (name.empty()) return;
    expression += "([A-Za-z0-9_]+)";
    names.emplace_back(name);
  });
  std::match_results<std::string_view::const_iterator> m;
  if (!std::regex_match(text.begin(), text.end(), m, std::regex(expression))) return std::nullopt;
  AuditBindings out;
  for (std::size_t k = 0; k < names.size(); ++k) out[names[k]] = m[k + 1].str();
  return out;
}

std::string pattern_for_reader(std::string_view pattern) {
  return expand_pattern(pattern, [](const std::string& name) { return "<" + name + ">"; });
}

std::size_t AuditDefinition::columns() const noexcept {
  if (term) return term->columns;
  if (metric) return 2;
  return 0;
}

const AuditKind* AuditSummaryCheck::find_kind(const std::string& key) const {
  for (const auto& [k, kind] : kinds)
    if (k == key) return &kind;
  return nullptr;
}

AuditPlan parse_audit_plan(std::string_view text, const std::string& name) {
  return read_plan(yaml::parse_text(text, name, "audit"));
}

AuditPlan read_audit_plan(const fs::path& file) { return read_plan(yaml::parse_file(file, "audit")); }

const AuditPlan& builtin_audit_plan() {
  static const AuditPlan plan = parse_audit_plan(embedded_file(kBuiltinFile).text, std::string(kBuiltinFile));
  return plan;
}

AuditPlan audit_plan_for(const fs::path& dir) {
  const fs::path file = dir / "audit.yaml";
  return fs::exists(file) ? read_audit_plan(file) : builtin_audit_plan();
}

}  // namespace tb
