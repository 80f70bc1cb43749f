#include "harness/experiment.hpp"

#include "harness/build_info.hpp"
#include "harness/pipeline.hpp"
#include "methods/stage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <set>
#include <yaml-cpp/yaml.h>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "harness/outputs.hpp"
#include "harness/plots.hpp"
#include "harness/run.hpp"
#include "harness/summary.hpp"
#include "harness/synth.hpp"
#include "harness/calibration.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void bad(const fs::path& file, const std::string& key, const std::string& why) {
  fail_input(fmt::format("experiment: {}: {}: {}", file.string(), key, why));
}

template <class T>
T get(const YAML::Node& node, const char* key, const fs::path& file, T fallback) {
  if (!node[key]) return fallback;
  try {
    return node[key].as<T>();
  } catch (const YAML::Exception& e) {
    bad(file, key, fmt::format("cannot read '{}' as the expected type", YAML::Dump(node[key])));
  }
}

std::string run_capture(const std::string& command) {
  std::string out;
  if (FILE* p = ::popen(command.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    ::pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// Our dataset + run for one configuration.
struct Configured {
  RunResult run;
  std::vector<SummaryRow> summary;
  std::string segmentation_md;  // pipelines: leaves found per plant
  std::string registration_md;  // pipelines with a reg.* stage: residual per plant
};

std::string share_text(double v) { return std::isfinite(v) ? fmt::format("{:.3f}", v) : "–"; }

// Per plant: leaves found of leaves true (mvs-ornamentals III-C's count) and
// the point precision / recall of leaf and stem (III-B).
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
                      g.leaves_true, g.leaves_predicted, share_text(g.leaf_precision), share_text(g.leaf_recall),
                      share_text(g.stem_precision), share_text(g.stem_recall));
  }
  return md;
}

// Per plant and registration step: the residual against the true poses
// (rotation and translation RMS / max over the views, point RMS), with the
// value before the step where the stage reports one (reg.icp).
std::string registration_table(const PipelineResult& r) {
  std::string md;
  const auto value = [](const StageRecord& s, const std::string& key) {
    const auto it = s.report.values.find(key);
    return it == s.report.values.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
  };
  const auto pair = [](double before, double after, double scale, int digits) {
    if (!std::isfinite(after)) return std::string("–");
    if (!std::isfinite(before)) return fmt::format("{:.{}f}", after * scale, digits);
    return fmt::format("{:.{}f} → {:.{}f}", before * scale, digits, after * scale, digits);
  };
  for (const auto& s : r.stages) {
    if (!s.ok || !s.report.values.contains("rotation_rms_deg")) continue;
    if (md.empty())
      md = "\n## Registration residual against the true poses (per plant; before → after where the step refines)\n\n"
           "| plant | step | views | rotation RMS ° | rotation max ° | translation RMS mm | translation max mm | "
           "point RMS mm |\n| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    md += fmt::format("| {} | {} {} | {} | {} | {} | {} | {} | {} |\n", s.plant_id, s.step + 1, s.stage,
                      std::isfinite(value(s, "views")) ? fmt::format("{:.0f}", value(s, "views")) : "–",
                      pair(value(s, "rotation_rms_deg_before"), value(s, "rotation_rms_deg"), 1.0, 3),
                      pair(value(s, "rotation_max_deg_before"), value(s, "rotation_max_deg"), 1.0, 3),
                      pair(value(s, "translation_rms_before"), value(s, "translation_rms"), 1e3, 2),
                      pair(value(s, "translation_max_before"), value(s, "translation_max"), 1e3, 2),
                      pair(value(s, "point_rms_before"), value(s, "point_rms"), 1e3, 2));
  }
  return md;
}

Configured synth_and_run(const ExperimentSpec& e, const fs::path& dir, SynthOptions so, const ExperimentContext& ctx,
                         const std::string& title) {
  so.out = dir / "data";
  so.jobs = ctx.jobs;
  (void)synthesize(so);
  const Dataset ds = read_dataset(so.out);
  RunOptions ro;
  ro.seed = e.seed;
  ro.jobs = ctx.jobs;
  for (const auto& [id, kv] : e.settings) ro.settings[id] = Settings(kv.begin(), kv.end());
  Configured c;
  ReportContext rc;
  rc.title = title;
  rc.command_line = ctx.command_line;
  rc.bootstrap.resamples = e.bootstrap;
  rc.bootstrap.seed = e.seed;
  if (!e.pipeline.empty()) {
    PipelineOptions po;
    po.seed = e.seed;
    po.jobs = ctx.jobs;
    po.settings = ro.settings;
    const Pipeline& p = find_pipeline(e.pipeline);
    const PipelineResult pr = run_pipeline(p, ds, po);
    rc.extra_report = pipeline_report_md(p, pr);
    rc.extra_files = {{"segmentation.csv", segmentation_csv(pr)},
                      {"matches.csv", matches_csv(pr)},
                      {"stages.csv", stages_csv(pr)}};
    c.run = pr.run;
    c.segmentation_md = segmentation_table(pr);
    c.registration_md = registration_table(pr);
  } else {
    c.run = run_methods(ds, builtin_methods().match(e.methods), ro);
  }
  c.summary = write_run_outputs(dir / "run", c.run, rc);
  return c;
}

std::string fmt_num(double v, int sig = 4) { return std::isfinite(v) ? fmt::format("{:.{}g}", v, sig) : "–"; }


