// The sections of an experiment's report (experiment_report.hpp): markdown
// built from our run and the paper-table CSVs the experiment file names.
#include "harness/experiment_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <functional>
#include <limits>
#include <optional>
#include <regex>
#include <set>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/parse.hpp"
#include "core/units.hpp"
#include "harness/calibration.hpp"
#include "harness/metrics.hpp"
#include "harness/outputs.hpp"

namespace tb::internal {
namespace {

namespace fs = std::filesystem;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Issue 17: a figure of ours on fewer items than this is not set beside a paper's.
constexpr std::size_t kMinComparable = 5;

// Report tables: four significant digits, "–" for a missing value.
std::string num(double v) { return format_significant(v, 4); }

// The CSV's value of column `name` in `row`, or "".
std::string cell(const CsvTable& t, const std::vector<std::string>& row, std::string_view name) {
  const int c = t.column(name);
  return c < 0 ? std::string() : row[static_cast<std::size_t>(c)];
}

// A row of another species than the preset's (the CSV's species column, where
// it has one) is not ours to compare.
bool other_species(const CsvTable& t, const std::vector<std::string>& row, std::string_view species) {
  const std::string sp = cell(t, row, "species");
  return !sp.empty() && sp != species;
}

// Our trait id for a CSV trait name (`traits` maps the names that differ).
std::string our_trait(const std::map<std::string, std::string>& traits, const std::string& csv_trait) {
  const auto t = traits.find(csv_trait);
  return t == traits.end() ? csv_trait : t->second;
}

// The method `methods` names for a CSV trait, or for our trait; nullopt for a
// trait the experiment does not measure.
std::optional<std::string> method_of(const std::map<std::string, std::string>& methods, const std::string& csv_trait,
                                     const std::string& trait) {
  if (auto m = methods.find(csv_trait); m != methods.end()) return m->second;
  if (auto m = methods.find(trait); m != methods.end()) return m->second;
  return std::nullopt;
}

// "sample_{sample}" with {col} replaced by the row's cells.
std::string expand(const std::string& pattern, const CsvTable& t, const std::vector<std::string>& row,
                   const std::string& file) {
  std::string out;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '{') {
      out += pattern[i];
      continue;
    }
    const auto close = pattern.find('}', i);
    if (close == std::string::npos) fail_input(fmt::format("experiment: group pattern '{}' has an open brace", pattern));
    const std::string col = pattern.substr(i + 1, close - i - 1);
    if (t.column(col) < 0) fail_input(fmt::format("experiment: {} has no column '{}' (group pattern '{}')", file, col, pattern));
    out += cell(t, row, col);
    i = close;
  }
  return out;
}

// SI per unit of a published table's values ("cm" -> 0.01, "cm2" -> 1e-4).
double si_per_published_unit(const std::string& unit, const std::string& file) {
  return si_per_unit(unit, "published table " + file);
}

// Leaf area accuracy of one row, %, mvs-ornamentals eq. 7 (per leaf).
double row_value(const ResultRow& r, const std::string& metric) {
  const double t = *r.truth, e = *r.estimate;
  if (metric == "laa") return 100.0 * (1.0 - std::abs(e - t) / t);
  if (metric == "mape") return 100.0 * std::abs(e - t) / t;
  return kNan;
}

// Units per SI of a fitted quantity's length-based unit (rmse_unit: "cm2" ->
// 1e4); NaN for another unit (g), whose fit is not ours to redo.
double per_si_of_fit_unit(const std::string& unit) {
  const UnitInfo* u = find_unit(unit);
  return u && u->length_power > 0 ? 1.0 / u->si_per_unit : kNan;
}

// A printed model "y = a x + b", "y = a x - b", "y = a x^p", "y = a x^p +- c"
// (lettuce-kinect Table 3; a absent: 1), as a function; nullopt for another
// form.
std::optional<std::function<double(double)>> published_model(const std::string& formula) {
  static const std::regex re(R"(^\s*y\s*=\s*([-+]?[0-9.]+)?\s*x(?:\^([-+]?[0-9.]+))?\s*(?:([-+])\s*([0-9.]+))?\s*$)");
  std::smatch m;
  if (!std::regex_match(formula, m, re)) return std::nullopt;
  const double a = m[1].matched ? std::stod(m[1].str()) : 1.0;
  const double p = m[2].matched ? std::stod(m[2].str()) : 1.0;
  const double c = m[4].matched ? (m[3].str() == "-" ? -1.0 : 1.0) * std::stod(m[4].str()) : 0.0;
  return [a, p, c](double x) { return a * std::pow(x, p) + c; };
}

// The published formula applied to our measured x against our reference y,
// in the paper's units: its RMSE, or a flag when it gives a reference that
// cannot be (y <= 0 for a height, area or volume: a broken transcription or
// print, from which nothing is concluded).
std::string published_at_our_x(const std::string& formula, const std::vector<double>& xs,
                               const std::vector<double>& ys, const std::string& unit) {
  const auto f = published_model(formula);
  if (!f) return "not evaluated (formula not of the form y = a x^p + c)";
  std::size_t non_positive = 0;
  double ss = 0.0, lo = kNan, hi = kNan;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double y = (*f)(xs[i]);
    if (!(y > 0.0)) ++non_positive;
    lo = std::isfinite(lo) ? std::min(lo, y) : y;
    hi = std::isfinite(hi) ? std::max(hi, y) : y;
    ss += (y - ys[i]) * (y - ys[i]);
  }
  if (non_positive > 0)
    return fmt::format("**flagged**: gives y <= 0 for {} of our {} x (y from {} to {} {}); a reference cannot be: "
                       "the printed formula is doubtful, nothing is concluded from it",
                       non_positive, xs.size(), num(lo), num(hi), unit);
  return fmt::format("RMSE {} {}", num(std::sqrt(ss / static_cast<double>(xs.size()))), unit);
}

}  // namespace

