// The audit of the papers' printed figures against their own rows (see
// audit.hpp): the builder that turns the papers' knowledge (audit_papers.hpp,
// harness/audit/papers.yaml) and their tables (audit_tables.hpp) into figures,
// the figures checked in parallel (audit_engine.hpp), and the resolution of
// each family of figures to one definition. The output: audit_report.cpp.
#include "harness/audit.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <map>
#include <set>
#include <tbb/parallel_for.h>
#include <utility>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/random.hpp"
#include "harness/audit_papers.hpp"
#include "harness/audit_tables.hpp"
#include "methods/catalogue.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr int kDraws = 20000;

struct Figure {
  std::string paper, table, quantity, family;
  PrintedFigure printed;
  std::vector<RoundedCell> cells;
  std::vector<FigureCandidate> candidates;
};

// The audit's output in order: a figure still to evaluate, or a finished row.
struct Entry {
  std::optional<Figure> figure;
  AuditRow row;
};

AuditRow plain_row(std::string paper, std::string table, std::string quantity, AuditStatus status,
                   std::string note, std::string published_text = {}, double published = kNan) {
  AuditRow row;
  row.paper = std::move(paper);
  row.table = std::move(table);
  row.quantity = std::move(quantity);
  row.status = status;
  row.note = std::move(note);
  row.published_text = std::move(published_text);
  row.published = published;
  return row;
}

std::string without_prefix(std::string_view s, std::string_view prefix) {
  return std::string(s.starts_with(prefix) ? s.substr(prefix.size()) : s);
}

// "21/23": a count printed as a fraction.
bool is_count_fraction(std::string_view text) {
  const std::size_t slash = text.find('/');
  const auto digits = [](std::string_view s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
  };
  return slash != std::string_view::npos && digits(text.substr(0, slash)) && digits(text.substr(slash + 1));
}

// Recomputed values as the audit shows them: fixed decimals, "-" when not finite.
std::string number(double v, int decimals) { return format_fixed(v, decimals, "-"); }

// What a pattern's {name} stands for at one row of a sheet: a name bound
// before (by `when`, a note or the printed column), else the row's cell.
struct RowNames {
  const AuditSheet* sheet = nullptr;
  std::size_t row = 0;
  AuditBindings bound;

  std::string operator()(const std::string& name) const {
    if (const auto it = bound.find(name); it != bound.end()) return it->second;
    return sheet->text(row, name);
  }
  [[nodiscard]] std::string expand(std::string_view pattern) const {
    return expand_pattern(pattern, [this](const std::string& name) { return (*this)(name); });
  }
  void bind(const AuditBindings& more) {
    for (const auto& [k, v] : more) bound[k] = v;
  }
};

// "an empty note, 'A' or 'B'".
std::string wordings_text(const std::vector<std::pair<std::string, PrintedFigure::Kind>>& wordings) {
  std::vector<std::string> items;
  for (const auto& [w, kind] : wordings) items.push_back(w.empty() ? std::string("an empty note") : "'" + w + "'");
  if (items.size() < 2) return items.empty() ? std::string() : items[0];
  const std::string last = items.back();
  items.pop_back();
  return fmt::format("{} or {}", fmt::join(items, ", "), last);
}

// The candidates of a figure whose cells `layout` describes.
std::vector<FigureCandidate> candidates_of(const std::vector<AuditDefinition>& definitions, const AuditLayout& layout) {
  std::vector<FigureCandidate> out;
  for (const auto& d : definitions) {
    FigureCandidate c = d.count    ? constant(d.definition, static_cast<double>(layout.n))
                        : d.metric ? pair_metric(d.definition, layout.n, *d.metric)
                                   : over_rows(d.definition, layout, *d.term, d.aggregate);
    c.reuses_printed = d.explains;
    out.push_back(std::move(c));
  }
  return out;
}

