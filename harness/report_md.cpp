#include "harness/report_md.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <set>

#include "core/format.hpp"
#include "harness/failure_groups.hpp"
#include "harness/metric_display.hpp"
#include "harness/metrics.hpp"
#include "harness/outputs.hpp"
#include "harness/plots.hpp"

namespace tb {
namespace {

// What the methods said about how they measured (key points used, ...),
// once per method and distinct note, with the number of samples.
std::string notes_section(const RunResult& run) {
  std::map<std::pair<std::string, std::string>, std::set<std::string>> notes;
  for (const auto& r : run.rows)
    if (!r.notes.empty()) notes[{r.method, r.notes}].insert(r.sample_id);
  if (notes.empty()) return {};
  std::string md = "\n## Method notes\n\n| method | note | samples |\n| --- | --- | ---: |\n";
  for (const auto& [key, samples] : notes) md += fmt::format("| `{}` | {} | {} |\n", key.first, key.second, samples.size());
  return md;
}

// The methods' typed diagnostics, per method and key over the samples that
// gave a finite value (a sample's rows of several traits carry the same
// details: counted once).
std::string details_section(const RunResult& run) {
  std::map<std::pair<std::string, std::string>, std::map<std::string, double>> per_sample;
  for (const auto& r : run.rows)
    for (const auto& [key, v] : r.details)
      if (std::isfinite(v)) per_sample[{r.method, key}].emplace(r.sample_id, v);
  if (per_sample.empty()) return {};
  std::string md = "\n## Method details\n\nPer method and detail (SI, or as the detail's name says), over the samples: "
                   "median and range.\n\n| method | detail | samples | median | min | max |\n"
                   "| --- | --- | ---: | ---: | ---: | ---: |\n";
  for (const auto& [key, samples] : per_sample) {
    std::vector<double> v;
    for (const auto& [sample, x] : samples) v.push_back(x);
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    md += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", key.first, key.second, v.size(),
                      format_significant(median(v), 4), format_significant(*lo, 4), format_significant(*hi, 4));
  }
  return md;
}

}  // namespace

std::vector<ReportPlot> report_plots(const RunResult& run) {
  std::vector<ReportPlot> plots;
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
    spec.title = fmt::format("{}: estimate against truth", trait_id(t));
    spec.x_label = fmt::format("truth ({})", u.ascii);
    spec.y_label = fmt::format("estimate ({})", u.ascii);
    plots.push_back({t, fmt::format("plots/{}.png", trait_id(t)), plot_png(spec, series)});
  }
  return plots;
}