std::string segmentation_table(const PipelineResult& r) {
  std::string md;
  // Leaf pipelines (and plant pipelines without a leaf segmentation) have
  // nothing to match: no table unless a plant was scored or stopped.
  if (std::none_of(r.plants.begin(), r.plants.end(),
                   [](const PlantRecord& p) { return p.segmentation.has_value() || !p.ok; }))
    return md;
  for (const auto& p : r.plants) {
    if (md.empty())
      md = "\n## Segmentation per plant (harness/organ_match.hpp rules)\n\n| plant | group | status | leaves found / "
           "true | predicted | leaf precision | leaf recall | stem precision | stem recall |\n| --- | --- | --- | "
           "---: | ---: | ---: | ---: | ---: | ---: |\n";
    if (!p.segmentation) {
      md += fmt::format("| {} | {} | {} | | | | | | |\n", p.plant_id, p.group, p.ok ? "not scored" : "stopped: " + p.error);
      continue;
    }
    const auto& g = *p.segmentation;
    md += fmt::format("| {} | {} | ok | {}/{} | {} | {} | {} | {} | {} |\n", p.plant_id, p.group, g.leaves_found,
                      g.leaves_true, g.leaves_predicted, format_fixed(g.leaf_precision, 3),
                      format_fixed(g.leaf_recall, 3), format_fixed(g.stem_precision, 3),
                      format_fixed(g.stem_recall, 3));
  }
  return md;
}

namespace {

// A plant's value of a target's figure; NaN when the plant was not scored
// (stopped, or no segmentation / registration step).
double plant_value(const PipelineResult& r, const PlantRecord& p, const std::string& what) {
  if (what == "point_rms_m" || what == "plant_point_rms_m") {
    const std::string key = what == "point_rms_m" ? "point_rms" : "plant_point_rms";
    double v = kNan;  // the plant's last registration step
    for (const auto& s : r.stages)
      if (s.plant_id == p.plant_id && s.ok && s.report.values.contains(key)) v = s.report.values.at(key);
    return v;
  }
  if (!p.segmentation) return kNan;
  const auto& g = *p.segmentation;
  if (what == "leaves_found") return static_cast<double>(g.leaves_found);
  if (what == "leaf_precision") return g.leaf_precision;
  if (what == "leaf_recall") return g.leaf_recall;
  if (what == "stem_precision") return g.stem_precision;
  if (what == "stem_recall") return g.stem_recall;
  throw Error("target: no per-plant figure '" + what + "'");
}

bool within(double v, const TargetSpec& t) {
  return std::isfinite(v) && (!t.min || v >= *t.min) && (!t.max || v <= *t.max);
}

std::string shown(double v, const std::string& what) {
  if (!std::isfinite(v)) return "not scored";
  if (what == "leaves_found") return format_fixed(v, 0);
  if (what == "point_rms_m" || what == "plant_point_rms_m") return format_fixed(v * 1e3, 1) + " mm";
  return format_fixed(v, 3);
}

std::string bound(const TargetSpec& t) {
  const bool mm = t.what == "point_rms_m" || t.what == "plant_point_rms_m";
  const auto b = [&](double v) { return mm ? format_fixed(v * 1e3, 1) + " mm" : num(v); };
  std::string s;
  if (t.min) s += ">= " + b(*t.min);
  if (t.max) s += std::string(s.empty() ? "" : ", ") + "<= " + b(*t.max);
  return s;
}

}  // namespace

std::string reference_truth_section(const ExperimentSpec& e, const Configured& main) {
  if (e.reference_truth.empty()) return "";
  std::string md =
      "\n## Reference truth (the papers' instruments)\n\n"
      "The papers scored their methods against references measured by hand (a ruler, an inclinometer, an image of "
      "the flattened leaf, water displacement), not against the exact value. Where this experiment lists the "
      "paper's protocol, each trait's **reference truth** is the exact truth passed through a model of that "
      "instrument (harness/reference_truth.hpp): reading = exact (1 + relative bias + relative sd z2) + bias + sd "
      "z1, rounded to the resolution; z1, z2 standard normal, seeded by the experiment's seed, the sample and the "
      "trait. The published tables and fits below score ours against it, the exact-truth figures beside. Per "
      "sample and trait, both values: [reference_truth.csv](reference_truth.csv). The last three columns: the "
      "reference minus the exact truth over this run's samples.\n\n"
      "| trait | instrument | resolution | sd | relative sd | bias | relative bias | source | n | mean (ref − exact) | "
      "sd (ref − exact) | mean \\|ref − exact\\| / exact % |\n"
      "| --- | --- | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: | ---: | ---: |\n";
  for (const auto& [trait, m] : e.reference_truth) {
    const auto u = display_unit(trait);
    std::set<std::string> seen;
    double sum = 0.0, sum2 = 0.0, rel = 0.0;
    std::size_t n = 0, n_rel = 0;
    for (const auto& r : main.run.rows) {
      if (r.trait != trait || !r.truth || !seen.insert(r.sample_id).second) continue;
      const double d = reference_value(m, *r.truth, e.seed, r.sample_id, trait) - *r.truth;
      sum += d;
      sum2 += d * d;
      ++n;
      if (*r.truth != 0.0) rel += 100.0 * std::abs(d) / std::abs(*r.truth), ++n_rel;
    }
    const double mean = n ? sum / static_cast<double>(n) : kNan;
    const double sd = n > 1 ? std::sqrt(std::max(0.0, (sum2 - static_cast<double>(n) * mean * mean) /
                                                          static_cast<double>(n - 1)))
                            : kNan;
    const auto in_unit = [&](double v) { return fmt::format("{} {}", num(v * u.per_si), u.name); };
    const auto cell_text = [](std::string t) {  // a '|' of the text would end the table cell
      for (std::size_t i = t.find('|'); i != std::string::npos; i = t.find('|', i + 2)) t.insert(i, "\\");
      return t;
    };
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", trait_id(trait), cell_text(m.instrument),
                      in_unit(m.resolution), in_unit(m.sd), num(m.relative_sd), in_unit(m.bias), num(m.relative_bias),
                      cell_text(m.source), n, n ? in_unit(mean) : "–", n > 1 ? in_unit(sd) : "–",
                      n_rel ? num(rel / static_cast<double>(n_rel)) : "–");
  }
  return md;
}