// The builder runs the checks of the papers' knowledge over their tables. An
// exception while building the figures of one printed row (or one sheet of
// per-row checks) becomes one Unreadable row, and the builder goes on with
// the next.
class Builder {
 public:
  explicit Builder(const fs::path& dir) : sheets_(dir) {}

  void paper(const AuditPaper& paper) {
    for (const auto& check : paper.checks)
      std::visit([&](const auto& c) { run(paper.paper, c); }, check);
  }
  std::vector<Entry> take() { return std::move(entries_); }

 private:
  using Out = std::vector<Entry>;

  void run(const std::string& paper, const AuditSummaryCheck& check);
  void run(const std::string& paper, const AuditRowCheck& check);
  void summary_figure(Out& out, const std::string& paper, const AuditSummaryCheck& check, const AuditSheet& sheet,
                      std::size_t i, const std::string& column, RowNames names,
                      const std::optional<AuditRows>& check_rows);
  AuditRows rows_of(const std::string& paper, const std::vector<AuditRowSource>& sources, const RowNames& names);
  std::string reuses_printed(const AuditSheet& sheet, std::size_t i, const std::string& column,
                             const RowTerm& against, const std::vector<RoundedCell>& cells) const;

  const AuditSheet& sheet(const std::string& paper, const std::string& table) {
    return sheets_.get(paper + "_" + table + ".csv");
  }

  void guarded(const std::string& paper, const std::string& table, const std::string& quantity,
               const std::function<void(Out&)>& build) {
    Out local;
    try {
      build(local);
    } catch (const Error& e) {
      entries_.push_back({std::nullopt, plain_row(paper, table, quantity, AuditStatus::Unreadable, e.what())});
      return;
    }
    for (auto& entry : local) entries_.push_back(std::move(entry));
  }

  static void figure(Out& out, const std::string& paper, const std::string& table, std::string quantity,
                     std::string family, PrintedFigure printed, std::vector<RoundedCell> cells,
                     std::vector<FigureCandidate> candidates) {
    out.push_back({Figure{paper, table, std::move(quantity), std::move(family), std::move(printed),
                          std::move(cells), std::move(candidates)},
                   {}});
  }
  static void no_rows(Out& out, const std::string& paper, const std::string& table, std::string quantity,
                      const std::string& text, double value, std::string note) {
    out.push_back({std::nullopt, plain_row(paper, table, std::move(quantity), AuditStatus::NoRows,
                                           std::move(note), text, value)});
  }

  AuditSheets sheets_;
  std::vector<Entry> entries_;
};

// The rows of the first source whose `when` fits; none when no source fits or
// the sheet lacks the column the source needs.
AuditRows Builder::rows_of(const std::string& paper, const std::vector<AuditRowSource>& sources,
                           const RowNames& names) {
  for (const auto& source : sources) {
    RowNames here = names;
    bool fits = true;
    for (const auto& [name, pattern] : source.when) {
      const auto m = match_pattern(pattern, here(name));
      if (!m) {
        fits = false;
        break;
      }
      here.bind(*m);
    }
    if (!fits) continue;
    const AuditSheet& s = sheet(paper, source.sheet);
    if (!source.needs.empty() && !s.has(here.expand(source.needs))) return {};
    std::vector<std::pair<std::string, std::string>> wanted;  // item column (or pattern) -> value
    for (const auto& [key, pattern] : source.where) wanted.emplace_back(key, here.expand(pattern));
    const auto keep = [&](std::size_t r) {
      const RowNames item{&s, r, {}};
      return std::all_of(wanted.begin(), wanted.end(), [&](const auto& w) {
        return (w.first.find('{') == std::string::npos ? s.text(r, w.first) : item.expand(w.first)) == w.second;
      });
    };
    std::vector<std::string> columns;
    for (const auto& c : source.columns) columns.push_back(here.expand(c));
    AuditRows rows = gather(s, keep, columns, source.group_by);
    if (rows.n() == 0 && !source.none.empty()) fail_input(fmt::format("audit: {}: {}", s.name(), here.expand(source.none)));
    return rows;
  }
  return {};
}

