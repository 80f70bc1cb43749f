#include "harness/outputs.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "harness/plots.hpp"
#include "harness/report_html.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;

// Shortest text that reads back as the same double; empty for unknown.
std::string num(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }
std::string num(const std::optional<double>& v) { return v ? num(*v) : std::string(); }

nlohmann::json json_num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

// A metric's value in display units: trait-valued metrics scale with the
// trait's display unit; percentages and dimensionless ones do not.
double display(const MetricInfo& info, double v, const DisplayUnit& u) {
  return info.unit_kind == "trait" ? v * u.per_si : v;
}

std::string fmt_value(double v, int sig = 4) {
  if (!std::isfinite(v)) return "–";
  return fmt::format("{:.{}g}", v, sig);
}

// Correlation-like metrics live in [-1, 1] and matter in the third and fourth
// decimal: fixed decimals, so 0.99995 does not print as 1.
bool fixed_decimals(std::string_view metric) {
  return metric == "r2" || metric == "r2_identity" || metric == "pearson_r" || metric == "ccc";
}
std::string fmt_metric(std::string_view metric, double v, int sig = 4) {
  if (!std::isfinite(v)) return "–";
  return fixed_decimals(metric) ? fmt::format("{:.4f}", v) : fmt_value(v, sig);
}

}  // namespace

DisplayUnit display_unit(Trait trait) {
  const auto& info = trait_info(trait);
  switch (info.quantity) {
    case Quantity::Length:
      if (trait == Trait::HeightRelative || trait == Trait::HeightAbsolute || trait == Trait::HeightExtent ||
          trait == Trait::StemHeight)
        return {"cm", 100.0};
      return {"mm", 1000.0};
    case Quantity::Area: return {"cm²", 1e4};
    case Quantity::Volume: return {"cm³", 1e6};
    case Quantity::Angle: return {"deg", 1.0};
  }
  return {"", 1.0};
}

std::string results_csv(const RunResult& run) {
  std::string out = "sample_id,method,trait,truth,estimate,status,error,seconds\n";
  for (const auto& r : run.rows)
    out += fmt::format("{},{},{},{},{},{},{},{}\n", csv_field(r.sample_id), csv_field(r.method), trait_id(r.trait),
                       num(r.truth), num(r.estimate), r.ok ? "ok" : "error", csv_field(r.error), num(r.seconds));
  return out;
}

std::string summary_csv(const std::vector<SummaryRow>& summary) {
  std::string out = "method,trait,unit,n,n_failed,n_no_truth,median_seconds";
  for (const auto& m : metric_infos())
    if (m.name != "n") out += fmt::format(",{0},{0}_low,{0}_high", m.name);
  out += '\n';
  for (const auto& s : summary) {
    out += fmt::format("{},{},{},{},{},{},{}", csv_field(s.method), trait_id(s.trait),
                       si_unit(trait_info(s.trait).quantity), s.agreement.n, s.n_failed, s.n_no_truth,
                       num(s.median_seconds));
    for (const auto& m : metric_infos()) {
      if (m.name == "n") continue;
      const auto& v = s.agreement.at(m.name);
      out += fmt::format(",{},{},{}", num(v.value), num(v.ci95.low), num(v.ci95.high));
    }
    out += '\n';
  }
  return out;
}

