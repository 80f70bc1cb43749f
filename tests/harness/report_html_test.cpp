// report.html: the data block holds the run in display units, users' strings
// cannot break out of the page, every chart has its container; and, when
// Chromium is installed, a real browser draws every chart of a small run
// offline, with nothing loaded from outside (ReportHtmlBrowser).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "datasets/manifest.hpp"
#include "harness/outputs.hpp"
#include "harness/report_html.hpp"
#include "harness/run.hpp"
#include "harness/summary.hpp"
#include "methods/method.hpp"
#include "support/temp_dir.hpp"
#include "synthetic/analytic_leaf.hpp"
#include "third_party/vega/vega_embedded.hpp"

namespace fs = std::filesystem;
using namespace tb;
using nlohmann::json;

namespace {

ResultRow row(std::string sample, std::string method, Trait trait, std::optional<double> truth,
              std::optional<double> estimate, std::string group = "", double seconds = 0.01) {
  ResultRow r;
  r.sample_id = std::move(sample);
  r.method = std::move(method);
  r.trait = trait;
  r.truth = truth;
  r.estimate = estimate;
  r.ok = estimate.has_value();
  r.seconds = seconds;
  r.group = std::move(group);
  return r;
}

ResultRow failed(std::string sample, std::string method, Trait trait, std::string error) {
  auto r = row(std::move(sample), std::move(method), trait, 0.1, std::nullopt);
  r.error = std::move(error);
  return r;
}

// Two methods, lengths of 0.1-0.13 m and areas of 10-13 cm², two groups; a
// method that declines two samples with messages that differ in a number.
RunResult small_run() {
  RunResult run;
  run.dataset = "tiny";
  run.methods = {"lw.a", "lw.b", "lw.fails"};
  run.samples = 4;
  run.seed = 7;
  for (int i = 0; i < 4; ++i) {
    const auto id = fmt::format("s{}", i);
    const auto group = i % 2 ? "bent" : "flat";
    const double length = 0.1 + 0.01 * i, area = 0.001 + 0.0001 * i;
    run.rows.push_back(row(id, "lw.a", Trait::LeafLength, length, length + 0.002 * (i + 1), group, 0.02));
    run.rows.push_back(row(id, "lw.a", Trait::LeafArea, area, area * 0.9, group, 0.02));
    run.rows.push_back(row(id, "lw.b", Trait::LeafLength, length, length - 0.001, group, 0.5));
  }
  run.rows.push_back(failed("s0", "lw.fails", Trait::LeafLength, "lw.fails: need 3 points, got 2"));
  run.rows.push_back(failed("s1", "lw.fails", Trait::LeafLength, "lw.fails: need 3 points, got 1"));
  return run;
}

std::vector<SummaryRow> summary_of(const RunResult& run) {
  BootstrapOptions b;
  b.resamples = 50;
  return summarize(run, b);
}

// The page's one JSON block, parsed.
json data_block(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"traitbench-data\">";
  const auto begin = page.find(open);
  EXPECT_NE(begin, std::string::npos);
  const auto end = page.find("</script>", begin);
  return json::parse(page.substr(begin + open.size(), end - begin - open.size()));
}

const json& find_by(const json& rows, std::string_view sample, std::string_view method) {
  for (const auto& r : rows)
    if (r.at("sample") == sample && r.at("method") == method) return r;
  static const json none;
  ADD_FAILURE() << "no row for " << sample << " / " << method;
  return none;
}

// The page without the vendored libraries' text: what this project wrote.
std::string own_part(std::string page) {
  for (const auto js : {vendored::vega_js(), vendored::vega_lite_js(), vendored::vega_embed_js()}) {
    const auto at = page.find(js);
    if (at != std::string::npos) page.erase(at, js.size());
  }
  return page;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

const json* find_chart(const json& charts, std::string_view kind, const std::string& page) {
  for (const auto& c : charts)
    if (page.find(fmt::format("id=\"{}\" data-kind=\"{}\"", c.at("id").get<std::string>(), kind)) != std::string::npos)
      return &c;
  return nullptr;
}

}  // namespace

TEST(ReportHtml, DataHoldTheRunInDisplayUnits) {
  const auto run = small_run();
  const auto summary = summary_of(run);
  const auto page = report_html(run, summary, {.title = "t"});
  const auto data = data_block(page);
  const auto& ds = data.at("datasets");

  // Lengths in mm, areas in cm², as display_unit says.
  ASSERT_EQ(display_unit(Trait::LeafLength).per_si, 1000.0);
  ASSERT_EQ(display_unit(Trait::LeafArea).per_si, 1e4);
  const auto& r = find_by(ds.at("rows_leaf_length"), "s2", "lw.a");
  EXPECT_DOUBLE_EQ(r.at("truth").get<double>(), 120.0);
  EXPECT_DOUBLE_EQ(r.at("estimate").get<double>(), 126.0);
  EXPECT_NEAR(r.at("difference").get<double>(), 6.0, 1e-9);
  EXPECT_NEAR(r.at("mean").get<double>(), 123.0, 1e-9);
  EXPECT_EQ(r.at("group"), "flat");
  const auto& a = find_by(ds.at("rows_leaf_area"), "s1", "lw.a");
  EXPECT_DOUBLE_EQ(a.at("truth").get<double>(), 11.0);
  EXPECT_DOUBLE_EQ(a.at("estimate").get<double>(), 9.9);
  EXPECT_EQ(ds.at("rows_leaf_length").size(), 8u);  // the failed rows are not points

  // Bias and limits from the summary, scaled; the fit is the summary's line.
  const SummaryRow* s = nullptr;
  for (const auto& x : summary)
    if (x.method == "lw.a" && x.trait == Trait::LeafLength) s = &x;
  ASSERT_NE(s, nullptr);
  const auto& agreement = ds.at("agreement_leaf_length");
  ASSERT_EQ(agreement.at(0).at("method"), "lw.a");
  EXPECT_DOUBLE_EQ(agreement.at(0).at("bias").get<double>(), s->agreement.at("bias").value * 1000.0);
  EXPECT_DOUBLE_EQ(agreement.at(0).at("loa_high").get<double>(), s->agreement.at("loa_high").value * 1000.0);
  const auto& fit = ds.at("fit_leaf_length");
  ASSERT_GE(fit.size(), 2u);
  EXPECT_EQ(fit.at(0).at("method"), "lw.a");
  EXPECT_DOUBLE_EQ(fit.at(0).at("truth").get<double>(), 100.0);
  EXPECT_NEAR(fit.at(0).at("estimate").get<double>(),
              s->agreement.at("intercept").value * 1000.0 + s->agreement.at("slope").value * 100.0, 1e-9);
  EXPECT_DOUBLE_EQ(fit.at(1).at("truth").get<double>(), 130.0);
  EXPECT_DOUBLE_EQ(ds.at("runtime_leaf_length").at(1).at("median_seconds").get<double>(), 0.5);

  // Axis titles carry the unit; the summary table shows mm.
  EXPECT_NE(page.find("estimate − truth (mm)"), std::string::npos);
  EXPECT_NE(page.find("truth (cm²)"), std::string::npos);
  EXPECT_NE(page.find("<h2>leaf_length (mm)</h2>"), std::string::npos);
  EXPECT_EQ(data.at("run").at("seed"), 7);
  EXPECT_EQ(data.at("vendored").at("vega-lite"), "6.5.0");
}

TEST(ReportHtml, UsersStringsAreEscaped) {
  auto run = small_run();
  const std::string evil = "<img src=x onerror=alert(1)></script><script>alert(2)</script>&amp;";
  for (auto& r : run.rows) {
    if (r.sample_id == "s0") r.sample_id = evil;
    if (r.group == "bent") r.group = "\"bent\" </SCRIPT>";
    if (!r.ok) r.error = "lw.fails: <b>bold</b> & more";
  }
  run.rows[1].sample_id = "bad\xff\xfe utf-8";
  run.dataset = "/data/<x>";
  const auto page =
      own_part(report_html(run, summary_of(run), {.title = "<Title> & 'quotes'", .command_line = "run --out '<o>'"}));

  // The page's own script elements are the only ones: three libraries, the
  // data and the renderer.
  std::string lower = page;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  EXPECT_EQ(count(lower, "<script"), 5u);
  EXPECT_EQ(count(lower, "</script"), 5u);
  EXPECT_EQ(page.find("<img"), std::string::npos);
  EXPECT_EQ(page.find("<b>bold"), std::string::npos);
  EXPECT_NE(page.find("<title>&lt;Title&gt; &amp; &#39;quotes&#39;</title>"), std::string::npos);
  EXPECT_NE(page.find("<code>/data/&lt;x&gt;</code>"), std::string::npos);
  EXPECT_NE(page.find("lw.fails: &lt;b&gt;bold&lt;/b&gt; &amp; more"), std::string::npos);
  EXPECT_NE(page.find("&lt;img src=x onerror=alert(1)&gt;&lt;/script&gt;"), std::string::npos);

  // The JSON block reads back as the very strings; invalid UTF-8 as U+FFFD.
  const auto data = data_block(page);
  const auto& rows = data.at("datasets").at("rows_leaf_length");
  EXPECT_EQ(find_by(rows, evil, "lw.a").at("group"), "flat");
  EXPECT_EQ(find_by(rows, "s1", "lw.b").at("group"), "\"bent\" </SCRIPT>");
  EXPECT_EQ(find_by(data.at("datasets").at("rows_leaf_area"), "bad\xEF\xBF\xBD\xEF\xBF\xBD utf-8", "lw.a").at("method"),
            "lw.a");
  EXPECT_EQ(data.at("run").at("dataset"), "/data/<x>");
}

TEST(ReportHtml, OneContainerPerChartAndNothingFromOutside) {
  auto run = small_run();
  // A trait nobody has truth for: its estimates only.
  for (int i = 0; i < 3; ++i)
    run.rows.push_back(row(fmt::format("s{}", i), "lw.b", Trait::LeafWidth, std::nullopt, 0.03 + 0.001 * i));
  ReportHtmlContext ctx;
  SweepSeries sweep;
  sweep.name = "voxel size";
  sweep.x_title = "voxel edge (mm)";
  sweep.trait = Trait::LeafLength;
  for (double x : {1.0, 2.0, 4.0}) {
    sweep.points.push_back({"lw.a", x, 0.001 * x, 2.0 * x});
    sweep.points.push_back({"lw.b", x, -0.0005 * x, 1.0 * x});
  }
  ctx.sweeps.push_back(sweep);
  ctx.timings = {{"lw.a", 1000, 0.001}, {"lw.a", 10000, 0.012}, {"lw.b", 1000, 0.01}, {"lw.b", 10000, 0.2}};
  const auto page = report_html(run, summary_of(run), ctx);
  const auto data = data_block(page);
  const auto& charts = data.at("charts");

  // length: scatter, groups, Bland–Altman, runtime, two sweep charts;
  // area: scatter, groups, Bland–Altman, runtime; width: estimates, runtime;
  // and the scaling chart.
  EXPECT_EQ(charts.size(), 13u);
  EXPECT_EQ(count(page, "<div class=\"chart\" id=\"chart-"), charts.size());
  EXPECT_NE(page.find(fmt::format("<body data-charts=\"{}\">", charts.size())), std::string::npos);
  for (const auto* kind : {"scatter", "groups", "bland-altman", "runtime", "sweep-signed-error", "sweep-mape",
                           "estimates", "scaling"})
    EXPECT_NE(find_chart(charts, kind, page), nullptr) << kind;
  const auto& sweep_rows = data.at("datasets").at("sweep_leaf_length_1");
  EXPECT_DOUBLE_EQ(sweep_rows.at(2).at("signed_error").get<double>(), 2.0);  // 0.002 m at x = 2, in mm
  EXPECT_DOUBLE_EQ(sweep_rows.at(2).at("mape").get<double>(), 4.0);

  // Whole method ids in legends and axes (Vega-Lite cuts at 160 px).
  for (const auto& c : charts) {
    EXPECT_EQ(c.at("spec").at("config").at("legend").at("labelLimit"), 0);
    EXPECT_EQ(c.at("spec").at("config").at("axis").at("labelLimit"), 0);
  }

  // No address outside the page: no src/href to a network location, no
  // CSS url(), and a policy that refuses any load.
  EXPECT_FALSE(std::regex_search(page, std::regex(R"((src|href)\s*=\s*["']?\s*(https?:|//))", std::regex::icase)));
  EXPECT_FALSE(std::regex_search(page, std::regex(R"(url\(\s*["']?\s*(https?:|//))", std::regex::icase)));
  EXPECT_NE(page.find("content=\"default-src 'none';"), std::string::npos);
}

TEST(ReportHtml, FailuresAreGroupedByMethodAndReason) {
  const auto run = small_run();
  const auto page = report_html(run, summary_of(run));
  // Two samples, one reason with the number masked; near the top.
  EXPECT_NE(page.find("<p>2 of 14 result rows failed.</p>"), std::string::npos);
  EXPECT_NE(page.find("<td><code>lw.fails</code></td><td class=\"reason\">lw.fails: need # points, got #  "
                      "(# differs by sample)</td><td class=\"n\">2</td>"),
            std::string::npos);
  EXPECT_LT(page.find("id=\"failures\""), page.find("id=\"trait-leaf_length\""));
}

TEST(ReportHtml, WrittenBesideTheOtherOutputs) {
  const tb::test::TempDir dir;
  const auto run = small_run();
  ReportContext ctx;
  ctx.bootstrap.resamples = 20;
  (void)write_run_outputs(dir.path(), run, ctx);
  const auto page = tb::test::read_file(dir.path() / "report.html");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("(20 resamples of the samples)"), std::string::npos);
}

// ---------------------------------------------------------------------------
// In a real browser. Chromium headless, offline: no proxy that answers, no
// name that resolves, no background traffic; the net log says what was
// requested. TRAITBENCH_SCREENSHOTS=DIR keeps the report and screenshots.

namespace {

std::string shell_quoted(const fs::path& p) {
  std::string out = "'";
  for (char c : p.string()) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

const char* chromium = "/usr/bin/chromium";

void write_text(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

// Runs Chromium on `page` with `extra` arguments, stdout to `out`.
int run_chromium(const fs::path& profile, const fs::path& page, const std::string& extra, const fs::path& out) {
  const auto command = fmt::format(
      "timeout 180 {} --headless --no-sandbox --disable-gpu --disable-background-networking "
      "--disable-component-update --no-first-run --user-data-dir={} --proxy-server=127.0.0.1:9 "
      "--host-resolver-rules='MAP * ~NOTFOUND' --virtual-time-budget=60000 {} {} > {} 2> {}",
      chromium, shell_quoted(profile), extra, shell_quoted("file://" + page.string()), shell_quoted(out), shell_quoted(out.string() + ".log"));
  return std::system(command.c_str());
}

std::string attribute(const std::string& tag, const std::string& name) {
  std::smatch m;
  if (std::regex_search(tag, m, std::regex(name + "=\"([^\"]*)\""))) return m[1];
  return "(absent)";
}

// The requests the page made: Chromium logs its own (update checks,
// accounts) with initiator "not an origin"; the page's carry its origin
// ("null" for a file).
std::vector<std::string> page_requests(const fs::path& net_log) {
  const auto log = json::parse(tb::test::read_file(net_log));
  std::map<int, std::string> names;
  for (const auto& [name, id] : log.at("constants").at("logEventTypes").items()) names[id.get<int>()] = name;
  std::vector<std::string> out;
  for (const auto& e : log.at("events")) {
    if (!e.contains("params") || names[e.at("type").get<int>()] != "URL_REQUEST_START_JOB") continue;
    const auto& p = e.at("params");
    if (!p.contains("url")) continue;
    const auto initiator = p.value("initiator", std::string("(none)"));
    if (initiator != "not an origin") out.push_back(p.at("url").get<std::string>() + " from " + initiator);
  }
  return out;
}

}  // namespace

TEST(ReportHtmlBrowser, EveryChartRendersOfflineWithNothingLoaded) {
  if (!fs::exists(chromium)) GTEST_SKIP() << chromium << " is not installed (apt-get install chromium)";
  const tb::test::TempDir tmp;
  const char* keep = std::getenv("TRAITBENCH_SCREENSHOTS");
  const fs::path out = keep ? fs::path(keep) : tmp.path();
  fs::create_directories(out);

  // A small real run: eight built-in leaves (flat and bent), methods with
  // a long id, one that fails on leaves (no stem axis); one sample id that
  // would be markup; a sweep and benchmark timings: every kind of chart.
  auto leaves = builtin_leaf_set(1, 8);
  leaves[3].id = "leaf_03 <b>x</b></script>";
  std::vector<const Method*> methods;
  for (const auto* id : {"lw.pca_box", "lw.geodesic_dijkstra_smoothed", "area.boundary_polygon", "angle.pca_normal",
                         "angle.ransac_plane"})
    methods.push_back(&builtin_methods().get(id));
  auto run = run_methods(dataset_from_samples("builtin-analytic-leaves", std::move(leaves)), methods, {});
  // One trait without truth: its estimates-only chart.
  for (auto& r : run.rows)
    if (r.trait == Trait::LeafInclination) r.truth.reset();
  BootstrapOptions b;
  b.resamples = 200;
  const auto summary = summarize(run, b);
  ReportHtmlContext ctx{.title = "report_html_test: eight built-in leaves", .command_line = "tb_tests", .seed = 1,
                        .bootstrap_resamples = 200};
  SweepSeries sweep{.name = "noise", .x_title = "noise σ (mm)", .trait = Trait::LeafLength};
  for (double x : {0.0, 0.5, 1.0, 2.0}) {
    sweep.points.push_back({"lw.pca_box", x, -0.002 + 0.001 * x, 1.5 + x});
    sweep.points.push_back({"lw.geodesic_dijkstra_smoothed", x, 0.0002 + 0.002 * x, 0.6 + 1.8 * x});
  }
  ctx.sweeps.push_back(sweep);
  for (std::size_t n : {10000u, 100000u, 1000000u}) {
    ctx.timings.push_back({"lw.pca_box", n, 2e-8 * n});
    ctx.timings.push_back({"lw.geodesic_dijkstra_smoothed", n, 4e-7 * n * std::log10(n)});
  }
  const auto page = report_html(run, summary, ctx);
  const auto file = out / "report.html";
  write_text(file, page);
  const auto charts = count(page, "<div class=\"chart\" id=\"chart-");
  ASSERT_GE(charts, 12u);

  // Nothing in the file points outside it.
  EXPECT_FALSE(std::regex_search(page, std::regex(R"((src|href)\s*=\s*["']?\s*(https?:|//))", std::regex::icase)));

  ASSERT_EQ(run_chromium(tmp.folder("profile-dom"), file,
                         fmt::format("--log-net-log={} --dump-dom", shell_quoted(tmp.path() / "net.json")),
                         tmp.path() / "dom.html"),
            0)
      << tb::test::read_file(tmp.path() / "dom.html.log");
  const auto dom = tb::test::read_file(tmp.path() / "dom.html");
  std::smatch body;
  ASSERT_TRUE(std::regex_search(dom, body, std::regex("<body[^>]*>"))) << dom.substr(0, 2000);
  const std::string tag = body[0];
  EXPECT_EQ(attribute(tag, "data-charts"), std::to_string(charts));
  EXPECT_EQ(attribute(tag, "data-charts-rendered"), std::to_string(charts)) << tag;
  EXPECT_EQ(attribute(tag, "data-charts-failed"), "0");
  EXPECT_EQ(attribute(tag, "data-blocked-loads"), "0");
  EXPECT_FALSE(std::regex_search(dom, std::regex("class=\"[^\"]*chart-failed")));
  // Each container holds its drawing; legends show the whole id.
  for (std::size_t i = 1; i <= charts; ++i) {
    const auto at = dom.find(fmt::format("id=\"chart-{}\"", i));
    ASSERT_NE(at, std::string::npos) << i;
    const auto next = std::min(dom.find(fmt::format("id=\"chart-{}\"", i + 1)), dom.size());
    EXPECT_LT(dom.find("<svg", at), next) << "chart-" << i << " holds no drawing";
  }
  EXPECT_NE(dom.find(">lw.geodesic_dijkstra_smoothed</text>"), std::string::npos);
  // The sample id stayed text.
  EXPECT_EQ(dom.find("<b>x</b>"), std::string::npos);
  const auto requests = page_requests(tmp.path() / "net.json");
  EXPECT_TRUE(requests.empty()) << fmt::format("{}", fmt::join(requests, "\n"));

  // A screenshot of the top; with TRAITBENCH_SCREENSHOTS, also one of each
  // of some sections alone (headless Chromium's screenshot does not follow
  // a #fragment), to look at.
  std::vector<std::pair<std::string, fs::path>> shots{{"report-top.png", file}};
  if (keep)
    for (const std::string id : {"trait-leaf_length", "trait-leaf_inclination", "trait-leaf_angle", "scaling"}) {
      auto alone = page;
      alone.insert(alone.find("</head>"),
                   fmt::format("<style>body > header, body > nav, body > section:not(#{}) {{ display: none; }}</style>", id));
      const auto copy = out / fmt::format("report-{}.html", id);
      write_text(copy, alone);
      shots.emplace_back(fmt::format("report-{}.png", id), copy);
    }
  for (const auto& [name, html] : shots) {
    const auto png = out / name;
    fs::remove(png);
    EXPECT_EQ(run_chromium(tmp.folder("profile-" + name), html,
                           fmt::format("--hide-scrollbars --window-size=1400,3000 --screenshot={}", shell_quoted(png)),
                           tmp.path() / "shot.txt"),
              0);
    EXPECT_GT(fs::exists(png) ? fs::file_size(png) : 0, 50000u) << png;
  }
}