std::string targets_section(const ExperimentSpec& e, const PipelineResult& r) {
  if (e.targets.empty()) return "";
  std::string rows;
  int missed = 0;
  for (const auto& t : e.targets) {
    std::string who, ours;
    bool met = true;
    if (t.what == "leaves_found_fraction") {
      std::size_t found = 0, truth = 0;
      for (const auto& p : r.plants) {
        if (p.segmentation) found += p.segmentation->leaves_found;
        truth += p.segmentation ? p.segmentation->leaves_true : p.listed_leaves;  // a stopped plant's leaves count
        met = met && p.segmentation.has_value();  // a stopped plant's leaves are not found
      }
      const double f = truth ? static_cast<double>(found) / static_cast<double>(truth) : kNan;
      met = met && within(f, t);
      who = "all plants";
      ours = fmt::format("{} ({} of {})", format_fixed(f, 3), found, truth);
    } else if (t.sample > 0) {
      const auto i = static_cast<std::size_t>(t.sample - 1);
      if (i >= r.plants.size()) {
        met = false;
        who = fmt::format("plant {}", t.sample);
        ours = "no such plant";
      } else {
        const auto& p = r.plants[i];
        const double v = plant_value(r, p, t.what);
        met = within(v, t);
        who = p.plant_id;
        ours = shown(v, t.what);
        if (t.what == "leaves_found" && p.segmentation) {
          // How the rest were lost, from the same matching.
          const auto& g = *p.segmentation;
          // Predicted leaves neither matched nor spurious have a majority
          // true leaf they do not match: fragments.
          const std::size_t fragments = g.leaves_predicted - std::min(g.leaves_predicted, g.leaves_found + g.leaves_spurious);
          ours += fmt::format(" of {} ({} predicted: {} matched, {} fragments of a true leaf, {} spurious; {} merging two "
                              "or more true leaves; {} true leaves split)",
                              g.leaves_true, g.leaves_predicted, g.leaves_found, fragments, g.leaves_spurious,
                              g.leaves_merged, g.leaves_split);
        }
        if (!p.ok) ours += " (stopped: " + p.error + ")";
      }
    } else {
      // Every plant: the range over the plants, and those that miss it.
      double lo = kNan, hi = kNan;
      std::vector<std::string> misses;
      for (const auto& p : r.plants) {
        const double v = plant_value(r, p, t.what);
        if (std::isfinite(v)) {
          lo = std::isfinite(lo) ? std::min(lo, v) : v;
          hi = std::isfinite(hi) ? std::max(hi, v) : v;
        }
        if (!within(v, t)) misses.push_back(fmt::format("{} {}", p.plant_id, shown(v, t.what)));
      }
      met = misses.empty() && !r.plants.empty();
      ours = r.plants.empty() ? "no plants"
                              : fmt::format("{} to {}", shown(lo, t.what), shown(hi, t.what));
      if (!misses.empty()) ours += fmt::format("; missed by {} of {}", misses.size(), r.plants.size());
      who = "every plant";
    }
    missed += met ? 0 : 1;
    rows += fmt::format("| {} | {} | {} | {} | {} | {} |\n", t.what, who, bound(t), ours, met ? "met" : "**not met**",
                        t.source);
  }
  std::string md = fmt::format("\n## Targets: what the paper's pipeline achieved on its plants\n\n**{} of {} targets "
                               "{}.**\n\n| figure | plants | target | ours | | the paper |\n| --- | --- | --- | --- | --- | --- |\n",
                               missed == 0 ? e.targets.size() : static_cast<std::size_t>(missed), e.targets.size(),
                               missed == 0 ? "met" : "not met");
  return md + rows;
}

// Rotation and translation RMS / max over the views and the point RMS, with
// the value before the step where the stage reports one (reg.icp).
std::string registration_table(const PipelineResult& r) {
  std::string md;
  const auto value = [](const StageRecord& s, const std::string& key) {
    const auto it = s.report.values.find(key);
    return it == s.report.values.end() ? kNan : it->second;
  };
  const auto pair = [](double before, double after, double scale, int digits) {
    if (!std::isfinite(after)) return std::string("–");
    if (!std::isfinite(before)) return format_fixed(after * scale, digits);
    return format_fixed(before * scale, digits) + " → " + format_fixed(after * scale, digits);
  };
  for (const auto& s : r.stages) {
    if (!s.ok || !s.report.values.contains("rotation_rms_deg")) continue;
    if (md.empty())
      md = "\n## Registration residual against the true poses (per plant; before → after where the step refines)\n\n"
           "| plant | step | views | rotation RMS ° | rotation max ° | translation RMS mm | translation max mm | "
           "point RMS mm | plant points' RMS mm |\n| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    md += fmt::format("| {} | {} {} | {} | {} | {} | {} | {} | {} | {} |\n", s.plant_id, s.step + 1, s.stage,
                      format_fixed(value(s, "views"), 0),
                      pair(value(s, "rotation_rms_deg_before"), value(s, "rotation_rms_deg"), 1.0, 3),
                      pair(value(s, "rotation_max_deg_before"), value(s, "rotation_max_deg"), 1.0, 3),
                      pair(value(s, "translation_rms_before"), value(s, "translation_rms"), 1e3, 2),
                      pair(value(s, "translation_max_before"), value(s, "translation_max"), 1e3, 2),
                      pair(value(s, "point_rms_before"), value(s, "point_rms"), 1e3, 2),
                      pair(value(s, "plant_point_rms_before"), value(s, "plant_point_rms"), 1e3, 2));
  }
  return md;
}