// The CSV's value of column `name` in `row`, or "".
std::string cell(const CsvTable& t, const std::vector<std::string>& row, std::string_view name) {
  const int c = t.column(name);
  return c < 0 ? std::string() : row[static_cast<std::size_t>(c)];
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

// SI per published unit ("cm" -> 0.01, "cm2" -> 1e-4); throws naming the file.
double si_per_unit(const std::string& unit, const std::string& file) {
  static const std::map<std::string, double> units{{"m", 1.0},     {"cm", 1e-2},  {"mm", 1e-3},  {"m2", 1.0},
                                                   {"cm2", 1e-4},  {"mm2", 1e-6}, {"m3", 1.0},   {"cm3", 1e-6},
                                                   {"mm3", 1e-9},  {"deg", 1.0},  {"pct", 1.0}};
  if (auto it = units.find(unit); it != units.end()) return it->second;
  fail_input(fmt::format("published table {}: unknown unit '{}' (known: m, cm, mm, m2, cm2, mm2, m3, cm3, mm3, deg)",
                         file, unit));
}

// Leaf area accuracy of one row, %, mvs-ornamentals eq. 7 (per leaf).
double row_value(const ResultRow& r, const std::string& metric) {
  const double t = *r.truth, e = *r.estimate;
  if (metric == "laa") return 100.0 * (1.0 - std::abs(e - t) / t);
  if (metric == "mape") return 100.0 * std::abs(e - t) / t;
  return std::numeric_limits<double>::quiet_NaN();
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
    return t != 0.0 || spec.absolute ? fmt::format("{:.2f}", relative(t, v)) : std::string();
  };
  const auto text = [&](const std::vector<std::string>& row, const std::string& col) {
    return col.empty() ? std::string("–") : cell(table, row, col);
  };
  for (const auto& row : table.rows) {
    if (const std::string sp = cell(table, row, "species"); !sp.empty() && sp != species) continue;
    std::string item;
    for (const auto& c : spec.item) item += (item.empty() ? "" : " / ") + cell(table, row, c);
    const std::string unit = spec.unit_column.empty() ? spec.unit : cell(table, row, spec.unit_column);
    (void)si_per_unit(unit, spec.file);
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
    std::string trait = csv_trait;
    if (auto t = spec.traits.find(trait); t != spec.traits.end()) trait = t->second;
    std::string method;
    if (auto m = spec.methods.find(csv_trait); m != spec.methods.end()) method = m->second;
    else if (auto m2 = spec.methods.find(trait); m2 != spec.methods.end()) method = m2->second;
    else continue;  // a trait this experiment does not measure
    add(method, trait, unit, {item, text(row, spec.truth), text(row, spec.estimate), paper_error(row, spec.estimate, spec.error)});
  }
  std::string md = fmt::format("\n## {} ({}): the paper's rows beside ours\n\nOur items are other plants (and "
                               "leaves) than the paper's: the columns compare, the rows do not pair. Ours in sample "
                               "order (leaf rows: the matched leaves, by plant and leaf); {} (computed for a paper row that prints none).\n",
                               spec.title, spec.file,
                               spec.absolute ? "difference = |estimate - truth|" : "error = |estimate - truth| / truth");
  for (const auto& s : series) {
    const auto trait = find_trait(s.trait);
    if (!trait) fail_input(fmt::format("experiment {}: {}: unknown trait '{}'", e.name, spec.file, s.trait));
    const double scale = si_per_unit(s.unit, spec.file);
    std::vector<const ResultRow*> ours;
    for (const auto& r : main.run.rows)
      if (r.method == s.method && r.trait == *trait && r.ok && r.truth && r.estimate && (spec.absolute || *r.truth != 0.0))
        ours.push_back(&r);
    std::stable_sort(ours.begin(), ours.end(),
                     [](const ResultRow* a, const ResultRow* b) { return a->sample_id < b->sample_id; });
    const std::string err = spec.absolute ? fmt::format("difference {}", s.unit) : std::string("error %");
    md += fmt::format("\n### `{}` {} ({})\n\n| paper: {} | truth | estimate | {} | ours: sample | truth | "
                      "estimate | {} |\n| --- | ---: | ---: | ---: | --- | ---: | ---: | ---: |\n",
                      s.method, s.trait, s.unit, spec.item.empty() ? std::string("row") : fmt::format("{}", fmt::join(spec.item, " / ")),
                      err, err);
    double paper_sum = 0.0, our_sum = 0.0;
    std::size_t paper_n = 0;
    for (std::size_t k = 0; k < std::max(s.rows.size(), ours.size()); ++k) {
      std::string left = "| | | | ", right = "| | | | |";
      if (k < s.rows.size()) {
        const auto& p = s.rows[k];
        left = fmt::format("| {} | {} | {} | {} ", p.item, p.truth, p.estimate, p.error);
        if (!p.error.empty()) paper_sum += std::atof(p.error.c_str()), ++paper_n;
      }
      if (k < ours.size()) {
        const auto& r = *ours[k];
        const double err = relative(*r.truth, *r.estimate) / (spec.absolute ? scale : 1.0);
        our_sum += err;
        right = fmt::format("| {} | {} | {} | {:.2f} |", r.sample_id, fmt_num(*r.truth / scale), fmt_num(*r.estimate / scale), err);
      }
      md += left + right + "\n";
    }
    md += fmt::format("| **mean** | | | **{}** | **{} rows** | | | **{}** |\n",
                      paper_n ? fmt::format("{:.2f}", paper_sum / static_cast<double>(paper_n)) : "–",
                      ours.size(), ours.empty() ? "–" : fmt::format("{:.2f}", our_sum / static_cast<double>(ours.size())));
  }
  if (series.empty()) md += "\nNone of the table's traits is measured here.\n";
  return md;
}