std::string summary_json(const RunResult& run, const std::vector<SummaryRow>& summary,
                         const std::vector<SummaryRow>& by_group, const std::vector<CalibrationRow>& fits,
                         const ReportContext& ctx) {
  const auto rows = [](const std::vector<SummaryRow>& in) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& s : in) {
      nlohmann::json o;
      o["method"] = s.method;
      o["trait"] = trait_id(s.trait);
      if (!s.group.empty()) o["group"] = s.group;
      o["unit"] = si_unit(trait_info(s.trait).quantity);
      o["n"] = s.agreement.n;
      o["n_failed"] = s.n_failed;
      o["n_no_truth"] = s.n_no_truth;
      o["median_seconds"] = json_num(s.median_seconds);
      nlohmann::json metrics = nlohmann::json::object();
      for (const auto& m : metric_infos()) {
        if (m.name == "n") continue;
        const auto& v = s.agreement.at(m.name);
        metrics[std::string(m.name)] = {{"value", json_num(v.value)},
                                        {"low", json_num(v.ci95.low)},
                                        {"high", json_num(v.ci95.high)}};
      }
      o["metrics"] = std::move(metrics);
      arr.push_back(std::move(o));
    }
    return arr;
  };
  nlohmann::json j;
  j["run"] = {{"dataset", run.dataset},
              {"samples", run.samples},
              {"methods", run.methods},
              {"seed", run.seed},
              {"shard", fmt::format("{}/{}", run.shard.index, run.shard.count)},
              {"bootstrap_resamples", ctx.bootstrap.resamples},
              {"bootstrap_seed", ctx.bootstrap.seed},
              {"command", ctx.command_line}};
  j["summary"] = rows(summary);
  j["by_group"] = rows(by_group);
  nlohmann::json fit_rows = nlohmann::json::array();
  for (const auto& c : fits)
    fit_rows.push_back({{"method", c.method}, {"trait", trait_id(c.trait)}, {"model", c.fit.model},
                    {"a", json_num(c.fit.a)}, {"b", json_num(c.fit.b)}, {"c", json_num(c.fit.c)},
                    {"r2", json_num(c.fit.r2)}, {"rmse", json_num(c.fit.rmse)}, {"n", c.fit.n},
                    {"converged", c.fit.converged}, {"formula", c.fit.formula},
                    {"x", "estimate (SI)"}, {"y", "truth (SI)"}});
  j["calibration"] = std::move(fit_rows);
  // Names come from users' files (species, groups, paths) and need not be
  // UTF-8; replace invalid bytes rather than fail after the run.
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string summary_table(const std::vector<SummaryRow>& summary) {
  const std::vector<std::string> metrics{"bias", "mae", "rmse", "mape", "r2", "r2_identity"};
  std::vector<std::vector<std::string>> cells;
  cells.push_back({"method", "trait", "unit", "n", "failed", "bias", "MAE", "RMSE", "MAPE %", "R²", "R²(y=x)"});
  for (const auto& s : summary) {
    const auto u = display_unit(s.trait);
    std::vector<std::string> row{s.method, std::string(trait_id(s.trait)), u.name, std::to_string(s.agreement.n),
                                 std::to_string(s.n_failed)};
    for (const auto& name : metrics) {
      const auto& info = *std::find_if(metric_infos().begin(), metric_infos().end(),
                                       [&](const MetricInfo& i) { return i.name == name; });
      row.push_back(fmt_metric(name, display(info, s.agreement.at(name).value, u)));
    }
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

namespace {

std::string report_md(const RunResult& run, const std::vector<SummaryRow>& summary,
                      const std::vector<SummaryRow>& by_group, const std::vector<CalibrationRow>& fits,
                      const ReportContext& ctx, const std::vector<std::pair<Trait, std::string>>& plots) {
  std::string md = fmt::format("# {}\n\n", ctx.title);
  md += fmt::format("- dataset: `{}`, {} samples (shard {}/{})\n", run.dataset, run.samples, run.shard.index,
                    run.shard.count);
  md += fmt::format("- methods: {}\n", fmt::join(run.methods, ", "));
  md += fmt::format("- seed: {}; bootstrap: {} resamples, 95 % percentile intervals\n", run.seed,
                    ctx.bootstrap.resamples);
  md += fmt::format("- wall time: {:.2f} s\n", run.wall_seconds);
  if (!ctx.command_line.empty()) md += fmt::format("- command: `{}`\n", ctx.command_line);
  md += "\nMetrics: `bias` = mean(estimate − truth); `mape` = mean |e|/truth (%); `r2` = squared Pearson r "
        "of estimate and truth (what the papers print as R²); `r2_identity` = 1 − SS_res/SS_tot about the "
        "line estimate = truth (it drops below r2 when a method is biased); `ccc` = Lin's concordance; "
        "`loa` = Bland–Altman 95 % limits. Brackets: 95 % bootstrap interval.\n";

  std::set<Trait> traits;
  for (const auto& s : summary) traits.insert(s.trait);
  for (Trait t : traits) {
    const auto u = display_unit(t);
    md += fmt::format("\n## {} ({})\n\n*{}*\n\n", trait_id(t), u.name, trait_info(t).definition);
    md += "| method | n | failed | bias | MAE | RMSE | MAPE % | R² | R² (y = x) | CCC | LoA | s / sample |\n";
    md += "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | ---: |\n";
    const auto cell = [&](const SummaryRow& s, std::string_view name) {
      const auto& info = *std::find_if(metric_infos().begin(), metric_infos().end(),
                                       [&](const MetricInfo& i) { return i.name == name; });
      const auto& v = s.agreement.at(name);
      if (!std::isfinite(v.value)) return std::string("–");
      std::string c = fmt_metric(name, display(info, v.value, u));
      if (std::isfinite(v.ci95.low))
        c += fmt::format(" [{}, {}]", fmt_metric(name, display(info, v.ci95.low, u), 3),
                         fmt_metric(name, display(info, v.ci95.high, u), 3));
      return c;
    };
    for (const auto& s : summary) {
      if (s.trait != t) continue;
      const auto lo = s.agreement.at("loa_low").value, hi = s.agreement.at("loa_high").value;
      md += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", s.method, s.agreement.n,
                        s.n_failed, cell(s, "bias"), cell(s, "mae"), cell(s, "rmse"), cell(s, "mape"),
                        cell(s, "r2"), cell(s, "r2_identity"), cell(s, "ccc"),
                        std::isfinite(lo) ? fmt::format("{} to {}", fmt_value(lo * u.per_si, 3),
                                                        fmt_value(hi * u.per_si, 3))
                                          : "–",
                        fmt_value(s.median_seconds, 3));
    }
    bool groups = false;
    for (const auto& s : by_group) groups = groups || (s.trait == t && !s.group.empty());
    if (groups) {
      md += "\nBy group:\n\n| method | group | n | bias | MAE | MAPE % | R² |\n| --- | --- | ---: | ---: | ---: | ---: | ---: |\n";
      for (const auto& s : by_group) {
        if (s.trait != t) continue;
        md += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} |\n", s.method, s.group, s.agreement.n,
                          fmt_value(s.agreement.at("bias").value * u.per_si),
                          fmt_value(s.agreement.at("mae").value * u.per_si), fmt_value(s.agreement.at("mape").value),
                          fmt_metric("r2", s.agreement.at("r2").value));
      }
    }
    bool any_fit = false;
    for (const auto& c : fits) any_fit = any_fit || c.trait == t;
    if (any_fit) {
      md += fmt::format("\nCalibration, truth = f(estimate) in {} (lettuce-kinect Table 3 style; R² of the fitted curve):\n\n"
                        "| method | model | formula | R² | RMSE | converged |\n| --- | --- | --- | ---: | ---: | --- |\n",
                        si_unit(trait_info(t).quantity));
      for (const auto& c : fits)
        if (c.trait == t)
          md += fmt::format("| `{}` | {} | `{}` | {} | {} | {} |\n", c.method, c.fit.model, c.fit.formula,
                            fmt_metric("r2", c.fit.r2), fmt_value(c.fit.rmse), c.fit.converged ? "yes" : "no");
    }
    for (const auto& [pt, file] : plots)
      if (pt == t) md += fmt::format("\n![{} estimate against truth]({})\n", trait_id(t), file);
  }

  // What the methods said about how they measured (key points used, ...),
  // once per method and distinct note, with the number of samples.
  std::map<std::pair<std::string, std::string>, std::set<std::string>> notes;
  for (const auto& r : run.rows)
    if (!r.notes.empty()) notes[{r.method, r.notes}].insert(r.sample_id);
  if (!notes.empty()) {
    md += "\n## Method notes\n\n| method | note | samples |\n| --- | --- | ---: |\n";
    for (const auto& [key, samples] : notes) md += fmt::format("| `{}` | {} | {} |\n", key.first, key.second, samples.size());
  }

  std::vector<const ResultRow*> failed;
  for (const auto& r : run.rows)
    if (!r.ok) failed.push_back(&r);
  md += fmt::format("\n## Failures\n\n{} of {} result rows failed.\n", failed.size(), run.rows.size());
  if (!failed.empty()) {
    md += "\n| sample | method | trait | error |\n| --- | --- | --- | --- |\n";
    const std::size_t shown = std::min<std::size_t>(failed.size(), 50);
    for (std::size_t i = 0; i < shown; ++i) {
      std::string e = failed[i]->error;
      std::replace(e.begin(), e.end(), '|', '/');
      std::replace(e.begin(), e.end(), '\n', ' ');
      md += fmt::format("| {} | `{}` | {} | {} |\n", failed[i]->sample_id, failed[i]->method,
                        trait_id(failed[i]->trait), e);
    }
    if (shown < failed.size()) md += fmt::format("\n… and {} more in results.csv.\n", failed.size() - shown);
  }
  md += ctx.extra_report;
  return md;
}

}  // namespace

