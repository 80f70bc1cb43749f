// report.html, built in three parts: the HTML text written here (headings,
// tables, one empty container per chart), one JSON block (the run's facts,
// named datasets in display units, a Vega-Lite specification per container)
// and a short script that hands each specification to vegaEmbed and records
// on <body> how many charts drew. Specifications name their data
// ({"data": {"name": ...}}) and the script attaches those datasets, so a
// dataset drawn by several charts is in the page once.
#include "harness/report_html.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string_view>

#include "core/format.hpp"
#include "harness/failure_groups.hpp"
#include "harness/metrics.hpp"
#include "harness/outputs.hpp"
#include "third_party/vega/vega_embedded.hpp"

namespace tb {
namespace {

using nlohmann::json;

// Users' strings need not be UTF-8 (names from files, paths); the page is
// declared UTF-8, so invalid bytes become U+FFFD here, as the JSON block's
// encoder does with them.
std::string valid_utf8(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    bool ok = len > 0 && i + len <= s.size();
    for (std::size_t k = 1; ok && k < len; ++k) ok = (static_cast<unsigned char>(s[i + k]) & 0xC0) == 0x80;
    if (ok && len > 1) {
      // Overlong forms, surrogates and values past U+10FFFF are invalid too.
      char32_t cp = c & (0x7F >> len);
      for (std::size_t k = 1; k < len; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
      const char32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
      ok = cp >= least[len] && cp <= 0x10FFFF && (cp < 0xD800 || cp > 0xDFFF);
    }
    if (ok) {
      out.append(s.substr(i, len));
      i += len;
    } else {
      out += "\xEF\xBF\xBD";
      ++i;
    }
  }
  return out;
}

// `x` spans (as the markdown report writes them) as <code>x</code>; the text
// is escaped already.
std::string code_spans(const std::string& escaped) {
  std::string out;
  bool open = false;
  for (const char c : escaped) {
    if (c == '`') {
      out += open ? "</code>" : "<code>";
      open = !open;
    } else {
      out += c;
    }
  }
  if (open) out += "</code>";
  return out;
}

std::string html(std::string_view s) {
  std::string out;
  for (char c : valid_utf8(s)) switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  return out;
}

// The JSON block sits in <script type="application/json">: with "<" and ">"
// written as \u escapes no "</script" or "<!--" can occur in it ("&" too,
// so that no reader takes it for an entity). All three can only occur
// inside JSON strings, where the escapes read back as the same text.
std::string script_json(const json& j) {
  const auto text = j.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size() + text.size() / 50);
  for (char c : text) switch (c) {
      case '<': out += "\\u003c"; break;
      case '>': out += "\\u003e"; break;
      case '&': out += "\\u0026"; break;
      default: out += c;
    }
  return out;
}

json num(double v) { return std::isfinite(v) ? json(v) : json(); }
json text(std::string_view s) { return valid_utf8(s); }

const MetricInfo& metric(std::string_view name) { return *find_metric(name); }

// A metric in display units: trait-valued metrics scale with the trait's
// unit; percentages and dimensionless ones do not.
double shown(std::string_view name, double v, const DisplayUnit& u) {
  return metric(name).unit_kind == "trait" ? v * u.per_si : v;
}

// Correlation-like metrics matter in the third and fourth decimal: fixed
// decimals, so 0.99995 does not print as 1 (as report.md does).
std::string fmt_metric(std::string_view name, double v, int digits = 4) {
  const bool fixed = name == "r2" || name == "r2_identity" || name == "pearson_r" || name == "ccc";
  return fixed ? format_fixed(v, 4) : format_significant(v, digits);
}

// Ten dark colours, then their light partners (Vega's tableau20, reordered
// so that the first ten methods of a trait never share a hue).
constexpr std::string_view palette[] = {"#4c78a8", "#f58518", "#54a24b", "#e45756", "#b279a2", "#b79a20", "#439894",
                                        "#d67195", "#9e765f", "#79706e", "#9ecae9", "#ffbf79", "#88d27a", "#ff9d98",
                                        "#d6a5c9", "#f2cf5b", "#83bcb6", "#fcbfd2", "#d8b5a5", "#bab0ac"};

// Colour by method, the same in every chart of a section. Legends show
// whole method ids: Vega-Lite cuts labels at 160 px unless told otherwise.
json colour(const std::vector<std::string>& methods, bool legend) {
  json range = json::array();
  for (std::size_t i = 0; i < methods.size(); ++i) range.push_back(palette[i % std::size(palette)]);
  json c = {{"field", "method"},
            {"type", "nominal"},
            {"title", "method"},
            {"scale", {{"domain", methods}, {"range", range}}}};
  c["legend"] = legend ? json{{"labelLimit", 0}, {"symbolType", "circle"}, {"symbolOpacity", 1}} : json();
  return c;
}

json quantitative(std::string_view field, std::string_view title) {
  return {{"field", field}, {"type", "quantitative"}, {"title", title}};
}

json tip(std::string_view field, std::string_view title, bool number = true) {
  json t = {{"field", field}, {"title", title}};
  if (number) {
    t["type"] = "quantitative";
    t["format"] = ".4~g";
  }
  return t;
}

// Every specification's shared part: full labels everywhere, a quiet frame.
json with_config(json spec) {
  spec["config"] = {{"legend", {{"labelLimit", 0}, {"titleLimit", 0}}},
                    {"axis", {{"labelLimit", 0}, {"titleLimit", 0}}},
                    {"header", {{"labelLimit", 0}, {"titleLimit", 0}}},
                    {"view", {{"stroke", "#ddd"}}},
                    {"title", {{"anchor", "start"}, {"fontSize", 14}, {"subtitleColor", "#555"}}}};
  return spec;
}

// The page under construction: HTML text, datasets and charts.
struct Page {
  std::string body;
  json datasets = json::object();
  json charts = json::array();