std::string published_section(const ExperimentSpec& e, const PublishedSpec& p, const Configured& main,
                              const ExperimentContext& ctx) {
  const CsvTable table = read_csv(ctx.paper_tables / p.file);
  if ((table.column("method") < 0 && p.methods.empty()) || table.column(p.column) < 0 ||
      (p.trait.empty() && table.column("trait") < 0))
    fail_input(fmt::format("experiment {}: {} needs columns method (or published.methods), {}{}", e.name, p.file,
                           p.column, p.trait.empty() ? ", trait (or published.trait)" : ""));
  const std::string species(find_preset(e.preset).species);
  std::vector<SummaryRow> by_group;
  if (!p.group.empty()) {
    BootstrapOptions bo;
    bo.resamples = e.bootstrap;
    bo.seed = e.seed;
    by_group = summarize(main.run, bo, true);
  }
  std::string md = fmt::format("\n## Against the paper ({}, `{}`)\n\n", p.file, p.metric);
  if (!p.group.empty()) md += "Per group of samples (the paper's samples are our groups; its leaves are not ours, so "
                              "only the group figures compare).\n\n";
  md += fmt::format("| method | trait |{} published {} | ours {} [95 % CI] | r2_identity | MAPE % | RMSE | bias | n |\n"
                    "| --- | --- |{} ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n",
                    p.group.empty() ? "" : " group |", p.metric, p.metric, p.group.empty() ? "" : " --- |");
  std::set<std::string> shown_groups;
  for (const auto& row : table.rows) {
    if (const std::string sp = cell(table, row, "species"); !sp.empty() && sp != species) continue;
    const std::string csv_trait = p.trait.empty() ? cell(table, row, "trait") : p.trait;
    std::string trait = csv_trait;
    if (auto t = p.traits.find(trait); t != p.traits.end()) trait = t->second;
    std::string id;
    if (table.column("method") >= 0) {
      id = p.method_prefix + cell(table, row, "method");
    } else if (auto m = p.methods.find(csv_trait); m != p.methods.end()) {
      id = m->second;
    } else if (auto m2 = p.methods.find(trait); m2 != p.methods.end()) {
      id = m2->second;
    } else {
      continue;  // a trait of the paper's that this experiment does not measure
    }
    const std::string group = p.group.empty() ? std::string() : expand(p.group, table, row, p.file);
    const auto& rows = p.group.empty() ? main.summary : by_group;
    const SummaryRow* s = nullptr;
    for (const auto& x : rows)
      if (x.method == id && trait_id(x.trait) == trait && x.group == group) s = &x;
    const std::string gcol = p.group.empty() ? "" : fmt::format(" {} |", group);
    const std::string published = cell(table, row, p.column);
    if (!s) {
      md += fmt::format("| `{}` | {} |{} {} | no rows (not run, or no leaf matched) | | | | | |\n", id, trait, gcol,
                        published);
      continue;
    }
    shown_groups.insert(group);
    const auto u = display_unit(s->trait);
    const auto& ours = s->agreement.at(p.metric);
    // Dimensional metrics in the published column's unit.
    double scale = 1.0;
    std::string unit_note;
    if (p.metric == "mae" || p.metric == "rmse" || p.metric == "bias" || p.metric == "loa_low" ||
        p.metric == "loa_high") {
      const std::string unit = p.unit_column.empty() ? p.unit : cell(table, row, p.unit_column);
      scale = si_per_unit(unit, p.file);
      unit_note = " " + unit;
      scale = 1.0 / scale;
    }
    md += fmt::format("| `{}` | {} |{} {}{} | {:.4g} [{:.4g}, {:.4g}]{} | {:.4f} | {} | {} {} | {} {} | {} |\n", id,
                      trait, gcol, published, unit_note, ours.value * scale, ours.ci95.low * scale,
                      ours.ci95.high * scale, unit_note,
                      s->agreement.at("r2_identity").value, fmt_num(s->agreement.at("mape").value),
                      fmt_num(s->agreement.at("rmse").value * u.per_si), u.name,
                      fmt_num(s->agreement.at("bias").value * u.per_si), u.name, s->agreement.n);
  }
  if (p.per_item) {
    // Each sample's own value, per group, a column per method (Table I's layout).
    std::set<std::string> methods;
    for (const auto& row : table.rows)
      if (const std::string sp = cell(table, row, "species"); sp.empty() || sp == species)
        methods.insert(p.method_prefix + cell(table, row, "method"));
    for (const auto& group : shown_groups) {
      std::map<std::string, std::map<std::string, double>> values;  // sample -> method -> value
      for (const auto& r : main.run.rows)
        if (r.group == group && r.ok && r.truth && methods.count(r.method) &&
            trait_id(r.trait) == (p.trait.empty() ? trait_id(r.trait) : p.trait))
          values[r.sample_id][r.method] = row_value(r, p.metric);
      md += fmt::format("\n### {}: {} per sample (%)\n\n| sample |", group, p.metric);
      for (const auto& m : methods) md += fmt::format(" `{}` |", m);
      md += "\n| --- |";
      for (std::size_t i = 0; i < methods.size(); ++i) md += " ---: |";
      md += "\n";
      for (const auto& [sample, per] : values) {
        md += fmt::format("| {} |", sample);
        for (const auto& m : methods) md += " " + (per.count(m) ? fmt_num(per.at(m), 4) : std::string("failed")) + " |";
        md += "\n";
      }
    }
  }
  return md;
}

// The paper's unit of a fitted quantity, from its rmse_unit column.
double per_si(const std::string& unit) {
  if (unit == "m" || unit == "m2" || unit == "m3") return 1.0;
  if (unit == "cm") return 1e2;
  if (unit == "cm2") return 1e4;
  if (unit == "cm3") return 1e6;
  if (unit == "mm") return 1e3;
  return std::numeric_limits<double>::quiet_NaN();
}