void Builder::run(const std::string& paper, const AuditSummaryCheck& check) {
  const AuditSheet* summary = nullptr;
  guarded(paper, check.table, "(every figure)", [&](Out&) { summary = &sheet(paper, check.table); });
  if (!summary) return;
  std::vector<std::string> printed;  // the header's columns that hold figures, in header order
  for (const auto& column : summary->header())
    if (std::any_of(check.printed.begin(), check.printed.end(),
                    [&](const std::string& glob) { return glob_match(glob, column); }))
      printed.push_back(column);
  for (std::size_t i = 0; i < summary->rows(); ++i) {
    const RowNames row{summary, i, {}};
    guarded(paper, check.table, row.expand(check.label), [&](Out& out) {
      std::optional<AuditRows> rows;
      if (!check.rows.empty()) rows = rows_of(paper, check.rows, row);
      for (const auto& column : printed) {
        RowNames names = row;
        names.bound["name"] = without_prefix(column, "published_");
        summary_figure(out, paper, check, *summary, i, column, std::move(names), rows);
      }
    });
  }
}

void Builder::summary_figure(Out& out, const std::string& paper, const AuditSummaryCheck& check,
                             const AuditSheet& s, std::size_t i, const std::string& column, RowNames names,
                             const std::optional<AuditRows>& check_rows) {
  const std::string text = s.text(i, column);
  std::optional<RoundedCell> cell;
  if (!check.counts.empty()) {
    cell = parse_rounded(text);
    if (!cell) {
      if (!is_count_fraction(text))
        fail_input(fmt::format("audit: {} line {}: column '{}': '{}' is neither a number (its exponent within "
                               "+-{}) nor a count such as 21/23",
                               s.name(), s.line(i), column, text, kMaxDecimalExponent));
      no_rows(out, paper, check.table, names.expand(check.quantity), text, kNan, check.counts);
      return;
    }
  } else {
    cell = check.skip_empty ? s.maybe_cell(i, column) : s.cell(i, column);
    if (!cell) return;
  }
  const std::string key = names.expand(check.kind);
  const AuditKind* kind = check.find_kind(key);
  PrintedFigure::Kind printed_kind = PrintedFigure::Kind::Rounded;
  if (!check.note_column.empty()) {
    // Only the wordings the knowledge names are read: any other note throws
    // (an Unreadable row naming the file, line and note), never a default.
    const std::string note = s.text(i, check.note_column);
    if (kind && !kind->note.empty()) {
      const auto m = match_pattern(kind->note, note);
      if (!m)
        fail_input(fmt::format("audit: {} line {}: column '{}': '{}' is not a note the audit knows for {} "
                               "(expected '{}')",
                               s.name(), s.line(i), check.note_column, note, key, pattern_for_reader(kind->note)));
      names.bind(*m);
    } else {
      const auto w = std::find_if(check.note_wordings.begin(), check.note_wordings.end(),
                                  [&](const auto& x) { return x.first == note; });
      if (w == check.note_wordings.end())
        fail_input(fmt::format("audit: {} line {}: column '{}': '{}' is not a note the audit knows (expected {})",
                               s.name(), s.line(i), check.note_column, note, wordings_text(check.note_wordings)));
      printed_kind = w->second;
    }
  }
  const PrintedFigure printed = printed_figure(*cell, text, printed_kind);
  const std::string quantity = names.expand(check.quantity);
  std::optional<AuditRows> rows = check_rows;
  if (kind && !kind->rows.empty()) rows = rows_of(paper, kind->rows, names);
  if (rows && rows->n() == 0) {
    // Some figures are checkable against others of their row (accuracy is 100 - MAPE).
    std::vector<RoundedCell> cells;
    if (kind)
      for (const auto& c : kind->summary_cells)
        if (const auto v = s.has(c) ? s.maybe_cell(i, c) : std::nullopt) cells.push_back(*v);
    if (kind && !kind->summary_cells.empty() && cells.size() == kind->summary_cells.size()) {
      const AuditLayout one_row{1, cells.size(), {}};
      figure(out, paper, check.table, quantity, names.expand(kind->family), printed, std::move(cells),
             candidates_of(kind->summary_definitions, one_row));
      return;
    }
    no_rows(out, paper, check.table, quantity, text, printed.value,
            kind && !kind->without_rows.empty() ? kind->without_rows : check.without_rows);
    return;
  }
  if (!kind) {
    no_rows(out, paper, check.table, quantity, text, printed.value, check.otherwise);
    return;
  }
  figure(out, paper, check.table, quantity, names.expand(kind->family), printed, rows->cells(),
         candidates_of(kind->definitions, rows->layout()));
}