  // Adds a chart container to `body` and its specification to `charts`.
  void chart(json spec, std::string_view kind, std::string_view file_stem) {
    const auto id = fmt::format("chart-{}", charts.size() + 1);
    body += fmt::format("<div class=\"chart\" id=\"{}\" data-kind=\"{}\"></div>\n", id, kind);
    charts.push_back({{"id", id}, {"file", text(file_stem)}, {"spec", with_config(std::move(spec))}});
  }
};

std::string trait_name(Trait t) { return std::string(trait_id(t)); }

void header(Page& page, const RunResult& run, const ReportHtmlContext& ctx) {
  auto& b = page.body;
  b += fmt::format("<header>\n<h1>{}</h1>\n<dl class=\"facts\">\n", html(ctx.title));
  b += fmt::format("<dt>dataset</dt><dd><code>{}</code>, {} samples", html(run.dataset), run.samples);
  if (run.shard.count > 1) b += fmt::format(" (shard {}/{})", run.shard.index, run.shard.count);
  b += "</dd>\n";
  std::string methods;
  for (const auto& m : run.methods) methods += fmt::format("{}<code>{}</code>", methods.empty() ? "" : ", ", html(m));
  b += fmt::format("<dt>methods</dt><dd>{} ({})</dd>\n", run.methods.size(), methods);
  b += fmt::format("<dt>seed</dt><dd>{}</dd>\n", ctx.seed.value_or(run.seed));
  b += fmt::format("<dt>wall time</dt><dd>{} s</dd>\n", format_significant(run.wall_seconds, 3));
  if (!ctx.command_line.empty())
    b += fmt::format("<dt>command</dt><dd><code>{}</code></dd>\n", html(ctx.command_line));
  b += "</dl>\n</header>\n";
}

// Failures first: a reader should know what is missing before reading the
// numbers. Grouped by method and reason, counted in samples (one failed
// method call fails every trait row of that sample).
void failures(Page& page, const RunResult& run, const std::vector<SummaryRow>& summary, const ReportHtmlContext& ctx) {
  auto& b = page.body;
  b += "<section id=\"failures\">\n<h2>Failures and what was not scored</h2>\n";
  const auto groups = failure_groups(run);
  std::size_t failed_rows = 0;
  for (const auto& g : groups) failed_rows += g.rows;
  b += fmt::format("<p>{} of {} result rows failed.</p>\n", failed_rows, run.rows.size());
  if (!groups.empty()) {
    b += "<table class=\"failures\">\n<thead><tr><th>method</th><th>reason</th><th class=\"n\">samples</th>"
         "<th class=\"n\">rows</th><th>sample ids</th></tr></thead>\n<tbody>\n";
    for (const auto& g : groups) {
      // One message: as written. Several that differ only in numbers: the
      // pattern, numbers shown as #.
      const std::string reason = g.varies ? g.reason + "  (# differs by sample)" : g.reason;
      std::string ids;
      const std::size_t shown_ids = std::min<std::size_t>(g.samples.size(), 12);
      for (std::size_t i = 0; i < shown_ids; ++i) ids += fmt::format("{}<code>{}</code>", i ? " " : "", html(g.samples[i]));
      if (shown_ids < g.samples.size()) ids += fmt::format(" … and {} more", g.samples.size() - shown_ids);
      b += fmt::format("<tr><td>{}</td><td class=\"reason\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td>{}</td></tr>\n",
                       g.method.empty() ? "<em>sample not read</em>" : fmt::format("<code>{}</code>", html(g.method)),
                       html(reason), g.samples.size(), g.rows, ids);
    }
    b += "</tbody>\n</table>\n";
  }

  std::vector<std::string> coverage;
  for (const auto& s : summary)
    if (s.n_unmatched > 0 || s.n_spurious > 0)
      coverage.push_back(fmt::format("<code>{}</code> {}: {} of {} true, {} not found, {} spurious", html(s.method),
                                     trait_id(s.trait), s.n_matched(), s.n_truth, s.n_unmatched, s.n_spurious));
  if (!coverage.empty())
    b += fmt::format("<p>Coverage: the leaf traits are scored only on the true leaves the segmentation delivered "
                     "(matched / true; not found: status <code>not_found</code> in <code>results.csv</code>; "
                     "spurious: predicted leaves matching no true leaf, not scored): {}.</p>\n",
                     fmt::join(coverage, "; "));
  std::vector<std::string> unscored;
  for (const auto& s : summary)
    if (s.n_no_truth > 0)
      unscored.push_back(fmt::format("<code>{}</code> {}: {}", html(s.method), trait_id(s.trait), s.n_no_truth));
  if (!unscored.empty())
    b += fmt::format("<p>Measured but not scored (no truth to score against): {}.</p>\n", fmt::join(unscored, "; "));
  std::vector<std::string> idle;
  for (const auto& m : methods_without_rows(run)) idle.push_back(fmt::format("<code>{}</code>", html(m)));
  if (!idle.empty())
    b += fmt::format("<p>Methods with no rows (no sample of their level in the dataset): {}.</p>\n",
                     fmt::join(idle, ", "));
  if (!ctx.left_out.empty()) {
    b += "<p>Left out of this run:</p>\n<ul>\n";
    for (const auto& l : ctx.left_out) b += fmt::format("<li>{}</li>\n", html(l));
    b += "</ul>\n";
  }
  for (const auto& l : ctx.without_preprocessing)
    b += fmt::format("<p class=\"caveat\">Without the paper's pre-processing: {}.</p>\n", code_spans(html(l)));
  b += "</section>\n";
}

std::string cell(const SummaryRow& s, std::string_view name, const DisplayUnit& u) {
  const auto& v = s.agreement.at(name);
  if (!std::isfinite(v.value)) return "–";
  std::string c = fmt_metric(name, shown(name, v.value, u));
  if (std::isfinite(v.ci95.low))
    c += fmt::format(" <span class=\"ci\">[{}, {}]</span>", fmt_metric(name, shown(name, v.ci95.low, u), 3),
                     fmt_metric(name, shown(name, v.ci95.high, u), 3));
  return c;
}

void summary_table(Page& page, const std::vector<const SummaryRow*>& rows, const DisplayUnit& u,
                   const ReportHtmlContext& ctx) {
  auto& b = page.body;
  // The "no truth" column only where it says something: the table is wide.
  const bool no_truth = std::any_of(rows.begin(), rows.end(), [](const SummaryRow* s) { return s->n_no_truth > 0; });
  b += "<div class=\"table-wrap\"><table class=\"summary\">\n<thead><tr><th>method</th><th class=\"n\">n</th>"
       "<th class=\"n\">failed</th>";
  if (no_truth) b += "<th class=\"n\">no truth</th>";
  const bool covered = std::any_of(rows.begin(), rows.end(),
                                   [](const SummaryRow* s) { return s->n_unmatched > 0 || s->n_spurious > 0; });
  if (covered) b += "<th class=\"n\">matched / true</th><th class=\"n\">spurious</th>";
  for (const auto* h : {"bias", "MAE", "RMSE"}) b += fmt::format("<th>{} ({})</th>", h, html(u.name));
  b += "<th>MAPE %</th><th>R²</th><th>R² (y = x)</th><th>CCC</th><th>slope</th>";
  b += fmt::format("<th>intercept ({0})</th><th>LoA ({0})</th><th class=\"n\">s / sample</th></tr></thead>\n<tbody>\n",
                   html(u.name));
  for (const auto* s : rows) {
    const auto lo = s->agreement.at("loa_low"), hi = s->agreement.at("loa_high");
    b += fmt::format("<tr><td><code>{}</code></td><td class=\"n\">{}</td><td class=\"n\">{}</td>", html(s->method),
                     s->agreement.n, s->n_failed);
    if (no_truth) b += fmt::format("<td class=\"n\">{}</td>", s->n_no_truth);
    if (covered)
      b += fmt::format("<td class=\"n\">{} / {}</td><td class=\"n\">{}</td>", s->n_matched(), s->n_truth, s->n_spurious);
    for (const auto* m : {"bias", "mae", "rmse", "mape", "r2", "r2_identity", "ccc", "slope", "intercept"})
      b += fmt::format("<td>{}</td>", cell(*s, m, u));
    b += fmt::format("<td class=\"loa\">{}</td><td class=\"n\">{}</td></tr>\n",
                     std::isfinite(lo.value) ? fmt::format("{} to {}", format_significant(lo.value * u.per_si, 3),
                                                           format_significant(hi.value * u.per_si, 3))
                                             : "–",
                     format_significant(s->median_seconds, 3));
  }
  b += "</tbody>\n</table></div>\n";
  b += "<p class=\"note\">Brackets: 95 % bootstrap interval";
  if (ctx.bootstrap_resamples) b += fmt::format(" ({} resamples of the samples)", *ctx.bootstrap_resamples);
  b += ". LoA: Bland–Altman 95 % limits of agreement. s / sample: median wall time of the method per sample.</p>\n";
}

void trait_section(Page& page, Trait t, const RunResult& run, const std::vector<SummaryRow>& summary,
                   const ReportHtmlContext& ctx) {
  const auto u = display_unit(t);
  const auto id = trait_name(t);
  const auto unit = valid_utf8(u.name);
  auto& b = page.body;
  b += fmt::format("<section class=\"trait\" id=\"trait-{0}\">\n<h2>{0} ({1})</h2>\n<p class=\"definition\">{2}</p>\n",
                   id, html(u.name), html(trait_info(t).definition));

  std::vector<const SummaryRow*> rows;
  for (const auto& s : summary)
    if (s.trait == t && s.group.empty()) rows.push_back(&s);
  summary_table(page, rows, u, ctx);

  // The methods with an estimate of this trait, in run order; any that
  // run.methods does not list (a RunResult assembled by hand) after them.
  std::vector<std::string> methods;
  const auto add_method = [&](const std::string& m) {
    if (std::find(methods.begin(), methods.end(), m) == methods.end()) methods.push_back(m);
  };
  for (const auto& m : run.methods)
    if (std::any_of(run.rows.begin(), run.rows.end(),
                    [&](const ResultRow& r) { return r.method == m && r.trait == t && r.ok && r.estimate; }))
      add_method(m);
  for (const auto& r : run.rows)
    if (r.trait == t && r.ok && r.estimate) add_method(r.method);

  json data = json::array(), seconds = json::array();
  bool groups = false, scored = false;
  double lo = INFINITY, hi = -INFINITY;
  std::map<std::string, std::pair<double, double>> truth_range;  // per method, display units
  for (const auto& r : run.rows) {
    if (r.trait != t) continue;
    if (!r.load_failed && r.seconds > 0.0)
      seconds.push_back({{"sample", text(r.sample_id)}, {"method", text(r.method)}, {"seconds", r.seconds},
                         {"status", r.ok ? "ok" : "failed"}});
    if (!r.ok || !r.estimate) continue;
    const double e = *r.estimate * u.per_si;
    json row = {{"sample", text(r.sample_id)}, {"method", text(r.method)}, {"group", text(r.group)},
                {"estimate", num(e)}, {"seconds", num(r.seconds)}};
    groups = groups || !r.group.empty();
    if (r.truth) {
      const double x = *r.truth * u.per_si;
      row["truth"] = num(x);
      row["difference"] = num(e - x);
      row["mean"] = num(0.5 * (e + x));
      if (std::isfinite(x) && std::isfinite(e)) {
        scored = true;
        lo = std::min({lo, x, e});
        hi = std::max({hi, x, e});
        auto [it, fresh] = truth_range.try_emplace(r.method, x, x);
        it->second = {std::min(it->second.first, x), std::max(it->second.second, x)};
      }
    } else {
      row["truth"] = nullptr;
      row["difference"] = nullptr;
      row["mean"] = nullptr;
    }
    data.push_back(std::move(row));
  }
  if (methods.empty()) {
    b += "<p>No method measured this trait on any sample (see Failures).</p>\n</section>\n";
    return;
  }
  const auto name = [&](std::string_view what) { return fmt::format("{}_{}", what, id); };
  page.datasets[name("rows")] = std::move(data);
  page.datasets[name("seconds")] = std::move(seconds);
  json agreement = json::array(), fit = json::array(), runtime = json::array();
  for (const auto* s : rows) {
    const auto& a = s->agreement;
    agreement.push_back({{"method", text(s->method)}, {"n", a.n}, {"bias", num(a.at("bias").value * u.per_si)},
                         {"loa_low", num(a.at("loa_low").value * u.per_si)},
                         {"loa_high", num(a.at("loa_high").value * u.per_si)}});
    runtime.push_back({{"method", text(s->method)}, {"median_seconds", num(s->median_seconds)}});
    // The summary's least-squares line, estimate = intercept + slope * truth,
    // over the method's range of truth; the intercept is in the trait's unit.
    const double slope = a.at("slope").value, intercept = a.at("intercept").value * u.per_si;
    const auto range = truth_range.find(s->method);
    if (std::isfinite(slope) && std::isfinite(intercept) && range != truth_range.end())
      for (double x : {range->second.first, range->second.second})
        fit.push_back({{"method", text(s->method)}, {"truth", x}, {"estimate", intercept + slope * x}});
  }
  page.datasets[name("agreement")] = std::move(agreement);
  page.datasets[name("fit")] = std::move(fit);
  page.datasets[name("runtime")] = std::move(runtime);

  const auto truth_title = fmt::format("truth ({})", unit);
  const auto estimate_title = fmt::format("estimate ({})", unit);
  const auto difference_title = fmt::format("estimate − truth ({})", unit);
  json row_tips = json::array({tip("sample", "sample", false), tip("method", "method", false)});
  if (groups) row_tips.push_back(tip("group", "group", false));
  row_tips.push_back(tip("truth", truth_title));
  row_tips.push_back(tip("estimate", estimate_title));
  row_tips.push_back(tip("difference", difference_title));
  const json only_scored = {{"filter", "isValid(datum.truth)"}};
  const auto height_per_method = static_cast<int>(std::max<std::size_t>(methods.size(), 3) * 24);

  b += "<div class=\"charts\">\n";
  if (scored) {
    const double pad = hi > lo ? 0.04 * (hi - lo) : std::max(std::abs(hi) * 0.05, 1.0);
    const json domain = {lo - pad, hi + pad};
    page.datasets[name("identity")] = json::array({{{"truth", lo - pad}, {"estimate", lo - pad}},
                                                   {{"truth", hi + pad}, {"estimate", hi + pad}}});
    // The legend picks: a click on a method shows it alone.
    const json pick = {{"name", "pick"}, {"select", {{"type", "point"}, {"fields", {"method"}}}}, {"bind", "legend"}};
    const json faded = {{"condition", {{"param", "pick"}, {"value", 0.85}}}, {"value", 0.08}};
    json x = quantitative("truth", truth_title), y = quantitative("estimate", estimate_title);
    // The same exact range on both axes, so that estimate = truth is the
    // diagonal of a square.
    x["scale"] = {{"domain", domain}, {"nice", false}};
    y["scale"] = {{"domain", domain}, {"nice", false}};
    json scatter = {
        {"title", {{"text", fmt::format("{}: estimate against truth", id)},
                   {"subtitle", "dashed: estimate = truth; lines: least-squares fit per method; click a legend entry"}}},
        {"width", 380},
        {"height", 380},
        {"encoding", {{"x", x}, {"y", y}}},
        {"layer",
         json::array({{{"data", {{"name", name("identity")}}},
                       {"mark", {{"type", "line"}, {"color", "#888"}, {"strokeDash", {5, 4}}, {"clip", true}}}},
                      {{"data", {{"name", name("fit")}}},
                       {"mark", {{"type", "line"}, {"strokeWidth", 1.5}, {"clip", true}}},
                       {"encoding", {{"color", colour(methods, true)}, {"opacity", faded}}}},
                      {{"data", {{"name", name("rows")}}},
                       {"transform", {only_scored}},
                       {"params", {pick}},
                       {"mark", {{"type", "point"}, {"filled", true}, {"size", 40}}},
                       {"encoding", {{"color", colour(methods, true)}, {"opacity", faded}, {"tooltip", row_tips}}}}})}};
    page.chart(std::move(scatter), "scatter", name("scatter"));

    if (groups) {
      json xg = {{"field", "group"}, {"type", "nominal"}, {"title", "group"}, {"axis", {{"labelAngle", 0}}}};
      json group_chart = {
          {"title", {{"text", fmt::format("{}: signed error by group", id)},
                     {"subtitle", "points: samples; bars: mean per method and group"}}},
          {"data", {{"name", name("rows")}}},
          {"transform", {only_scored}},
          {"width", std::clamp<int>(static_cast<int>(methods.size()) * 48, 300, 900)},
          {"height", 380},
          {"encoding", {{"x", xg}, {"xOffset", {{"field", "method"}, {"type", "nominal"}, {"sort", methods}}},
                        {"color", colour(methods, true)}}},
          {"layer",
           json::array({{{"mark", {{"type", "rule"}, {"color", "#999"}}}, {"encoding", {{"y", {{"datum", 0}}}}}},
                        {{"mark", {{"type", "point"}, {"filled", true}, {"size", 22}, {"opacity", 0.55}}},
                         {"encoding", {{"y", quantitative("difference", difference_title)}, {"tooltip", row_tips}}}},
                        {{"mark", {{"type", "tick"}, {"thickness", 2.5}, {"size", 12}}},
                         {"encoding", {{"y", [&] {
                                          json m = quantitative("difference", difference_title);
                                          m["aggregate"] = "mean";
                                          return m;
                                        }()},
                                       {"tooltip", json::array({tip("method", "method", false),
                                                                tip("group", "group", false), [&] {
                                                                  json m = tip("difference", fmt::format("mean error ({})", unit));
                                                                  m["aggregate"] = "mean";
                                                                  return m;
                                                                }()})}}}}})}};
      page.chart(std::move(group_chart), "groups", name("groups"));
    }

    // Bland–Altman, one panel per method: shared x, own y (one method's bias
    // would otherwise flatten every other panel); rules from the summary.
    const auto rule = [&](std::string_view field, std::string_view title, bool dashed) {
      json mark = {{"type", "rule"}, {"color", "#333"}};
      if (dashed) mark["strokeDash"] = {4, 3};
      json yy = quantitative(field, difference_title);
      yy["aggregate"] = "mean";
      json t = tip(field, fmt::format("{} ({})", title, unit));
      t["aggregate"] = "mean";
      return json{{"transform", {{{"filter", fmt::format("isValid(datum.{})", field)}}}},
                  {"mark", mark},
                  {"encoding", {{"y", yy}, {"tooltip", json::array({tip("method", "method", false), t})}}}};
    };
    json ba_points = {{"mark", {{"type", "point"}, {"filled", true}, {"size", 30}}},
                      {"encoding",
                       {{"x", quantitative("mean", fmt::format("mean of estimate and truth ({})", unit))},
                        {"y", quantitative("difference", difference_title)},
                        {"color", colour(methods, false)},
                        {"tooltip", row_tips}}}};
    const json lookup = {{"lookup", "method"},
                         {"from", {{"data", {{"name", name("agreement")}}},
                                   {"key", "method"},
                                   {"fields", {"bias", "loa_low", "loa_high"}}}}};
    json ba = {{"title", {{"text", fmt::format("{}: Bland–Altman", id)},
                          {"subtitle", "solid: bias (mean difference); dashed: 95 % limits of agreement; "
                                       "y scales differ per panel"}}},
               {"data", {{"name", name("rows")}}},
               {"transform", {only_scored, lookup}},
               {"facet", {{"field", "method"}, {"type", "nominal"}, {"sort", methods}, {"title", nullptr},
                          {"header", {{"labelFontSize", 12}, {"labelFontWeight", "bold"}}}}},
               {"columns", std::min<std::size_t>(methods.size(), 4)},
               {"spec", {{"width", 250},
                         {"height", 170},
                         {"layer", json::array({ba_points, rule("bias", "bias", false),
                                                rule("loa_low", "lower limit", true),
                                                rule("loa_high", "upper limit", true)})}}},
               {"resolve", {{"scale", {{"y", "independent"}}}}}};
    page.chart(std::move(ba), "bland-altman", name("bland_altman"));
  } else {
    // No truth: the estimates themselves, one row per method.
    json strip = {{"title", {{"text", fmt::format("{}: estimates (no truth to score against)", id)}}},
                  {"data", {{"name", name("rows")}}},
                  {"width", 460},
                  {"height", height_per_method},
                  {"mark", {{"type", "point"}, {"filled", true}, {"size", 35}, {"opacity", 0.7}}},
                  {"encoding",
                   {{"x", quantitative("estimate", estimate_title)},
                    {"y", {{"field", "method"}, {"type", "nominal"}, {"sort", methods}, {"title", nullptr}}},
                    {"color", colour(methods, false)},
                    {"tooltip", json::array({tip("sample", "sample", false), tip("method", "method", false),
                                             tip("estimate", estimate_title)})}}}};
    page.chart(std::move(strip), "estimates", name("estimates"));
  }

  // Time per sample: every sample's call (log scale: methods differ by
  // orders of magnitude) and the summary's median as a tick.
  const json log_seconds = {{"type", "log"}};
  const json seconds_axis = {{"format", "~g"}, {"tickCount", 6}};
  json sx = quantitative("seconds", "seconds per sample (log scale)");
  sx["scale"] = log_seconds;
  sx["axis"] = seconds_axis;
  json mx = quantitative("median_seconds", "seconds per sample (log scale)");
  mx["scale"] = log_seconds;
  mx["axis"] = seconds_axis;
  json runtime_chart = {
      {"title", {{"text", fmt::format("{}: time per sample", id)}, {"subtitle", "points: samples; bar: median"}}},
      {"width", 400},
      {"height", height_per_method},
      {"encoding", {{"y", {{"field", "method"}, {"type", "nominal"}, {"sort", methods}, {"title", nullptr}}}}},
      {"layer",
       json::array({{{"data", {{"name", name("seconds")}}},
                     {"transform", {{{"filter", {{"field", "method"}, {"oneOf", methods}}}}}},
                     {"mark", {{"type", "point"}, {"filled", true}, {"size", 22}, {"opacity", 0.45}}},
                     {"encoding",
                      {{"x", sx},
                       {"color", colour(methods, false)},
                       {"tooltip", json::array({tip("sample", "sample", false), tip("method", "method", false),
                                                tip("seconds", "seconds"), tip("status", "status", false)})}}}},
                    {{"data", {{"name", name("runtime")}}},
                     {"transform", {{{"filter", {{"field", "method"}, {"oneOf", methods}}}},
                                    {{"filter", "datum.median_seconds > 0"}}}},
                     {"mark", {{"type", "tick"}, {"color", "#222"}, {"thickness", 2.5}, {"size", 16}}},
                     {"encoding", {{"x", mx},
                                   {"tooltip", json::array({tip("method", "method", false),
                                                            tip("median_seconds", "median seconds")})}}}}})}};
  page.chart(std::move(runtime_chart), "runtime", name("runtime"));

  // Sweeps of this trait: signed error and MAPE against the swept value.
  int sweep_index = 0;
  for (const auto& sweep : ctx.sweeps) {
    if (sweep.trait != t) continue;
    const auto data_name = fmt::format("sweep_{}_{}", id, ++sweep_index);
    json points = json::array();
    std::vector<std::string> sweep_methods;
    for (const auto& p : sweep.points) {
      points.push_back({{"method", text(p.method)}, {"x", num(p.x)}, {"signed_error", num(p.signed_error * u.per_si)},
                        {"mape", num(p.mape)}});
      if (std::find(sweep_methods.begin(), sweep_methods.end(), valid_utf8(p.method)) == sweep_methods.end())
        sweep_methods.push_back(valid_utf8(p.method));
    }
    page.datasets[data_name] = std::move(points);
    const auto x_title = valid_utf8(sweep.x_title.empty() ? "swept value" : sweep.x_title);
    for (const bool signed_error : {true, false}) {
      json sxx = quantitative("x", x_title);
      if (sweep.log_x) sxx["scale"] = {{"type", "log"}};
      const auto field = signed_error ? "signed_error" : "mape";
      const auto y_title = signed_error ? difference_title : std::string("MAPE (%)");
      json layers = json::array();
      if (signed_error) layers.push_back({{"mark", {{"type", "rule"}, {"color", "#999"}}}, {"encoding", {{"y", {{"datum", 0}}}}}});
      layers.push_back({{"transform", {{{"filter", fmt::format("isValid(datum.{})", field)}}}},
                        {"mark", {{"type", "line"}, {"point", true}}},
                        {"encoding",
                         {{"x", sxx},
                          {"y", quantitative(field, y_title)},
                          {"color", colour(sweep_methods, true)},
                          {"tooltip", json::array({tip("method", "method", false), tip("x", x_title),
                                                   tip(field, y_title)})}}}});
      json spec = {{"title", {{"text", fmt::format("{}: {} against {}", id, signed_error ? "signed error" : "MAPE",
                                                   valid_utf8(sweep.name))}}},
                   {"data", {{"name", data_name}}},
                   {"width", 340},
                   {"height", 260},
                   {"layer", layers}};
      page.chart(std::move(spec), signed_error ? "sweep-signed-error" : "sweep-mape",
                 fmt::format("{}_{}", data_name, field));
    }
  }
  b += "</div>\n</section>\n";
}

void scaling_section(Page& page, const ReportHtmlContext& ctx) {
  if (ctx.timings.empty()) return;
  json points = json::array();
  std::vector<std::string> methods;
  for (const auto& t : ctx.timings) {
    if (t.points == 0 || !(t.seconds > 0.0)) continue;  // a log axis has no place for them
    points.push_back({{"method", text(t.method)}, {"points", t.points}, {"seconds", t.seconds}});
    if (std::find(methods.begin(), methods.end(), valid_utf8(t.method)) == methods.end())
      methods.push_back(valid_utf8(t.method));
  }
  if (methods.empty()) return;
  page.datasets["timings"] = std::move(points);
  page.body += "<section id=\"scaling\">\n<h2>Runtime scaling (benchmarks)</h2>\n<div class=\"charts\">\n";
  json x = quantitative("points", "points in the input (log scale)");
  x["scale"] = {{"type", "log"}};
  x["axis"] = {{"format", "~s"}};  // 10k, 100k, 1M
  json y = quantitative("seconds", "seconds per call (log scale)");
  y["scale"] = {{"type", "log"}};
  y["axis"] = {{"format", "~g"}, {"tickCount", 6}};
  json spec = {{"title", {{"text", "Time per call against input size"}}},
               {"data", {{"name", "timings"}}},
               {"width", 520},
               {"height", 340},
               {"mark", {{"type", "line"}, {"point", true}}},
               {"encoding", {{"x", x}, {"y", y}, {"color", colour(methods, true)},
                             {"tooltip", json::array({tip("method", "method", false), tip("points", "points"),
                                                      tip("seconds", "seconds")})}}}};
  page.chart(std::move(spec), "scaling", "runtime_scaling");
  page.body += "</div>\n</section>\n";
}

// Hands every specification to vegaEmbed with its datasets, then records the
// outcome on <body>; loads the Content-Security-Policy refuses are counted
// as they happen.
constexpr std::string_view render_script = R"js((() => {
  "use strict";
  const body = document.body;
  const blocked = [];
  document.addEventListener("securitypolicyviolation", (e) => {
    blocked.push(e.blockedURI || e.violatedDirective);
    body.dataset.blockedLoads = String(blocked.length);
  });
  const page = JSON.parse(document.getElementById("traitbench-data").textContent);
  const used = (spec, names) => {
    if (Array.isArray(spec)) spec.forEach((s) => used(s, names));
    else if (spec && typeof spec === "object") {
      if (spec.data && typeof spec.data.name === "string") names.add(spec.data.name);
      Object.values(spec).forEach((s) => used(s, names));
    }
    return names;
  };
  let rendered = 0;
  let failed = 0;
  const jobs = page.charts.map((chart) => {
    const el = document.getElementById(chart.id);
    const spec = chart.spec;
    spec.datasets = {};
    for (const name of used(spec, new Set())) spec.datasets[name] = page.datasets[name] || [];
    return vegaEmbed(el, spec, {
      mode: "vega-lite", renderer: "svg", ast: true, downloadFileName: chart.file,
      actions: {export: true, source: false, compiled: false, editor: false},
    }).then(() => { rendered += 1; }, (err) => {
      failed += 1;
      el.classList.add("chart-failed");
      el.textContent = "This chart could not be drawn: " + err;
    });
  });
  Promise.all(jobs).then(() => {
    body.dataset.chartsRendered = String(rendered);
    body.dataset.chartsFailed = String(failed);
    body.dataset.blockedLoads = String(blocked.length);
  });
})();
)js";