// A per-item table: the paper's rows (its items, truth, estimate, error)
// and, beside them, ours in sample order (our items are other plants and
// leaves: the layout compares, the rows do not pair), per method and trait,
// with the mean relative error of each side at the foot.
std::string rows_section(const ExperimentSpec& e, const RowsSpec& spec, const Configured& main,
                         const ExperimentContext& ctx) {
  const CsvTable table = read_csv(ctx.paper_tables / spec.file);
  const auto need = [&](const std::string& col) {
    if (!col.empty() && table.column(col) < 0)
      fail_input(fmt::format("experiment {}: {} has no column '{}'", e.name, spec.file, col));
  };
  for (const auto& c : spec.item) need(c);
  need(spec.unit_column);
  if (spec.trait.empty()) need("trait");
  struct PaperRow {
    std::string item, truth, estimate, error;
  };
  struct Series {
    std::string method, trait, unit;
    std::vector<PaperRow> rows;
  };
  std::vector<Series> series;
  const auto add = [&](const std::string& method, const std::string& trait, const std::string& unit, PaperRow row) {
    auto it = std::find_if(series.begin(), series.end(),
                           [&](const Series& s) { return s.method == method && s.trait == trait; });
    if (it == series.end()) it = series.insert(series.end(), Series{method, trait, unit, {}});
    it->rows.push_back(std::move(row));
  };
  const auto relative = [&](double truth, double estimate) {
    return spec.absolute ? std::abs(estimate - truth) : 100.0 * std::abs(estimate - truth) / std::abs(truth);
  };
  const std::string species(find_preset(e.preset).species);
  const auto paper_error = [&](const std::vector<std::string>& row, const std::string& est_col,
                               const std::string& err_col) {
    if (!err_col.empty())
      if (std::string printed = cell(table, row, err_col); !printed.empty()) return printed;
    const std::string ts = spec.truth.empty() ? "" : cell(table, row, spec.truth);
    const std::string vs = est_col.empty() ? "" : cell(table, row, est_col);
    if (ts.empty() || vs.empty()) return std::string();
    const double t = std::atof(ts.c_str()), v = std::atof(vs.c_str());
    return t != 0.0 || spec.absolute ? format_fixed(relative(t, v), 2) : std::string();
  };
  const auto text = [&](const std::vector<std::string>& row, const std::string& col) {
    return col.empty() ? std::string("–") : cell(table, row, col);
  };
  for (const auto& row : table.rows) {
    if (other_species(table, row, species)) continue;
    std::string item;
    for (const auto& c : spec.item) item += (item.empty() ? "" : " / ") + cell(table, row, c);
    const std::string unit = spec.unit_column.empty() ? spec.unit : cell(table, row, spec.unit_column);
    (void)si_per_published_unit(unit, spec.file);
    if (!spec.columns.empty()) {
      for (const auto& [method, cols] : spec.columns) {
        need(cols.first);
        need(cols.second);
        add(method, spec.trait, unit,
            {item, text(row, spec.truth), text(row, cols.first), paper_error(row, cols.first, cols.second)});
      }
      continue;
    }
    need(spec.truth);
    need(spec.estimate);
    need(spec.error);
    const std::string csv_trait = spec.trait.empty() ? cell(table, row, "trait") : spec.trait;
    const std::string trait = our_trait(spec.traits, csv_trait);
    const auto method = method_of(spec.methods, csv_trait, trait);
    if (!method) continue;  // a trait this experiment does not measure
    add(*method, trait, unit,
        {item, text(row, spec.truth), text(row, spec.estimate), paper_error(row, spec.estimate, spec.error)});
  }
  std::string md = fmt::format("\n## {} ({}): the paper's rows beside ours\n\nOur items are other plants (and "
                               "leaves) than the paper's: the columns compare, the rows do not pair. Ours in sample "
                               "order (leaf rows: the matched leaves, by plant and leaf); {} (computed for a paper row that prints none).{}\n",
                               spec.title, spec.file,
                               spec.absolute ? "difference = |estimate - truth|" : "error = |estimate - truth| / truth",
                               e.reference_truth.empty()
                                   ? ""
                                   : " Where the paper's protocol lists the trait (section \"Reference truth\"), ours "
                                     "is also scored against the reference truth, as the paper's rows were against its "
                                     "hand measurement: the last two columns.");
  for (const auto& s : series) {
    const auto trait = find_trait(s.trait);
    if (!trait) fail_input(fmt::format("experiment {}: {}: unknown trait '{}'", e.name, spec.file, s.trait));
    const double scale = si_per_published_unit(s.unit, spec.file);
    std::vector<const ResultRow*> ours;
    for (const auto& r : main.run.rows)
      if (r.method == s.method && r.trait == *trait && r.ok && r.truth && r.estimate && (spec.absolute || *r.truth != 0.0))
        ours.push_back(&r);
    std::stable_sort(ours.begin(), ours.end(),
                     [](const ResultRow* a, const ResultRow* b) { return a->sample_id < b->sample_id; });
    const std::string err = spec.absolute ? fmt::format("difference {}", s.unit) : std::string("error %");
    // With the paper's protocol (ExperimentSpec::reference_truth) ours is
    // also scored against the reference truth, as the paper's rows were
    // against its hand measurement: two more columns.
    const auto model = e.reference_truth.find(*trait);
    const bool with_ref = model != e.reference_truth.end();
    md += fmt::format("\n### `{}` {} ({})\n\n| paper: {} | truth | estimate | {} | ours: sample | truth | "
                      "estimate | {} |{}\n| --- | ---: | ---: | ---: | --- | ---: | ---: | ---: |{}\n",
                      s.method, s.trait, s.unit, spec.item.empty() ? std::string("row") : fmt::format("{}", fmt::join(spec.item, " / ")),
                      err, with_ref ? err + " vs exact" : err,
                      with_ref ? fmt::format(" reference | {} vs reference |", err) : "", with_ref ? " ---: | ---: |" : "");
    double paper_sum = 0.0, our_sum = 0.0, ref_sum = 0.0;
    std::size_t paper_n = 0, ref_n = 0;
    for (std::size_t k = 0; k < std::max(s.rows.size(), ours.size()); ++k) {
      std::string left = "| | | | ", right = with_ref ? "| | | | | | |" : "| | | | |";
      if (k < s.rows.size()) {
        const auto& p = s.rows[k];
        left = fmt::format("| {} | {} | {} | {} ", p.item, p.truth, p.estimate, p.error);
        if (!p.error.empty()) paper_sum += std::atof(p.error.c_str()), ++paper_n;
      }
      if (k < ours.size()) {
        const auto& r = *ours[k];
        const double err = relative(*r.truth, *r.estimate) / (spec.absolute ? scale : 1.0);
        our_sum += err;
        right = fmt::format("| {} | {} | {} | {} |", r.sample_id, num(*r.truth / scale), num(*r.estimate / scale),
                            format_fixed(err, 2));
        if (with_ref) {
          const double ref = reference_value(model->second, *r.truth, e.seed, r.sample_id, *trait);
          const bool defined = spec.absolute || ref != 0.0;
          if (defined) ref_sum += relative(ref, *r.estimate) / (spec.absolute ? scale : 1.0), ++ref_n;
          right += fmt::format(" {} | {} |", num(ref / scale), defined ? format_fixed(relative(ref, *r.estimate) / (spec.absolute ? scale : 1.0), 2) : "–");
        }
      }
      md += left + right + "\n";
    }
    const auto mean_of = [](double sum, std::size_t n) {
      return n == 0 ? std::string("–") : format_fixed(sum / static_cast<double>(n), 2);
    };
    md += fmt::format("| **mean** | | | **{}** | **{} rows** | | | **{}** |{}\n",
                      paper_n ? format_fixed(paper_sum / static_cast<double>(paper_n), 2) : "–", ours.size(),
                      mean_of(our_sum, ours.size()), with_ref ? fmt::format(" | **{}** |", mean_of(ref_sum, ref_n)) : "");
  }
  if (series.empty()) md += "\nNone of the table's traits is measured here.\n";
  return md;
}