// What an explanation names: the printed value it reuses, and where the row's
// own cells contradict it (the printed abs_error against |estimate - truth|),
// the value they give.
std::string Builder::reuses_printed(const AuditSheet& s, std::size_t i, const std::string& column,
                                    const RowTerm& against, const std::vector<RoundedCell>& cells) const {
  const RoundedCell cell = s.cell(i, column);
  const PrintedFigure printed = printed_figure(cell, s.text(i, column));
  std::array<double, kMaxAuditColumns> values{};
  std::array<Interval, kMaxAuditColumns> boxes{};
  for (std::size_t k = 0; k < cells.size(); ++k) {
    values[k] = cells[k].value;
    boxes[k] = {cells[k].value - cells[k].half_unit, cells[k].value + cells[k].half_unit};
  }
  const std::string what = "the printed " + without_prefix(column, "published_");
  if (printed.overlaps(against.range(boxes))) return fmt::format("{} {}", what, printed.text);
  return fmt::format("{} {}, which its own truth and estimate contradict ({})", what, printed.text,
                     number(against.value(values), decimals_of(cell.half_unit)));
}

void Builder::run(const std::string& paper, const AuditRowCheck& check) {
  guarded(paper, check.table, check.label, [&](Out& out) {
    const AuditSheet& s = sheet(paper, check.table);
    // One pass over the rows per header column the check's pattern fits.
    std::vector<AuditBindings> passes;
    if (check.columns.empty()) passes.emplace_back();
    else
      for (const auto& column : s.header())
        if (const auto m = match_pattern(check.columns, column)) passes.push_back(*m);
    const AuditLayout one_row{1, check.cells.size(), {}};
    for (const auto& bound : passes)
      for (std::size_t i = 0; i < s.rows(); ++i) {
        const RowNames names{&s, i, bound};
        std::optional<std::vector<RoundedCell>> cells;
        for (const auto& f : check.figures) {
          const std::string column = names.expand(f.printed);
          const auto printed = f.skip_empty ? s.maybe_cell(i, column) : std::optional(s.cell(i, column));
          if (!printed) continue;
          if (!cells) {
            cells.emplace();
            for (const auto& c : check.cells) cells->push_back(s.cell(i, names.expand(c)));
          }
          std::vector<FigureCandidate> candidates = candidates_of(f.definitions, one_row);
          for (std::size_t k = 0; k < candidates.size(); ++k)
            if (const auto& d = f.definitions[k]; !d.explains_printed.empty())
              candidates[k].reuses_printed =
                  reuses_printed(s, i, names.expand(d.explains_printed), *d.explains_against, *cells);
          figure(out, paper, check.table, names.expand(f.quantity), names.expand(f.family),
                 printed_figure(*printed, s.text(i, column)), *cells, std::move(candidates));
        }
      }
  });
}

// ------------------------------------------------------- family resolution