std::vector<SummaryRow> write_run_outputs(const fs::path& out, const RunResult& run, const ReportContext& ctx) {
  // Everything is computed and encoded first, so that a failure (a plot, an
  // encoding) leaves the previous outputs untouched rather than half replaced.
  const auto summary = summarize(run, ctx.bootstrap, false);
  bool has_groups = false;
  for (const auto& r : run.rows) has_groups = has_groups || !r.group.empty();
  const auto by_group = has_groups ? summarize(run, ctx.bootstrap, true) : std::vector<SummaryRow>{};
  const auto fits = calibrate(run);

  std::vector<std::pair<std::string, std::string>> files;  // relative path, bytes
  std::vector<std::pair<Trait, std::string>> plots;
  std::set<Trait> traits;
  for (const auto& r : run.rows) traits.insert(r.trait);
  for (Trait t : traits) {
    const auto u = display_unit(t);
    std::vector<PlotSeries> series;
    for (const auto& m : run.methods) {
      PlotSeries s{m, {}, {}};
      for (const auto& r : run.rows)
        if (r.method == m && r.trait == t && r.ok && r.truth) {
          s.x.push_back(*r.truth * u.per_si);
          s.y.push_back(*r.estimate * u.per_si);
        }
      if (!s.x.empty()) series.push_back(std::move(s));
    }
    if (series.empty()) continue;
    PlotSpec spec;
    // Hershey fonts have no superscripts.
    const std::string ascii_unit = u.name == "cm²" ? "cm2" : u.name == "cm³" ? "cm3" : u.name;
    spec.title = fmt::format("{}: estimate against truth", trait_id(t));
    spec.x_label = fmt::format("truth ({})", ascii_unit);
    spec.y_label = fmt::format("estimate ({})", ascii_unit);
    const std::string file = fmt::format("plots/{}.png", trait_id(t));
    files.emplace_back(file, plot_png(spec, series));
    plots.emplace_back(t, file);
  }
  files.emplace_back("results.csv", results_csv(run));
  files.emplace_back("summary.csv", summary_csv(summary));
  files.emplace_back("summary.json", summary_json(run, summary, by_group, fits, ctx));
  files.emplace_back("report.md", report_md(run, summary, by_group, fits, ctx, plots));
  files.emplace_back("report.html", report_html(run, summary,
                                                {.title = ctx.title, .command_line = ctx.command_line,
                                                 .seed = run.seed, .bootstrap_resamples = ctx.bootstrap.resamples}));
  for (const auto& f : ctx.extra_files) files.push_back(f);

  std::error_code ec;
  fs::create_directories(out / "plots", ec);
  if (ec) fail_input(fmt::format("cannot create output folder {}: {}", (out / "plots").string(), ec.message()));
  for (const auto& [file, bytes] : files) write_file_atomic(out / file, bytes);
  // Plots of an earlier run into the same folder, of traits this run has
  // not, would sit beside this report as if they were its own.
  std::set<std::string> written;
  for (const auto& [file, bytes] : files) written.insert(file);
  for (const auto& e : fs::directory_iterator(out / "plots", ec))
    if (e.path().extension() == ".png" && !written.count("plots/" + e.path().filename().string()))
      fs::remove(e.path(), ec);
  return summary;
}

}  // namespace tb