namespace {

// Near the top: a reader should know what is missing before reading the
// numbers. Grouped by method and reason (harness/failure_groups.hpp).
std::string failures_section(const RunResult& run, const std::vector<SummaryRow>& summary, const ReportContext& ctx) {
  const auto groups = failure_groups(run);
  std::size_t failed = 0;
  for (const auto& g : groups) failed += g.rows;
  std::string md = fmt::format("\n## Failures and what was not scored\n\n{} of {} result rows failed.\n", failed,
                               run.rows.size());
  const auto cell = [](std::string e) {
    std::replace(e.begin(), e.end(), '|', '/');
    std::replace(e.begin(), e.end(), '\n', ' ');
    return e;
  };
  if (!groups.empty()) {
    md += "\n| method | reason | samples | rows | sample ids |\n| --- | --- | ---: | ---: | --- |\n";
    for (const auto& g : groups) {
      std::string ids;
      const std::size_t shown = std::min<std::size_t>(g.samples.size(), 8);
      for (std::size_t i = 0; i < shown; ++i) ids += (i ? ", " : "") + g.samples[i];
      if (shown < g.samples.size()) ids += fmt::format(" and {} more", g.samples.size() - shown);
      md += fmt::format("| {} | {}{} | {} | {} | {} |\n", g.method.empty() ? "*sample not read*" : "`" + g.method + "`",
                        cell(g.reason), g.varies ? " (# differs by sample)" : "", g.samples.size(), g.rows, cell(ids));
    }
    md += "\nEvery failed row, with its message: `results.csv` (status `error`).\n";
  }
  // Coverage: what the scores rest on, of what there was to find.
  std::vector<std::string> coverage;
  for (const auto& s : summary)
    if (s.n_unmatched > 0 || s.n_spurious > 0)
      coverage.push_back(fmt::format("`{}` {}: {} of {} true, {} not found, {} spurious", s.method, trait_id(s.trait),
                                     s.n_matched(), s.n_truth, s.n_unmatched, s.n_spurious));
  if (!coverage.empty())
    md += fmt::format("\nCoverage: the leaf traits are scored only on the true leaves the segmentation delivered "
                      "(matched / true; not found: status `not_found` in `results.csv`; spurious: predicted leaves "
                      "matching no true leaf, not scored): {}.\n",
                      fmt::join(coverage, "; "));
  std::vector<std::string> unscored;
  for (const auto& s : summary)
    if (s.n_no_truth > 0) unscored.push_back(fmt::format("`{}` {}: {}", s.method, trait_id(s.trait), s.n_no_truth));
  if (!unscored.empty())
    md += fmt::format("\nMeasured but not scored (no truth to score against): {}.\n", fmt::join(unscored, "; "));
  const auto idle = methods_without_rows(run);
  if (!idle.empty())
    md += fmt::format("\nMethods with no rows (no sample of their level in the dataset): `{}`.\n", fmt::join(idle, "`, `"));
  for (const auto& l : ctx.left_out) md += fmt::format("\nLeft out of this run: {}\n", l);
  for (const auto& l : ctx.without_preprocessing) md += fmt::format("\nWithout the paper's pre-processing: {}.\n", l);
  return md;
}

// A dataset without truth still says something: whether the methods agree.
// Per trait with at least two methods, each pair on the samples where both
// gave a value: n, the mean difference (b - a), the Bland-Altman 95 % limits
// (mean +- 1.96 sd of the differences) and the mean |difference| relative to
// the pair's mean; then the estimates per sample (the first 40).
std::string agreement_without_truth(const RunResult& run) {
  std::map<Trait, std::map<std::string, std::map<std::string, double>>> est;  // trait -> method -> sample -> SI
  std::vector<std::string> samples;
  for (const auto& r : run.rows) {
    if (r.truth) return {};  // scored against truth: the tables above say it
    if (!r.ok || !r.estimate) continue;
    est[r.trait][r.method][r.sample_id] = *r.estimate;
    if (std::find(samples.begin(), samples.end(), r.sample_id) == samples.end()) samples.push_back(r.sample_id);
  }
  if (est.empty()) return {};
  std::string md =
      "\n## Agreement between methods (no truth in this dataset)\n\nNo sample has a truth value, so nothing is "
      "scored; instead, per pair of methods on the samples where both gave a value: the mean difference b − a, "
      "the Bland–Altman 95 % limits of agreement (mean ± 1.96 sd of the differences) and the mean |b − a| "
      "relative to the pair's mean.\n";
  for (const auto& [t, by_method] : est) {
    const auto u = display_unit(t);
    md += fmt::format("\n### {} ({})\n\n", trait_id(t), u.name);
    if (by_method.size() >= 2) {
      md += "| a | b | n | mean b − a | LoA | mean |b − a| / mean % |\n| --- | --- | ---: | ---: | --- | ---: |\n";
      for (auto a = by_method.begin(); a != by_method.end(); ++a)
        for (auto b = std::next(a); b != by_method.end(); ++b) {
          std::vector<double> va, vb;
          double rel = 0.0;
          for (const auto& [id, x] : a->second)
            if (const auto y = b->second.find(id); y != b->second.end()) {
              va.push_back(x);
              vb.push_back(y->second);
              const double mean = 0.5 * (x + y->second);
              rel += mean != 0.0 ? std::abs(y->second - x) / std::abs(mean) : 0.0;
            }
          if (va.empty()) continue;
          // Method a in the place of the truth: bias = mean(b - a), and the
          // Bland-Altman limits of harness/metrics.hpp.
          md += fmt::format("| `{}` | `{}` | {} | {} | {} to {} | {} |\n", a->first, b->first, va.size(),
                            format_significant(bias(va, vb) * u.per_si, 4),
                            format_significant(loa_low(va, vb) * u.per_si, 4),
                            format_significant(loa_high(va, vb) * u.per_si, 4),
                            format_significant(100.0 * rel / static_cast<double>(va.size()), 3));
        }
      md += "\n";
    }
    md += "| sample |";
    for (const auto& [m, v] : by_method) md += fmt::format(" `{}` |", m);
    md += "\n| --- |";
    for (std::size_t i = 0; i < by_method.size(); ++i) md += " ---: |";
    md += "\n";
    const std::size_t shown = std::min<std::size_t>(samples.size(), 40);
    for (std::size_t i = 0; i < shown; ++i) {
      md += "| " + samples[i] + " |";
      for (const auto& [m, v] : by_method) {
        const auto it = v.find(samples[i]);
        md += " " + (it == v.end() ? std::string("–") : format_significant(it->second * u.per_si, 4)) + " |";
      }
      md += "\n";
    }
    if (shown < samples.size()) md += fmt::format("\n… and {} more samples in results.csv.\n", samples.size() - shown);
  }
  return md;
}

}  // namespace