constexpr std::string_view style = R"css(
body { font: 14px/1.45 system-ui, -apple-system, "Segoe UI", sans-serif; color: #222; margin: 0 auto;
       max-width: 1480px; padding: 16px 24px 48px; }
h1 { font-size: 22px; margin: 8px 0 12px; }
h2 { font-size: 18px; margin: 32px 0 6px; border-bottom: 1px solid #ddd; padding-bottom: 4px; }
code { font: 12.5px ui-monospace, "DejaVu Sans Mono", monospace; }
dl.facts { display: grid; grid-template-columns: max-content 1fr; gap: 2px 16px; margin: 0; }
dl.facts dt { color: #555; }
dl.facts dd { margin: 0; overflow-wrap: anywhere; }
nav { margin: 12px 0; }
nav a { margin-right: 14px; }
table { border-collapse: collapse; font-size: 12.5px; }
th, td { padding: 3px 6px; border-bottom: 1px solid #eee; text-align: left; vertical-align: top; }
th { background: #f6f6f6; font-weight: 600; }
td.n, th.n { text-align: right; }
table.summary td { white-space: nowrap; }
table.summary td.loa { white-space: normal; min-width: 5em; }
td.reason { max-width: 640px; overflow-wrap: anywhere; }
.ci { display: block; color: #777; font-size: 11px; }
.table-wrap { overflow-x: auto; }
.definition, .note { color: #555; margin: 4px 0 10px; }
.note { font-size: 12.5px; }
.charts { display: flex; flex-wrap: wrap; gap: 24px 28px; align-items: flex-start; margin-top: 14px; }
.chart-failed { color: #b00; border: 1px solid #b00; padding: 8px; }
footer { margin-top: 40px; color: #666; font-size: 12px; }
)css";

}  // namespace

std::string report_html(const RunResult& run, const std::vector<SummaryRow>& summary, const ReportHtmlContext& ctx) {
  Page page;
  header(page, run, ctx);

  std::set<Trait> traits;
  for (const auto& r : run.rows) traits.insert(r.trait);
  for (const auto& s : summary) traits.insert(s.trait);
  if (!traits.empty()) {
    page.body += "<nav>Traits:";
    for (Trait t : traits) page.body += fmt::format(" <a href=\"#trait-{0}\">{0}</a>", trait_id(t));
    if (!ctx.timings.empty()) page.body += " <a href=\"#scaling\">runtime scaling</a>";
    page.body += "</nav>\n";
  }
  failures(page, run, summary, ctx);
  for (Trait t : traits) trait_section(page, t, run, summary, ctx);
  scaling_section(page, ctx);

  json data = {{"run", {{"title", text(ctx.title)},
                        {"dataset", text(run.dataset)},
                        {"samples", run.samples},
                        {"methods", json::array()},
                        {"seed", ctx.seed.value_or(run.seed)},
                        {"shard", fmt::format("{}/{}", run.shard.index, run.shard.count)},
                        {"wall_seconds", num(run.wall_seconds)},
                        {"command", text(ctx.command_line)}}},
               {"vendored", {{"vega", vendored::vega_version()},
                             {"vega-lite", vendored::vega_lite_version()},
                             {"vega-embed", vendored::vega_embed_version()}}},
               {"datasets", std::move(page.datasets)},
               {"charts", std::move(page.charts)}};
  for (const auto& m : run.methods) data["run"]["methods"].push_back(text(m));
  const auto charts = data["charts"].size();

  std::string out;
  out.reserve(vendored::vega_js().size() + vendored::vega_lite_js().size() + vendored::vega_embed_js().size() +
              page.body.size() + (1 << 20));
  out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  // Nothing may be fetched: inline scripts and styles, images only as data
  // (the charts' PNG export), no connections, no fonts, no frames. Vega
  // compiles no code at run time either (ast: true, vega-interpreter), so
  // no 'unsafe-eval'.
  out += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'; "
         "style-src 'unsafe-inline'; img-src data: blob:; base-uri 'none'; form-action 'none'\">\n";
  out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  out += fmt::format("<meta name=\"generator\" content=\"traitbench; Vega {} / Vega-Lite {} / vega-embed {}\">\n",
                     vendored::vega_version(), vendored::vega_lite_version(), vendored::vega_embed_version());
  out += fmt::format("<title>{}</title>\n<style>{}</style>\n</head>\n", html(ctx.title), style);
  out += fmt::format("<body data-charts=\"{}\">\n", charts);
  out += page.body;
  out += fmt::format(
      "<footer>Charts drawn with Vega {}, Vega-Lite {} and vega-embed {} (BSD-3-Clause, University of Washington "
      "Interactive Data Lab; bundled libraries: see third_party/vega/THIRD_PARTY_NOTICES in traitbench), inlined in "
      "this page. Hover a point for its sample; each chart's menu exports it as SVG or PNG.</footer>\n",
      vendored::vega_version(), vendored::vega_lite_version(), vendored::vega_embed_version());
  for (const auto js : {vendored::vega_js(), vendored::vega_lite_js(), vendored::vega_embed_js()}) {
    out += "<script>";
    out += js;
    out += "</script>\n";
  }
  out += "<script type=\"application/json\" id=\"traitbench-data\">";
  out += script_json(data);
  out += "</script>\n<script>";
  out += render_script;
  out += "</script>\n</body>\n</html>\n";
  return out;
}

}  // namespace tb