namespace {

// The paper's n of a published row: its `n` column, else (PublishedSpec::
// n_from) the rows of the per-item table `n_table` that agree with the row on
// every column the two share; 0: not known.
std::size_t published_paper_n(const CsvTable& table, const std::vector<std::string>& row, const CsvTable* n_table) {
  if (table.column("n") >= 0) {
    int n = 0;
    return parse_int(cell(table, row, "n"), n) && n > 0 ? static_cast<std::size_t>(n) : 0;
  }
  if (!n_table) return 0;
  std::vector<std::pair<int, std::string>> shared;  // n_table column, this row's value
  for (std::size_t c = 0; c < table.header.size(); ++c)
    if (const int k = n_table->column(table.header[c]); k >= 0) shared.emplace_back(k, row[c]);
  std::size_t n = 0;
  for (const auto& r : n_table->rows)
    n += std::all_of(shared.begin(), shared.end(),
                     [&](const auto& kv) { return r[static_cast<std::size_t>(kv.first)] == kv.second; });
  return n;
}

std::optional<CsvTable> read_n_table(const PublishedSpec& p, const ExperimentContext& ctx) {
  if (p.n_from.empty()) return std::nullopt;
  return read_csv(ctx.paper_tables / p.n_from);
}

// The run's rows of the samples each group's paper selection keeps: per
// group, the paper's n (`paper_n_of_group`) delivered items with the largest
// truth of `trait`, ties by sample id. Rows of items not delivered
// (not_found) are not candidates.
RunResult paper_selection(const RunResult& run, Trait trait, const std::map<std::string, std::size_t>& paper_n_of_group,
                          std::map<std::string, std::size_t>& kept) {
  std::map<std::string, std::vector<std::pair<double, std::string>>> candidates;  // group -> (truth, sample)
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& r : run.rows) {
    if (r.trait != trait || !r.truth || (!r.ok && r.failure == Failure::NotFound)) continue;
    if (seen.insert({r.group, r.sample_id}).second) candidates[r.group].emplace_back(*r.truth, r.sample_id);
  }
  std::set<std::string> keep;
  for (auto& [group, items] : candidates) {
    const auto it = paper_n_of_group.find(group);
    if (it == paper_n_of_group.end()) continue;
    std::sort(items.begin(), items.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    const std::size_t n = std::min(it->second, items.size());
    kept[group] = n;
    for (std::size_t i = 0; i < n; ++i) keep.insert(items[i].second);
  }
  RunResult out = run;
  out.rows.clear();
  out.spurious_leaves.clear();  // coverage of the whole run, not of a selection
  for (const auto& r : run.rows)
    if (keep.contains(r.sample_id)) out.rows.push_back(r);
  return out;
}

// The summary rows of `run` as the experiment's report takes them.
std::vector<SummaryRow> experiment_summary(const ExperimentSpec& e, const RunResult& run, bool by_group) {
  BootstrapOptions bo;
  bo.resamples = e.bootstrap;
  bo.seed = e.seed;
  return summarize(run, bo, by_group);
}

// `exact` scored against the reference truth (ExperimentSpec::reference_truth).
Configured reference_configured(const ExperimentSpec& e, const Configured& exact) {
  Configured ref;
  ref.run = with_reference_truth(exact.run, e.reference_truth, e.seed);
  ref.summary = experiment_summary(e, ref.run, false);
  return ref;
}

// The summary row of (id, trait, group) in `rows`, or nullptr.
const SummaryRow* find_summary(const std::vector<SummaryRow>& rows, const std::string& id, const std::string& trait,
                               const std::string& group) {
  const SummaryRow* s = nullptr;
  for (const auto& x : rows)
    if (x.method == id && trait_id(x.trait) == trait && x.group == group) s = &x;
  return s;
}

// One "Against the paper" table over `main`'s rows; `selection` (when not
// empty) names the selection of rows in its title. With `exact` (the
// experiment's reference_truth is set), `main` is scored against the
// reference truth and `exact` is the same run against the exact truth,
// whose metric and MAPE stand beside.
std::string published_table(const ExperimentSpec& e, const PublishedSpec& p, const Configured& main,
                            const ExperimentContext& ctx, const std::string& selection,
                            const Configured* exact = nullptr) {
  const CsvTable table = read_csv(ctx.paper_tables / p.file);
  if ((table.column("method") < 0 && p.methods.empty()) || table.column(p.column) < 0 ||
      (p.trait.empty() && table.column("trait") < 0))
    fail_input(fmt::format("experiment {}: {} needs columns method (or published.methods), {}{}", e.name, p.file,
                           p.column, p.trait.empty() ? ", trait (or published.trait)" : ""));
  const std::string species(find_preset(e.preset).species);
  std::vector<SummaryRow> by_group, by_group_exact;
  if (!p.group.empty()) {
    by_group = experiment_summary(e, main.run, true);
    if (exact) by_group_exact = experiment_summary(e, exact->run, true);
  }
  const auto n_table = read_n_table(p, ctx);
  const auto paper_n = [&](const std::vector<std::string>& row) {
    return published_paper_n(table, row, n_table ? &*n_table : nullptr);
  };
  std::string md = fmt::format("\n## Against the paper ({}, `{}`){}{}\n\n", p.file, p.metric,
                               selection.empty() ? "" : ", " + selection,
                               exact ? ", against the reference truth (the exact truth beside)" : "");
  if (exact)
    md += fmt::format("Ours is scored twice. **vs reference**: our estimates against the reference truth, the exact "
                      "truth passed through the models of the paper's instruments in section \"Reference truth\" "
                      "(like-for-like with the paper's figure, whose reference was measured by hand); every column "
                      "without \"exact\" is against it. **vs exact**: the same estimates against the exact "
                      "synthetic truth.\n\n");
  if (!p.group.empty()) md += "Per group of samples (the paper's samples are our groups; its leaves are not ours, so "
                              "only the group figures compare).\n\n";
  md += fmt::format("n: the items each side's figure averages (ours: scored rows, of the true items there were). A row "
                    "of ours scored on fewer than {} items, or on fewer than half the paper's n, is **not comparable**: "
                    "its figures are not printed beside the paper's.{}\n\n",
                    kMinComparable,
                    p.n_from.empty() ? "" : fmt::format(" The paper's n: its rows in `{}` for the same item.", p.n_from));
  if (exact)
    md += fmt::format("| method | trait |{} published {} | ours {} vs reference [95 % CI] | ours {} vs exact | "
                      "r2_identity | MAPE % | MAPE % vs exact | RMSE | bias | n (paper / ours) |\n"
                      "| --- | --- |{} ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n",
                      p.group.empty() ? "" : " group |", p.metric, p.metric, p.metric, p.group.empty() ? "" : " --- |");
  else
    md += fmt::format("| method | trait |{} published {} | ours {} [95 % CI] | r2_identity | MAPE % | RMSE | bias | n (paper / ours) |\n"
                      "| --- | --- |{} ---: | ---: | ---: | ---: | ---: | ---: | --- |\n",
                      p.group.empty() ? "" : " group |", p.metric, p.metric, p.group.empty() ? "" : " --- |");
  const std::string blank_exact = exact ? " | |" : "";  // the exact columns of a row without figures
  std::set<std::string> shown_groups;
  for (const auto& row : table.rows) {
    if (other_species(table, row, species)) continue;
    const std::string csv_trait = p.trait.empty() ? cell(table, row, "trait") : p.trait;
    const std::string trait = our_trait(p.traits, csv_trait);
    std::string id;
    if (table.column("method") >= 0) {
      id = p.method_prefix + cell(table, row, "method");
    } else if (const auto method = method_of(p.methods, csv_trait, trait)) {
      id = *method;
    } else {
      continue;  // a trait of the paper's that this experiment does not measure
    }
    const std::string group = p.group.empty() ? std::string() : expand(p.group, table, row, p.file);
    const SummaryRow* s = find_summary(p.group.empty() ? main.summary : by_group, id, trait, group);
    const SummaryRow* s_exact =
        exact ? find_summary(p.group.empty() ? exact->summary : by_group_exact, id, trait, group) : nullptr;
    const std::string gcol = p.group.empty() ? "" : fmt::format(" {} |", group);
    const std::string published = cell(table, row, p.column);
    if (!s) {
      md += fmt::format("| `{}` | {} |{} {} | no rows (not run, or no leaf matched) |{} | | | | |\n", id, trait, gcol,
                        published, blank_exact);
      continue;
    }
    shown_groups.insert(group);
    // Dimensional metrics in the published column's unit.
    double scale = 1.0;
    std::string unit_note;
    if (p.metric == "mae" || p.metric == "rmse" || p.metric == "bias" || p.metric == "loa_low" ||
        p.metric == "loa_high") {
      const std::string unit = p.unit_column.empty() ? p.unit : cell(table, row, p.unit_column);
      scale = 1.0 / si_per_published_unit(unit, p.file);
      unit_note = " " + unit;
    }
    const std::size_t theirs = paper_n(row);
    const std::size_t n = s->agreement.n;
    const std::string n_cell = fmt::format("{} / {}{}", theirs ? std::to_string(theirs) : std::string("–"), n,
                                           s->n_truth != n ? fmt::format(" (of {} true)", s->n_truth) : "");
    if (n < kMinComparable || (theirs > 0 && 2 * n < theirs)) {
      md += fmt::format("| `{}` | {} |{} {}{} | **not comparable** (scored on {}) |{} | | | | {} |\n", id, trait, gcol,
                        published, unit_note, n, blank_exact, n_cell);
      continue;
    }
    const auto u = display_unit(s->trait);
    const auto& ours = s->agreement.at(p.metric);
    if (exact) {
      const auto exact_cell = [&](const std::string& metric, double k, const std::string& note) {
        return s_exact ? fmt::format("{:.4g}{}", s_exact->agreement.at(metric).value * k, note) : std::string("–");
      };
      md += fmt::format("| `{}` | {} |{} {}{} | {:.4g} [{:.4g}, {:.4g}]{} | {} | {:.4f} | {} | {} | {} {} | {} {} | {} |\n",
                        id, trait, gcol, published, unit_note, ours.value * scale, ours.ci95.low * scale,
                        ours.ci95.high * scale, unit_note, exact_cell(p.metric, scale, unit_note),
                        s->agreement.at("r2_identity").value, num(s->agreement.at("mape").value),
                        exact_cell("mape", 1.0, ""), num(s->agreement.at("rmse").value * u.per_si), u.name,
                        num(s->agreement.at("bias").value * u.per_si), u.name, n_cell);
      continue;
    }
    md += fmt::format("| `{}` | {} |{} {}{} | {:.4g} [{:.4g}, {:.4g}]{} | {:.4f} | {} | {} {} | {} {} | {} |\n", id,
                      trait, gcol, published, unit_note, ours.value * scale, ours.ci95.low * scale,
                      ours.ci95.high * scale, unit_note, s->agreement.at("r2_identity").value,
                      num(s->agreement.at("mape").value), num(s->agreement.at("rmse").value * u.per_si), u.name,
                      num(s->agreement.at("bias").value * u.per_si), u.name, n_cell);
  }
  if (p.per_item && selection.empty()) {
    // Each sample's own value, per group, a column per method (Table I's layout).
    std::set<std::string> methods;
    for (const auto& row : table.rows)
      if (!other_species(table, row, species)) methods.insert(p.method_prefix + cell(table, row, "method"));
    for (const auto& group : shown_groups) {
      std::map<std::string, std::map<std::string, double>> values;  // sample -> method -> value
      for (const auto& r : main.run.rows)
        if (r.group == group && r.ok && r.truth && methods.count(r.method) &&
            trait_id(r.trait) == (p.trait.empty() ? trait_id(r.trait) : p.trait))
          values[r.sample_id][r.method] = row_value(r, p.metric);
      md += fmt::format("\n### {}: {} per sample (%){}\n\n| sample |", group, p.metric,
                        exact ? ", against the reference truth" : "");
      for (const auto& m : methods) md += fmt::format(" `{}` |", m);
      md += "\n| --- |";
      for (std::size_t i = 0; i < methods.size(); ++i) md += " ---: |";
      md += "\n";
      for (const auto& [sample, per] : values) {
        md += fmt::format("| {} |", sample);
        for (const auto& m : methods) md += " " + (per.count(m) ? num(per.at(m)) : std::string("failed")) + " |";
        md += "\n";
      }
    }
  }
  return md;
}

}  // namespace