// Turns evaluated figures into rows. Only the candidates that decide (every
// one but the explanations, see audit.hpp) give a figure its status and a
// family its definition: each family first gets the deciding definition
// consistent with most of its figures (ties: the order tried, then the
// higher total probability); a figure it does not reproduce gets the
// likeliest deciding definition that does, else it is a mismatch shown with
// the closest. Explanations that reproduce a figure are named in its note.
// Notes about the family as a whole go on its first row only.
std::vector<AuditRow> resolve(std::vector<Entry>& entries, const std::vector<std::vector<AuditCandidate>>& results) {
  struct Score {
    std::size_t consistent = 0;
    double probability = 0.0;
    std::size_t order = 0;
  };
  std::map<std::string, std::map<std::string, Score>> families;  // family -> deciding definition -> score
  std::map<std::string, std::size_t> family_size;
  std::set<std::string> explained_families;  // families with explanation candidates
  for (std::size_t k = 0; k < entries.size(); ++k) {
    if (!entries[k].figure) continue;
    const std::string key = entries[k].figure->paper + "/" + entries[k].figure->family;
    ++family_size[key];
    for (std::size_t c = 0; c < results[k].size(); ++c) {
      if (results[k][c].explanation_only) {
        explained_families.insert(key);
        continue;
      }
      Score& s = families[key][results[k][c].definition];
      s.consistent += results[k][c].consistent ? 1 : 0;
      s.probability += results[k][c].probability;
      s.order = c;
    }
  }
  const auto family_choice = [&](const std::string& key) -> std::string {
    const auto& scores = families[key];
    if (scores.empty()) return {};
    const auto best = std::max_element(scores.begin(), scores.end(), [](const auto& a, const auto& b) {
      if (a.second.consistent != b.second.consistent) return a.second.consistent < b.second.consistent;
      if (a.second.order != b.second.order) return a.second.order > b.second.order;
      return a.second.probability < b.second.probability;
    });
    return best->first;
  };

  std::vector<AuditRow> rows;
  std::set<std::string> noted_families;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    if (!entries[k].figure) {
      rows.push_back(std::move(entries[k].row));
      continue;
    }
    const Figure& f = *entries[k].figure;
    const auto& cands = results[k];
    const std::string key = f.paper + "/" + f.family;
    const std::string preferred = family_choice(key);
    const int dec = display_decimals(f.printed.text);
    const std::size_t none = cands.size();
    const auto decides = [&](std::size_t c) { return !cands[c].explanation_only; };

    std::size_t chosen = none;
    for (std::size_t c = 0; c < cands.size(); ++c)
      if (decides(c) && cands[c].definition == preferred && cands[c].consistent) chosen = c;
    if (chosen == none) {  // the family's definition fails here: the likeliest that fits
      for (std::size_t c = 0; c < cands.size(); ++c)
        if (decides(c) && cands[c].consistent && (chosen == none || cands[c].probability > cands[chosen].probability))
          chosen = c;
    }
    const bool consistent = chosen != none;
    if (!consistent) {  // the closest deciding definition (any, where none decides)
      bool any_decides = false;
      for (std::size_t c = 0; c < cands.size(); ++c) any_decides = any_decides || decides(c);
      for (std::size_t c = 0; c < cands.size(); ++c) {
        if (any_decides && !decides(c)) continue;
        if (chosen == none || f.printed.gap(cands[c].range) < f.printed.gap(cands[chosen].range)) chosen = c;
      }
    }

    AuditRow row;
    row.paper = f.paper;
    row.table = f.table;
    row.quantity = f.quantity;
    row.published_text = f.printed.text;
    row.published = f.printed.value;
    row.status = consistent ? AuditStatus::Match : AuditStatus::Mismatch;
    row.match = consistent;
    if (chosen != none) {
      row.recomputed = cands[chosen].recomputed;
      row.recomputed_range = cands[chosen].range;
      row.probability = cands[chosen].probability;
      row.relative_probability = cands[chosen].relative_probability;
      row.definition = cands[chosen].definition;
    }

    std::vector<std::string> notes;
    const auto describe = [&](const AuditCandidate& c) {
      return fmt::format("{} = {} [{}, {}]", c.definition, number(c.recomputed, dec), number(c.range.low, dec),
                         number(c.range.high, dec));
    };
    // Explanations that reproduce the figure.
    std::vector<std::size_t> explained;
    for (std::size_t c = 0; c < cands.size(); ++c)
      if (!decides(c) && cands[c].consistent) explained.push_back(c);
    if (!consistent) {
      for (const std::size_t c : explained)
        notes.push_back(fmt::format("reproduced only from {}: {}", f.candidates[c].reuses_printed, describe(cands[c])));
      notes.push_back(explained.empty()
                          ? "no definition tried reproduces the printed figure; the closest is shown"
                          : "no definition computed from truth and estimate reproduces it; the closest is shown");
    }
    std::vector<std::string> others;
    for (std::size_t c = 0; c < cands.size(); ++c) {
      if (c == chosen) continue;
      if (consistent ? decides(c) && cands[c].consistent
                     : std::find(explained.begin(), explained.end(), c) == explained.end())
        others.push_back(describe(cands[c]));
    }
    if (!others.empty())
      notes.push_back(fmt::format("{}: {}", consistent ? "also consistent" : "others", fmt::join(others, "; ")));
    if (consistent)
      for (const std::size_t c : explained)
        notes.push_back(fmt::format("also reproduced from {}; an explanation, not a check: {}, P {:.3f}",
                                    f.candidates[c].reuses_printed, describe(cands[c]), cands[c].probability));
    if (consistent && cands[chosen].definition != preferred)
      notes.push_back(fmt::format("the other figures of its kind follow '{}'", preferred));
    const std::size_t size = family_size[key];
    const bool first_of_family = noted_families.insert(key).second;
    if (first_of_family && size > 1 && families[key].size() > 1) {
      std::size_t fitting_all = 0;
      for (const auto& [definition, score] : families[key]) fitting_all += score.consistent == size ? 1 : 0;
      const Score& score = families[key][preferred];
      const std::string_view only_explain =
          explained_families.count(key) ? " (those that reuse the paper's printed columns explain, not decide)" : "";
      if (score.consistent < size)
        notes.push_back(fmt::format("'{}' fits {} of the {} figures of its kind; no definition tried fits more{}",
                                    preferred, score.consistent, size, only_explain));
      else if (fitting_all == 1)
        notes.push_back(fmt::format("'{}' is the only definition tried that fits all {} figures of its kind{}",
                                    preferred, size, only_explain));
      else
        notes.push_back(fmt::format("{} definitions tried fit all {} figures of its kind; '{}' is tried first{}",
                                    fitting_all, size, preferred, only_explain));
    }
    row.note = fmt::format("{}", fmt::join(notes, ". "));
    row.candidates = cands;
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

std::vector<AuditRow> audit_paper_tables(const fs::path& dir, std::uint64_t seed) {
  if (!fs::is_directory(dir)) fail_input(fmt::format("audit: {}: not a directory", dir.string()));
  return audit_paper_tables(dir, audit_plan_for(dir), seed);
}

std::vector<AuditRow> audit_paper_tables(const fs::path& dir, const AuditPlan& plan, std::uint64_t seed) {
  if (!fs::is_directory(dir)) fail_input(fmt::format("audit: {}: not a directory", dir.string()));
  Builder builder(dir);
  for (const auto& paper : plan.papers) builder.paper(paper);
  std::vector<Entry> entries = builder.take();

  // Figures in parallel: each has its own seed, derived from its name (so that
  // adding a figure changes no other), and the results do not depend on the
  // scheduling.
  std::vector<std::vector<AuditCandidate>> results(entries.size());
  tbb::parallel_for(std::size_t{0}, entries.size(), [&](std::size_t k) {
    if (!entries[k].figure) return;
    const Figure& f = *entries[k].figure;
    results[k] = check_figure(f.printed, f.cells, f.candidates, derive_seed(seed, f.paper + "/" + f.table, f.quantity),
                              kDraws);
  });
  return resolve(entries, results);
}

}  // namespace tb