std::string report_md(const RunResult& run, const std::vector<SummaryRow>& summary,
                      const std::vector<SummaryRow>& by_group, const std::vector<CalibrationRow>& fits,
                      const ReportContext& ctx, const std::vector<ReportPlot>& plots) {
  std::string md = fmt::format("# {}\n\n", ctx.title);
  md += fmt::format("- dataset: `{}`, {} samples (shard {}/{})\n", run.dataset, run.samples, run.shard.index,
                    run.shard.count);
  md += fmt::format("- methods: {}\n", fmt::join(run.methods, ", "));
  md += fmt::format("- seed: {}; bootstrap: {} resamples, 95 % percentile intervals\n", run.seed,
                    ctx.bootstrap.resamples);
  md += fmt::format("- wall time: {} s\n", format_fixed(run.wall_seconds, 2));
  if (!ctx.command_line.empty()) md += fmt::format("- command: `{}`\n", ctx.command_line);
  if (run.units_missing > 0)
    md += fmt::format("- **partial**: the run was interrupted; {} work units did not finish and have no rows "
                      "(`--resume` completes it)\n",
                      run.units_missing);
  md += "\nMetrics: `bias` = mean(estimate − truth); `mape` = mean |e|/truth (%); `r2` = squared Pearson r "
        "of estimate and truth (what the papers print as R²); `r2_identity` = 1 − SS_res/SS_tot about the "
        "line estimate = truth (it drops below r2 when a method is biased); `ccc` = Lin's concordance; "
        "`loa` = Bland–Altman 95 % limits. Brackets: 95 % bootstrap interval.\n";

  md += failures_section(run, summary, ctx);
  md += agreement_without_truth(run);

  std::set<Trait> traits;
  for (const auto& s : summary) traits.insert(s.trait);
  for (Trait t : traits) {
    const auto u = display_unit(t);
    md += fmt::format("\n## {} ({})\n\n*{}*\n\n", trait_id(t), u.name, trait_info(t).definition);
    const bool covered = std::any_of(summary.begin(), summary.end(), [&](const SummaryRow& s) {
      return s.trait == t && (s.n_unmatched > 0 || s.n_spurious > 0);
    });
    md += fmt::format("| method | n |{} failed | bias | MAE | RMSE | MAPE % | R² | R² (y = x) | CCC | LoA | s / sample |\n",
                      covered ? " matched / true | spurious |" : "");
    md += fmt::format("| --- | ---: |{} ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | ---: |\n",
                      covered ? " ---: | ---: |" : "");
    const auto cell = [&](const SummaryRow& s, std::string_view name) {
      const auto& v = s.agreement.at(name);
      if (!std::isfinite(v.value)) return std::string("–");
      std::string c = display_metric(name, v.value, u);
      if (std::isfinite(v.ci95.low))
        c += fmt::format(" [{}, {}]", display_metric(name, v.ci95.low, u, 3), display_metric(name, v.ci95.high, u, 3));
      return c;
    };
    for (const auto& s : summary) {
      if (s.trait != t) continue;
      const auto lo = s.agreement.at("loa_low").value, hi = s.agreement.at("loa_high").value;
      md += fmt::format("| `{}` | {} |{} {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", s.method, s.agreement.n,
                        covered ? fmt::format(" {} / {} | {} |", s.n_matched(), s.n_truth, s.n_spurious) : "",
                        s.n_failed, cell(s, "bias"), cell(s, "mae"), cell(s, "rmse"), cell(s, "mape"),
                        cell(s, "r2"), cell(s, "r2_identity"), cell(s, "ccc"),
                        std::isfinite(lo) ? fmt::format("{} to {}", format_significant(lo * u.per_si, 3),
                                                        format_significant(hi * u.per_si, 3))
                                          : "–",
                        format_significant(s.median_seconds, 3));
    }
    bool groups = false;
    for (const auto& s : by_group) groups = groups || (s.trait == t && !s.group.empty());
    if (groups) {
      md += "\nBy group:\n\n| method | group | n | bias | MAE | MAPE % | R² |\n| --- | --- | ---: | ---: | ---: | ---: | ---: |\n";
      for (const auto& s : by_group) {
        if (s.trait != t) continue;
        const auto metric = [&](std::string_view name) { return display_metric(name, s.agreement.at(name).value, u); };
        md += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} |\n", s.method, s.group, s.agreement.n, metric("bias"),
                          metric("mae"), metric("mape"), metric("r2"));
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
                            metric_text("r2", c.fit.r2), format_significant(c.fit.rmse, 4),
                            c.fit.converged ? "yes" : "no");
    }
    for (const auto& p : plots)
      if (p.trait == t) md += fmt::format("\n![{} estimate against truth]({})\n", trait_id(t), p.file);
  }

  md += notes_section(run);
  md += details_section(run);

  md += ctx.extra_report;
  return md;
}

}  // namespace tb