std::string published_section(const ExperimentSpec& e, const PublishedSpec& p, const Configured& main,
                              const ExperimentContext& ctx) {
  // With the paper's protocol: ours against the reference truth, the exact beside.
  const bool reference = !e.reference_truth.empty();
  const Configured ref = reference ? reference_configured(e, main) : Configured{};
  std::string md = reference ? published_table(e, p, ref, ctx, "", &main) : published_table(e, p, main, ctx, "");
  if (p.select_largest.empty()) return md;
  // The paper's n per group, from its rows.
  const CsvTable table = read_csv(ctx.paper_tables / p.file);
  const std::string species(find_preset(e.preset).species);
  const auto n_table = read_n_table(p, ctx);
  std::map<std::string, std::size_t> paper_n;
  for (const auto& row : table.rows) {
    if (other_species(table, row, species)) continue;
    const std::size_t n = published_paper_n(table, row, n_table ? &*n_table : nullptr);
    auto& g = paper_n[expand(p.group, table, row, p.file)];
    g = std::max(g, n);
  }
  std::map<std::string, std::size_t> kept;
  Configured selected;
  selected.run = paper_selection(main.run, parse_trait(p.select_largest), paper_n, kept);
  std::string counts;
  for (const auto& [g, n] : kept) counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", g, n);
  const std::string title = fmt::format("on the paper's selection: per group, its n delivered items with the largest "
                                        "true {} ({}), as the paper measured only leaves \"large enough\"",
                                        p.select_largest, counts.empty() ? "none" : counts);
  if (!reference) return md + published_table(e, p, selected, ctx, title);
  // The same items (chosen by their exact truth), scored both ways.
  return md + published_table(e, p, reference_configured(e, selected), ctx, title, &selected);
}