std::string fits_section(const ExperimentSpec& e, const FitsSpec& f, const Configured& main,
                         const ExperimentContext& ctx) {
  const CsvTable t = read_csv(ctx.paper_tables / f.file);
  for (const char* c : {"relation", "x", "y", "model", "published_formula", "published_r2", "published_rmse", "rmse_unit", "n"})
    if (t.column(c) < 0) fail_input(fmt::format("experiment {}: {} has no column {}", e.name, f.file, c));
  std::string md = fmt::format(
      "\n## Fitted models against the paper ({}, relation `{}`)\n\n"
      "The reference (our truth) fitted as a function of the measurement, reference = f(measured), each model as "
      "the paper fitted it, in the paper's units; R² = 1 - SS_res/SS_tot of the fit (not of estimate against truth). "
      "Our RMSE is sqrt(SS_res/n).\n\n"
      "| x (measured) | y (reference) | model | published formula | published R² | published RMSE | ours: method | "
      "our formula | our R² | our RMSE | n (paper / ours) |\n"
      "| --- | --- | --- | --- | ---: | ---: | --- | --- | ---: | ---: | ---: |\n",
      f.file, f.relation);
  for (const auto& row : t.rows) {
    if (!f.relation.empty() && cell(t, row, "relation") != f.relation) continue;
    const std::string x = cell(t, row, "x"), y = cell(t, row, "y"), model = cell(t, row, "model");
    const std::string unit = cell(t, row, "rmse_unit");
    const std::string head = fmt::format("| {} | {} | {} | {} | {} | {} {} |", x, y, model, cell(t, row, "published_formula"),
                                         cell(t, row, "published_r2"), cell(t, row, "published_rmse"), unit);
    const auto it = f.map.find(x);
    if (it == f.map.end()) {
      md += head + " not mapped | | | | " + cell(t, row, "n") + " / – |\n";
      continue;
    }
    const auto slash = it->second.find('/');
    const std::string method = it->second.substr(0, slash);
    const Trait trait = parse_trait(it->second.substr(slash + 1));
    const double k = per_si(unit);
    std::vector<double> xs, ys;
    for (const auto& r : main.run.rows)
      if (r.method == method && r.trait == trait && r.ok && r.truth) xs.push_back(*r.estimate * k), ys.push_back(*r.truth * k);
    if (xs.size() < 3 || !std::isfinite(k)) {
      md += head + fmt::format(" `{}` | {} | | | {} / {} |\n", method, xs.empty() ? "not run" : "too few rows",
                               cell(t, row, "n"), xs.size());
      continue;
    }
    Fit fit;
    try {
      fit = model == "linear" ? fit_linear(xs, ys) : model == "power" ? fit_power(xs, ys) : fit_power_offset(xs, ys);
    } catch (const Error& err) {
      md += head + fmt::format(" `{}` | fit failed: {} | | | {} / {} |\n", method, err.what(), cell(t, row, "n"), xs.size());
      continue;
    }
    md += head + fmt::format(" `{}` | {}{} | {:.4f} | {} {} | {} / {} |\n", method, fit.formula,
                             fit.converged ? "" : " (not converged)", fit.r2, fmt_num(fit.rmse), unit, cell(t, row, "n"),
                             fit.n);
  }
  return md;
}
}  // namespace

std::string source_commit() {
  const std::string dir = build_source_dir();
  const std::string head = run_capture("git -C '" + dir + "' rev-parse --short=12 HEAD 2>/dev/null");
  if (head.empty()) return "unknown";
  const std::string dirty = run_capture("git -C '" + dir + "' status --porcelain --untracked-files=no 2>/dev/null");
  return dirty.empty() ? head : head + "+uncommitted";
}