namespace {

// One table of fitted models; `label` (when not empty) says which truth is y.
std::string fits_table(const ExperimentSpec& e, const FitsSpec& f, const Configured& main,
                       const ExperimentContext& ctx, const std::string& label) {
  const CsvTable t = read_csv(ctx.paper_tables / f.file);
  for (const char* c : {"relation", "x", "y", "model", "published_formula", "published_r2", "published_rmse", "rmse_unit", "n"})
    if (t.column(c) < 0) fail_input(fmt::format("experiment {}: {} has no column {}", e.name, f.file, c));
  std::string md = fmt::format(
      "\n## Fitted models against the paper ({}, relation `{}`){}\n\n"
      "The reference (our truth) fitted as a function of the measurement, reference = f(measured), each model as "
      "the paper fitted it, in the paper's units; R² = 1 - SS_res/SS_tot of the fit (not of estimate against truth). "
      "Our RMSE is sqrt(SS_res/n). The last column applies the published formula itself to our measurements "
      "against our reference: its RMSE, or a flag where it gives a reference that cannot be (y <= 0).\n\n"
      "| x (measured) | y (reference) | model | published formula | published R² | published RMSE | ours: method | "
      "our formula | our R² | our RMSE | n (paper / ours) | the published formula at our x |\n"
      "| --- | --- | --- | --- | ---: | ---: | --- | --- | ---: | ---: | ---: | --- |\n",
      f.file, f.relation, label);
  for (const auto& row : t.rows) {
    if (!f.relation.empty() && cell(t, row, "relation") != f.relation) continue;
    const std::string x = cell(t, row, "x"), y = cell(t, row, "y"), model = cell(t, row, "model");
    const std::string unit = cell(t, row, "rmse_unit");
    const std::string head = fmt::format("| {} | {} | {} | {} | {} | {} {} |", x, y, model, cell(t, row, "published_formula"),
                                         cell(t, row, "published_r2"), cell(t, row, "published_rmse"), unit);
    const auto it = f.map.find(x);
    if (it == f.map.end()) {
      md += head + " not mapped | | | | " + cell(t, row, "n") + " / – | |\n";
      continue;
    }
    const auto slash = it->second.find('/');
    const std::string method = it->second.substr(0, slash);
    const Trait trait = parse_trait(it->second.substr(slash + 1));
    const double k = per_si_of_fit_unit(unit);
    std::vector<double> xs, ys;
    for (const auto& r : main.run.rows)
      if (r.method == method && r.trait == trait && r.ok && r.truth) xs.push_back(*r.estimate * k), ys.push_back(*r.truth * k);
    if (xs.size() < 3 || !std::isfinite(k)) {
      md += head + fmt::format(" `{}` | {} | | | {} / {} | |\n", method, xs.empty() ? "not run" : "too few rows",
                               cell(t, row, "n"), xs.size());
      continue;
    }
    const std::string published_here = published_at_our_x(cell(t, row, "published_formula"), xs, ys, unit);
    Fit fit;
    try {
      fit = model == "linear" ? fit_linear(xs, ys) : model == "power" ? fit_power(xs, ys) : fit_power_offset(xs, ys);
    } catch (const Error& err) {
      md += head + fmt::format(" `{}` | fit failed: {} | | | {} / {} | {} |\n", method, err.what(), cell(t, row, "n"),
                               xs.size(), published_here);
      continue;
    }
    md += head + fmt::format(" `{}` | {}{} | {:.4f} | {} {} | {} / {} | {} |\n", method, fit.formula,
                             fit.converged ? "" : " (not converged)", fit.r2, num(fit.rmse), unit, cell(t, row, "n"),
                             fit.n, published_here);
  }
  return md;
}

}  // namespace

std::string fits_section(const ExperimentSpec& e, const FitsSpec& f, const Configured& main,
                         const ExperimentContext& ctx) {
  if (e.reference_truth.empty()) return fits_table(e, f, main, ctx, "");
  // The paper fitted its hand-measured reference: ours as y first, then the exact truth as y.
  return fits_table(e, f, reference_configured(e, main), ctx,
                    ", y = the reference truth (the paper's instruments, section \"Reference truth\")") +
         fits_table(e, f, main, ctx, ", y = the exact truth");
}

std::string sweep_section(const ExperimentSpec& e, const SweepSpec& sw, const SweepCurves& measured,
                          const fs::path& out) {
  const Preset& preset = find_preset(e.preset);
  const std::string xname = sw.parameter == "option" ? sw.option : sw.parameter;
  std::string md;
  if (sw.parameter == "option") {
    md += fmt::format("\n## Sweep: {} against option `{}` of `{}`\n\n", sw.metric, sw.option, sw.method);
    std::string with;
    for (const auto& [id, kv] : sw.settings)
      for (const auto& [k, v] : kv) with += fmt::format(", `{}` {} = {}", id, k, v);
    md += fmt::format("The main data, the other options as in the main run{}; the data: "
                      "[sweeps/{}/sweep.csv](sweeps/{}/sweep.csv).\n",
                      with, sw.name, sw.name);
    if (!measured.pipeline_rows.empty())
      md += fmt::format("\nThe whole pipeline per value. Leaves found of leaves true (all plants), and the point RMS "
                        "against the true poses after the last registration step (median over plants; – without "
                        "one):\n\n| {} | leaves found / true | predicted | plants stopped | registration point RMS mm "
                        "|\n| ---: | ---: | ---: | ---: | ---: |\n{}",
                        sw.option, measured.pipeline_rows);
  } else if (sw.parameter == "reference_scale") {
    std::string traits;
    for (const auto& [t, m] : e.reference_truth) traits += (traits.empty() ? "" : ", ") + std::string(trait_id(t));
    md += fmt::format("\n## Sweep: {} against the reference error (reference_scale)\n\n", sw.metric);
    md += fmt::format("The main run's estimates (not run again: they do not depend on the reference) scored against "
                      "the reference truth with every instrument's error (resolution, sd, relative sd, biases of "
                      "section \"Reference truth\") multiplied by reference_scale: 0 is the exact truth, 1 the "
                      "paper's protocol as modelled, 2 and more a cruder one. How far the paper's {} moves between 0 "
                      "and 1 is the part of it that the reference's own error can explain. Traits: {}; the data: "
                      "[sweeps/{}/sweep.csv](sweeps/{}/sweep.csv).\n",
                      sw.metric, traits, sw.name, sw.name);
  } else {
    md += fmt::format("\n## Sweep: {} against {}\n\n", sw.metric, sw.parameter);
    md += fmt::format("Sensor {}, {} samples per value; the data: [sweeps/{}/sweep.csv](sweeps/{}/sweep.csv).\n",
                      sensor_name(sw.sensor.value_or(e.sensor.value_or(preset.sensor))),
                      sw.count > 0 ? sw.count : (e.count > 0 ? e.count : preset.count), sw.name, sw.name);
  }
  std::set<Trait> traits;
  for (const auto& [key, curve] : measured.curves) traits.insert(key.second);
  for (Trait t : traits) {
    std::vector<PlotSeries> series;
    for (const auto& [key, curve] : measured.curves)
      if (key.second == t) series.push_back(curve);
    PlotSpec spec;
    spec.title = fmt::format("{}: {} against {}", trait_id(t), sw.metric, xname);
    spec.x_label = xname;
    spec.y_label = find_metric(sw.metric)->unit_kind == "percent" ? sw.metric + " (%)" : sw.metric;
    spec.identity_line = false;
    spec.connect = true;
    const std::string file = fmt::format("sweeps/{}/{}.png", sw.name, trait_id(t));
    write_file_atomic(out / file, plot_png(spec, series));
    // One row per method, one column per swept value.
    const auto curve_table = [&](const std::vector<PlotSeries>& rows) {
      std::string t = "| method |";
      for (double v : sw.values) t += fmt::format(" {} = {} |", xname, v);
      t += "\n| --- |";
      for (std::size_t i = 0; i < sw.values.size(); ++i) t += " ---: |";
      t += "\n";
      for (const auto& s : rows) {
        t += fmt::format("| `{}` |", s.name);
        for (double y : s.y) t += " " + num(y) + " |";
        t += "\n";
      }
      return t;
    };
    md += fmt::format("\n### {} ({} against {})\n\n![{}]({})\n\n", trait_id(t), sw.metric, xname, file, file);
    md += curve_table(series);
    // The signed error beside it, so that cancellation shows.
    std::vector<PlotSeries> signed_series;
    for (const auto& [key, curve] : measured.signed_curves)
      if (key.second == t) signed_series.push_back(curve);
    if (signed_series.empty()) continue;
    PlotSpec ss = spec;
    ss.title = fmt::format("{}: signed error (mpe) against {}", trait_id(t), xname);
    ss.y_label = "mpe (%)";
    const std::string signed_file = fmt::format("sweeps/{}/{}_signed.png", sw.name, trait_id(t));
    write_file_atomic(out / signed_file, plot_png(ss, signed_series));
    md += fmt::format("\nSigned error beside it: `mpe` = mean of 100 (estimate − truth) / truth (%). Where {} falls "
                      "while mpe moves toward 0 from one side, the errors are cancelling (noise pushing a biased "
                      "method's estimates across the truth), not shrinking.\n\n![{}]({})\n\n",
                      sw.metric, signed_file, signed_file);
    md += curve_table(signed_series);
  }
  return md;
}

}  // namespace tb::internal