ExperimentSpec read_experiment(const fs::path& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    fail_input(fmt::format("experiment: {}: {}", path.string(), e.what()));
  }
  if (!root.IsMap()) bad(path, "(top)", "expected a mapping of keys");
  static const std::set<std::string> known{"name",      "description", "preset",    "count", "seed",
                                           "sensor",    "methods",     "bootstrap", "published",
                                           "fits",      "sweeps",      "plant_cloud", "settings",
                                           "pipeline",  "write_views", "pose_rotation_error_deg",
                                           "pose_translation_error", "rows"};
  for (const auto& kv : root)
    if (!known.count(kv.first.as<std::string>())) bad(path, kv.first.as<std::string>(), "unknown key");
  ExperimentSpec e;
  e.name = get<std::string>(root, "name", path, "");
  e.preset = get<std::string>(root, "preset", path, "");
  if (e.name.empty()) bad(path, "name", "required");
  if (e.preset.empty()) bad(path, "preset", "required");
  (void)find_preset(e.preset);
  e.description = get<std::string>(root, "description", path, "");
  e.count = get<int>(root, "count", path, 0);
  if (e.count < 0) bad(path, "count", "must be >= 0");
  e.seed = get<std::uint64_t>(root, "seed", path, 1);
  if (root["sensor"]) e.sensor = parse_sensor(get<std::string>(root, "sensor", path, ""));
  e.plant_cloud = get<std::string>(root, "plant_cloud", path, "scene");
  if (e.plant_cloud != "scene" && e.plant_cloud != "organs")
    bad(path, "plant_cloud", "'" + e.plant_cloud + "' (known: scene, organs)");
  e.methods = get<std::string>(root, "methods", path, "*");
  (void)builtin_methods().match(e.methods);
  e.pipeline = get<std::string>(root, "pipeline", path, "");
  if (!e.pipeline.empty()) {
    if (root["methods"]) bad(path, "pipeline", "given with methods: a pipeline names its own methods");
    try {
      (void)find_pipeline(e.pipeline);
    } catch (const Error& err) {
      bad(path, "pipeline", err.what());
    }
  }
  e.write_views = get<bool>(root, "write_views", path, false);
  e.pose_rotation_error_deg = get<double>(root, "pose_rotation_error_deg", path, 0.0);
  e.pose_translation_error = get<double>(root, "pose_translation_error", path, 0.0);
  if (!(e.pose_rotation_error_deg >= 0 && e.pose_rotation_error_deg <= 10))
    bad(path, "pose_rotation_error_deg", fmt::format("{} (expected 0-10)", e.pose_rotation_error_deg));
  if (!(e.pose_translation_error >= 0 && e.pose_translation_error <= 0.1))
    bad(path, "pose_translation_error", fmt::format("{} (expected 0-0.1 m)", e.pose_translation_error));
  e.bootstrap = get<int>(root, "bootstrap", path, 2000);
  e.settings = get<std::map<std::string, std::map<std::string, std::string>>>(root, "settings", path, {});
  // Settings address methods, and with a pipeline its stages too.
  const auto options_of = [&](const std::string& id, const std::string& key) -> const std::vector<OptionSpec>& {
    if (!e.pipeline.empty())
      if (const Stage* st = builtin_stages().find(id)) return st->options;
    const Method* m = builtin_methods().find(id);
    if (!m) bad(path, key, e.pipeline.empty() ? "unknown method id" : "unknown method or stage id");
    return m->options;
  };
  for (const auto& [id, kv] : e.settings)
    validate_settings(id, options_of(id, "settings." + id), Settings(kv.begin(), kv.end()));
  if (const auto pub = root["published"]) {
    std::vector<YAML::Node> nodes;
    if (pub.IsSequence())
      for (const auto& n : pub) nodes.push_back(n);
    else
      nodes.push_back(pub);
    for (const auto& p : nodes) {
      if (!p.IsMap()) bad(path, "published", "expected a mapping (or a list of them)");
      for (const auto& kv : p)
        if (static const std::set<std::string> keys{"file", "metric", "column", "trait", "group", "per_item",
                                                     "method_prefix", "traits", "methods", "unit", "unit_column"};
            !keys.count(kv.first.as<std::string>()))
          bad(path, "published." + kv.first.as<std::string>(), "unknown key");
      PublishedSpec ps;
      ps.file = get<std::string>(p, "file", path, "");
      ps.metric = get<std::string>(p, "metric", path, "r2");
      ps.method_prefix = get<std::string>(p, "method_prefix", path, "");
      ps.column = get<std::string>(p, "column", path, "published_" + ps.metric);
      ps.trait = get<std::string>(p, "trait", path, "");
      ps.group = get<std::string>(p, "group", path, "");
      ps.per_item = get<bool>(p, "per_item", path, false);
      for (const char* k : {"traits", "methods"})
        if (const auto m = p[k]) {
          if (!m.IsMap()) bad(path, std::string("published.") + k, "expected a mapping");
          for (const auto& kv : m) (k[0] == 't' ? ps.traits : ps.methods)[kv.first.as<std::string>()] = kv.second.as<std::string>();
        }
      for (const auto& [from, to] : ps.traits)
        if (!find_trait(to)) bad(path, "published.traits." + from, "unknown trait '" + to + "'");
      for (const auto& [trait, method] : ps.methods)
        if (!builtin_methods().find(method)) bad(path, "published.methods." + trait, "unknown method '" + method + "'");
      ps.unit = get<std::string>(p, "unit", path, "");
      ps.unit_column = get<std::string>(p, "unit_column", path, "");
      if (!ps.unit.empty()) (void)si_per_unit(ps.unit, path.string());
      if (ps.file.empty()) bad(path, "published.file", "required");
      if (!find_metric(ps.metric)) bad(path, "published.metric", "unknown metric '" + ps.metric + "'");
      if (!ps.trait.empty() && !find_trait(ps.trait)) bad(path, "published.trait", "unknown trait '" + ps.trait + "'");
      if (ps.per_item && ps.group.empty()) bad(path, "published.per_item", "needs published.group");
      if (ps.per_item && ps.metric != "laa" && ps.metric != "mape")
        bad(path, "published.per_item", "per-sample values exist for laa and mape only, not " + ps.metric);
      e.published.push_back(std::move(ps));
    }
  }
  if (const auto rows = root["rows"]) {
    if (!rows.IsSequence()) bad(path, "rows", "expected a list");
    for (const auto& n : rows) {
      if (!n.IsMap()) bad(path, "rows", "expected a list of mappings");
      for (const auto& kv : n)
        if (static const std::set<std::string> keys{"file", "title", "item", "trait", "traits", "methods", "truth",
                                                     "estimate", "error", "columns", "unit", "unit_column",
                                                     "error_kind"};
            !keys.count(kv.first.as<std::string>()))
          bad(path, "rows." + kv.first.as<std::string>(), "unknown key");
      RowsSpec r;
      r.file = get<std::string>(n, "file", path, "");
      if (r.file.empty()) bad(path, "rows.file", "required");
      r.title = get<std::string>(n, "title", path, r.file);
      r.item = get<std::vector<std::string>>(n, "item", path, {});
      r.trait = get<std::string>(n, "trait", path, "");
      r.traits = get<std::map<std::string, std::string>>(n, "traits", path, {});
      r.methods = get<std::map<std::string, std::string>>(n, "methods", path, {});
      r.truth = get<std::string>(n, "truth", path, "truth");
      r.estimate = get<std::string>(n, "estimate", path, "estimate");
      r.error = get<std::string>(n, "error", path, "");
      for (const auto& [method, cols] : get<std::map<std::string, std::vector<std::string>>>(n, "columns", path, {})) {
        if (cols.empty() || cols.size() > 2) bad(path, "rows.columns." + method, "expected [estimate, error] or [estimate]");
        r.columns[method] = {cols[0], cols.size() > 1 ? cols[1] : std::string()};
      }
      r.unit = get<std::string>(n, "unit", path, "");
      r.unit_column = get<std::string>(n, "unit_column", path, "");
      const std::string kind = get<std::string>(n, "error_kind", path, "relative");
      if (kind != "relative" && kind != "absolute")
        bad(path, "rows.error_kind", "'" + kind + "': expected relative or absolute");
      r.absolute = kind == "absolute";
      if (!r.unit.empty()) (void)si_per_unit(r.unit, path.string());
      if (r.unit.empty() && r.unit_column.empty()) bad(path, "rows.unit", "the table's unit (unit or unit_column) is required");
      if (!r.trait.empty() && !find_trait(r.trait)) bad(path, "rows.trait", "unknown trait '" + r.trait + "'");
      for (const auto& [from, to] : r.traits)
        if (!find_trait(to)) bad(path, "rows.traits." + from, "unknown trait '" + to + "'");
      for (const auto& [trait, method] : r.methods)
        if (!builtin_methods().find(method)) bad(path, "rows.methods." + trait, "unknown method '" + method + "'");
      for (const auto& [method, cols] : r.columns)
        if (!builtin_methods().find(method)) bad(path, "rows.columns." + method, "unknown method");
      if (!r.columns.empty() && r.trait.empty()) bad(path, "rows.columns", "needs rows.trait (the table's one trait)");
      if (r.columns.empty() && r.methods.empty()) bad(path, "rows", "needs methods (trait -> method) or columns");
      e.rows.push_back(std::move(r));
    }
  }
  if (const auto fits = root["fits"]) {
    std::vector<YAML::Node> nodes;
    if (fits.IsSequence())
      for (const auto& n : fits) nodes.push_back(n);
    else
      nodes.push_back(fits);
    for (const auto& f : nodes) {
      FitsSpec fs_;
      fs_.file = get<std::string>(f, "file", path, "");
      fs_.relation = get<std::string>(f, "relation", path, "");
      if (fs_.file.empty()) bad(path, "fits.file", "required");
      fs_.map = get<std::map<std::string, std::string>>(f, "map", path, {});
      if (fs_.map.empty()) bad(path, "fits.map", "required: the CSV's x names -> method/trait");
      for (const auto& [x, target] : fs_.map) {
        const auto slash = target.find('/');
        if (slash == std::string::npos || !find_trait(target.substr(slash + 1)))
          bad(path, "fits.map." + x, "'" + target + "': expected method/trait with a known trait");
      }
      e.fits.push_back(std::move(fs_));
    }
  }
  if (const auto sweeps = root["sweeps"]) {
    if (!sweeps.IsSequence()) bad(path, "sweeps", "expected a list");
    for (const auto& n : sweeps) {
      SweepSpec s;
      s.name = get<std::string>(n, "name", path, "");
      s.parameter = get<std::string>(n, "parameter", path, "");
      s.values = get<std::vector<double>>(n, "values", path, {});
      if (n["sensor"]) s.sensor = parse_sensor(get<std::string>(n, "sensor", path, ""));
      s.noise_mm = get<double>(n, "noise_mm", path, 0.0);
      s.density_per_mm2 = get<double>(n, "density_per_mm2", path, 1.0);
      s.keep_fraction = get<double>(n, "keep_fraction", path, 1.0);
      s.count = get<int>(n, "count", path, 0);
      s.metric = get<std::string>(n, "metric", path, "mape");
      s.method = get<std::string>(n, "method", path, "");
      s.option = get<std::string>(n, "option", path, "");
      s.settings = get<std::map<std::string, std::map<std::string, std::string>>>(n, "settings", path, {});
      for (const auto& [id, kv] : s.settings)
        validate_settings(id, options_of(id, "sweeps." + s.name + ".settings." + id), Settings(kv.begin(), kv.end()));
      if (s.name.empty()) bad(path, "sweeps.name", "required");
      const std::string key = "sweeps." + s.name;
      if (s.parameter != "noise_mm" && s.parameter != "density_per_mm2" && s.parameter != "keep_fraction" &&
          s.parameter != "option")
        bad(path, key + ".parameter", "'" + s.parameter + "' (known: noise_mm, density_per_mm2, keep_fraction, option)");
      if (s.values.empty()) bad(path, key + ".values", "required, a list of numbers");
      if (!find_metric(s.metric)) bad(path, key + ".metric", "unknown metric '" + s.metric + "'");
      if (s.parameter == "option") {
        if (s.method.empty() || s.option.empty()) bad(path, key, "an option sweep needs method and option");
        if (s.sensor || n["noise_mm"] || n["density_per_mm2"] || n["keep_fraction"] || n["count"])
          bad(path, key, "an option sweep runs on the main data: no sensor, noise_mm, density_per_mm2, keep_fraction or count");
        if (!e.pipeline.empty()) {
          // A stage or a method of the pipeline, by exact id.
          const Pipeline& pl = find_pipeline(e.pipeline);
          const std::vector<OptionSpec>* specs = nullptr;
          for (const auto& st : pl.steps)
            if (st.stage == s.method) specs = &builtin_stages().get(st.stage).options;
          for (const auto& m : pl.measures)
            if (m.method == s.method) specs = &builtin_methods().get(m.method).options;
          if (!specs) bad(path, key + ".method", fmt::format("'{}' is neither a stage nor a method of pipeline {}", s.method, e.pipeline));
          if (std::none_of(specs->begin(), specs->end(), [&](const OptionSpec& o) { return o.key == s.option; }))
            bad(path, key + ".option", fmt::format("{} has no option '{}'", s.method, s.option));
          for (double v : s.values) {
            Settings one;
            one[s.option] = fmt::format("{}", v);
            try {
              validate_settings(s.method, *specs, one);
            } catch (const Error& err) {
              bad(path, key + ".values", err.what());
            }
          }
          e.sweeps.push_back(std::move(s));
          continue;
        }
        const auto methods = builtin_methods().match(s.method);
        for (const Method* m : methods) {
          const bool has = std::any_of(m->options.begin(), m->options.end(),
                                       [&](const OptionSpec& o) { return o.key == s.option; });
          if (!has) bad(path, key + ".option", fmt::format("method {} has no option '{}'", m->id, s.option));
          for (double v : s.values) {
            Settings one;
            one[s.option] = fmt::format("{}", v);
            validate_settings(m->id, m->options, one);
          }
        }
      } else if (!s.method.empty() || !s.option.empty()) {
        bad(path, key, "method and option belong to parameter: option");
      }
      e.sweeps.push_back(std::move(s));
    }
  }
  return e;
}

std::string run_experiment(const ExperimentSpec& e, const fs::path& out, const ExperimentContext& ctx) {
  const Preset& preset = find_preset(e.preset);
  SynthOptions base;
  base.preset = e.preset;
  base.count = e.count;
  base.seed = e.seed;
  base.sensor = e.sensor;
  base.plant_cloud = parse_plant_cloud(e.plant_cloud);
  base.write_views = e.write_views;
  base.pose_rotation_error_deg = e.pose_rotation_error_deg;
  base.pose_translation_error = e.pose_translation_error;
  const auto main = synth_and_run(e, out, base, ctx, fmt::format("{}: {}", e.name, e.preset));

  std::string md = fmt::format("# Experiment {}\n\n{}\n\n", e.name, e.description);
  md += fmt::format("- data: preset `{}` ({}), {} samples, sensor {}, seed {}\n", e.preset, preset.description,
                    main.run.samples, sensor_name(e.sensor.value_or(preset.sensor)), e.seed);
  if (!e.pipeline.empty()) md += fmt::format("- pipeline: `{}` (its stages and their costs: [run/report.md](run/report.md))\n", e.pipeline);
  if (e.write_views)
    md += fmt::format("- raw views synthesised; the rig's reported view poses err by {} ° and {} mm per view (random "
                      "directions, seeded)\n",
                      e.pose_rotation_error_deg, e.pose_translation_error * 1e3);
  md += fmt::format("- methods: {}\n- commit: {}\n", fmt::join(main.run.methods, ", "), source_commit());
  for (const auto& [id, kv] : e.settings)
    for (const auto& [k, v] : kv) md += fmt::format("- setting: `{}` {} = {}\n", id, k, v);
  if (e.plant_cloud == "organs")
    md += "- plant rows: the plant's own points only (leaves, petioles, stem; segmentation assumed perfect)\n";
  if (!ctx.command_line.empty()) md += fmt::format("- command: `{}`\n", ctx.command_line);
  md += "- the main run's full report: [run/report.md](run/report.md)\n";
  md += main.segmentation_md;
  md += main.registration_md;

  for (const auto& p : e.published) md += published_section(e, p, main, ctx);
  for (const auto& f : e.fits) md += fits_section(e, f, main, ctx);
  for (const auto& r : e.rows) md += rows_section(e, r, main, ctx);

  for (const auto& sw : e.sweeps) {
    const fs::path dir = out / "sweeps" / sw.name;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) fail_input(fmt::format("experiment: cannot create {}: {}", dir.string(), ec.message()));
    const std::string xname = sw.parameter == "option" ? sw.option : sw.parameter;
    std::string csv = fmt::format("{},method,trait,n,{}\n", xname, sw.metric);
    // (method, trait) -> points of the sweep.
    std::map<std::pair<std::string, Trait>, PlotSeries> curves;
    std::string seg_rows;  // pipelines: leaves found per value
    for (double value : sw.values) {
      if (sw.parameter == "option" && !e.pipeline.empty()) {
        // The whole pipeline again on the main data, one stage's or method's
        // option at this value.
        const Dataset ds = read_dataset(out / "data");
        PipelineOptions po;
        po.seed = e.seed;
        po.jobs = ctx.jobs;
        for (const auto& [id, kv] : e.settings) po.settings[id] = Settings(kv.begin(), kv.end());
        for (const auto& [id, kv] : sw.settings)
          for (const auto& [k, v] : kv) po.settings[id][k] = v;
        po.settings[sw.method][sw.option] = fmt::format("{}", value);
        const PipelineResult pr = run_pipeline(find_pipeline(e.pipeline), ds, po);
        std::size_t found = 0, truth = 0, predicted = 0, stopped = 0;
        for (const auto& pl : pr.plants) {
          stopped += !pl.ok;
          if (pl.segmentation) {
            found += pl.segmentation->leaves_found;
            truth += pl.segmentation->leaves_true;
            predicted += pl.segmentation->leaves_predicted;
          }
        }
        // The registration's point RMS against the true poses after the
        // plant's last registration step, median over plants.
        std::map<std::string, double> last_rms;
        for (const auto& st : pr.stages)
          if (st.ok)
            if (const auto it = st.report.values.find("point_rms"); it != st.report.values.end())
              last_rms[st.plant_id] = it->second;  // stages are in step order per plant
        std::vector<double> rms;
        for (const auto& [id, v] : last_rms) rms.push_back(v);
        std::sort(rms.begin(), rms.end());
        const std::string rms_text =
            rms.empty() ? "–"
                        : fmt::format("{:.2f}", 1e3 * (rms.size() % 2 ? rms[rms.size() / 2]
                                                                      : 0.5 * (rms[rms.size() / 2 - 1] + rms[rms.size() / 2])));
        seg_rows += fmt::format("| {} | {}/{} | {} | {} | {} |\n", value, found, truth, predicted, stopped, rms_text);
        BootstrapOptions bo;
        bo.resamples = 0;
        bo.seed = e.seed;
        for (const auto& s : summarize(pr.run, bo)) {
          const double m = s.agreement.at(sw.metric).value;
          csv += fmt::format("{},{},{},{},{}\n", value, s.method, trait_id(s.trait), s.agreement.n, m);
          auto& curve = curves[{s.method, s.trait}];
          curve.name = s.method;
          curve.x.push_back(value);
          curve.y.push_back(m);
        }
        continue;
      }
      if (sw.parameter == "option") {
        // The main data again, the method(s) with this option value.
        const Dataset ds = read_dataset(out / "data");
        RunOptions ro;
        ro.seed = e.seed;
        ro.jobs = ctx.jobs;
        const auto methods = builtin_methods().match(sw.method);
        // The settings of the swept methods only (a run refuses settings
        // for methods it does not run).
        const auto swept = [&](const std::string& id) {
          return std::any_of(methods.begin(), methods.end(), [&](const Method* m) { return m->id == id; });
        };
        for (const auto& [id, kv] : e.settings)
          if (swept(id)) ro.settings[id] = Settings(kv.begin(), kv.end());
        for (const auto& [id, kv] : sw.settings)
          if (swept(id))
            for (const auto& [k, v] : kv) ro.settings[id][k] = v;
        for (const Method* m : methods) ro.settings[m->id][sw.option] = fmt::format("{}", value);
        const RunResult r = run_methods(ds, methods, ro);
        BootstrapOptions bo;
        bo.resamples = 0;
        bo.seed = e.seed;
        for (const auto& s : summarize(r, bo)) {
          const double m = s.agreement.at(sw.metric).value;
          csv += fmt::format("{},{},{},{},{}\n", value, s.method, trait_id(s.trait), s.agreement.n, m);
          auto& curve = curves[{s.method, s.trait}];
          curve.name = s.method;
          curve.x.push_back(value);
          curve.y.push_back(m);
        }
        continue;
      }
      SynthOptions so = base;
      so.count = sw.count > 0 ? sw.count : e.count;
      if (sw.sensor) so.sensor = sw.sensor;
      so.extra_noise_sd = (sw.parameter == "noise_mm" ? value : sw.noise_mm) * 1e-3;
      so.ideal_density = (sw.parameter == "density_per_mm2" ? value : sw.density_per_mm2) * 1e6;
      so.keep_fraction = sw.parameter == "keep_fraction" ? value : sw.keep_fraction;
      ExperimentSpec with = e;
      for (const auto& [id, kv] : sw.settings)
        for (const auto& [k, v] : kv) with.settings[id][k] = v;
      const auto c = synth_and_run(with, dir / "runs" / fmt::format("{}_{}", sw.parameter, value), so, ctx,
                                   fmt::format("{}: sweep {} = {}", e.name, sw.parameter, value));
      for (const auto& s : c.summary) {
        const double m = s.agreement.at(sw.metric).value;
        csv += fmt::format("{},{},{},{},{}\n", value, s.method, trait_id(s.trait), s.agreement.n, m);
        auto& curve = curves[{s.method, s.trait}];
        curve.name = s.method;
        curve.x.push_back(value);
        curve.y.push_back(m);
      }
    }
    write_file_atomic(dir / "sweep.csv", csv);
    if (sw.parameter == "option") {
      md += fmt::format("\n## Sweep: {} against option `{}` of `{}`\n\n", sw.metric, sw.option, sw.method);
      std::string with;
      for (const auto& [id, kv] : sw.settings)
        for (const auto& [k, v] : kv) with += fmt::format(", `{}` {} = {}", id, k, v);
      md += fmt::format("The main data, the other options as in the main run{}; the data: "
                        "[sweeps/{}/sweep.csv](sweeps/{}/sweep.csv).\n",
                        with, sw.name, sw.name);
      if (!seg_rows.empty())
        md += fmt::format("\nThe whole pipeline per value. Leaves found of leaves true (all plants), and the point RMS "
                          "against the true poses after the last registration step (median over plants; – without "
                          "one):\n\n| {} | leaves found / true | predicted | plants stopped | registration point RMS mm "
                          "|\n| ---: | ---: | ---: | ---: | ---: |\n{}",
                          sw.option, seg_rows);
    } else {
      md += fmt::format("\n## Sweep: {} against {}\n\n", sw.metric, sw.parameter);
      md += fmt::format("Sensor {}, {} samples per value; the data: [sweeps/{}/sweep.csv](sweeps/{}/sweep.csv).\n",
                        sensor_name(sw.sensor.value_or(e.sensor.value_or(preset.sensor))),
                        sw.count > 0 ? sw.count : (e.count > 0 ? e.count : preset.count), sw.name, sw.name);
    }
    std::set<Trait> traits;
    for (const auto& [key, curve] : curves) traits.insert(key.second);
    for (Trait t : traits) {
      std::vector<PlotSeries> series;
      for (const auto& [key, curve] : curves)
        if (key.second == t) series.push_back(curve);
      PlotSpec spec;
      spec.title = fmt::format("{}: {} against {}", trait_id(t), sw.metric, xname);
      spec.x_label = xname;
      spec.y_label = find_metric(sw.metric)->unit_kind == "percent" ? sw.metric + " (%)" : sw.metric;
      spec.identity_line = false;
      spec.connect = true;
      const std::string file = fmt::format("sweeps/{}/{}.png", sw.name, trait_id(t));
      write_file_atomic(out / file, plot_png(spec, series));
      md += fmt::format("\n### {} ({} against {})\n\n![{}]({})\n\n| method |", trait_id(t), sw.metric, xname,
                        file, file);
      for (double v : sw.values) md += fmt::format(" {} = {} |", xname, v);
      md += "\n| --- |";
      for (std::size_t i = 0; i < sw.values.size(); ++i) md += " ---: |";
      md += "\n";
      for (const auto& s : series) {
        md += fmt::format("| `{}` |", s.name);
        for (double y : s.y) md += " " + fmt_num(y) + " |";
        md += "\n";
      }
    }
  }
  write_file_atomic(out / "report.md", md);
  return md;
}

}  // namespace tb
