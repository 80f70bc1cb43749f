#include "harness/history.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <set>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "harness/plots.hpp"
#include "harness/provenance.hpp"
#include "harness/results_file.hpp"
#include "harness/run_comparison.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;

struct Commit {
  std::string hash, date, subject;
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line))
    if (!line.empty()) out.push_back(line);
  return out;
}

std::string git(const HistoryOptions& o, std::vector<std::string> args, const std::string& what) {
  args.insert(args.begin(), {"git", "-C", o.repository.string()});
  const auto out = run_program(args);
  if (!out) fail_input(fmt::format("history: {}: git {} failed (is it a git checkout, with git installed?)",
                                   o.repository.string(), what));
  return *out;
}

}  // namespace

std::vector<HistoryPoint> baseline_history(const HistoryOptions& o) {
  std::vector<Commit> commits;
  for (const auto& line : lines_of(git(o, {"log", "--reverse", "--date=short", "--format=%H%x09%ad%x09%s", "--", o.baselines}, "log"))) {
    std::stringstream ss(line);
    Commit c;
    std::getline(ss, c.hash, '\t');
    std::getline(ss, c.date, '\t');
    std::getline(ss, c.subject);
    commits.push_back(std::move(c));
  }
  std::vector<HistoryPoint> points;
  std::map<std::string, std::vector<ResultRow>> previous;  // per job
  RunComparisonOptions co;
  co.resamples = 500;
  for (const auto& c : commits) {
    const auto entries = lines_of(git(o, {"ls-tree", "--name-only", c.hash, o.baselines + "/"}, "ls-tree"));
    for (const auto& entry : entries) {
      const std::string job = fs::path(entry).filename().string();
      const std::string spec = c.hash + ":" + entry + "/results.csv";
      const auto text = run_program({"git", "-C", o.repository.string(), "show", spec});
      if (!text) continue;  // no per-sample baseline in this folder at this commit
      const auto rows = parse_results_csv(*text, c.hash.substr(0, 12) + ":" + entry + "/results.csv");
      std::map<std::pair<std::string, Trait>, std::string> verdicts;
      const auto prev = previous.find(job);
      if (prev != previous.end())
        for (const auto& r : compare_rows(prev->second, rows, {}, co).rows)
          if (r.metric == "abs_error") verdicts[{r.method, parse_trait(r.trait)}] = r.verdict;
      if (prev != previous.end() && verdicts.empty()) continue;
      // Unchanged rows of an unchanged job are not a new point.
      bool any_change = prev == previous.end();
      for (const auto& [k, v] : verdicts) any_change = any_change || v != "unchanged";
      if (!any_change) continue;
      std::map<std::pair<std::string, Trait>, std::vector<const ResultRow*>> by;
      for (const auto& r : rows)
        if (!o.trait || r.trait == *o.trait) by[{r.method, r.trait}].push_back(&r);
      for (const auto& [key, rs] : by) {
        HistoryPoint p;
        p.job = job;
        p.commit = c.hash.substr(0, 12);
        p.date = c.date;
        p.subject = c.subject;
        p.method = key.first;
        p.trait = key.second;
        double ape = 0.0, ae = 0.0;
        for (const auto* r : rs)
          if (r->ok && r->truth && r->estimate && *r->truth != 0.0) {
            ++p.n;
            ape += 100.0 * std::abs(*r->estimate - *r->truth) / std::abs(*r->truth);
            ae += std::abs(*r->estimate - *r->truth);
          }
        p.mape = p.n ? ape / static_cast<double>(p.n) : std::nan("");
        p.mae = p.n ? ae / static_cast<double>(p.n) : std::nan("");
        const auto v = verdicts.find(key);
        p.verdict = prev == previous.end() ? "first" : v == verdicts.end() ? "new" : v->second;
        points.push_back(std::move(p));
      }
      previous[job] = rows;
    }
  }
  return points;
}

std::string write_history(const fs::path& out, const std::vector<HistoryPoint>& points) {
  std::string csv = "job,commit,date,subject,method,trait,n,mape,mae,verdict\n";
  for (const auto& p : points)
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", csv_field(p.job), p.commit, p.date, csv_field(p.subject),
                       csv_field(p.method), trait_id(p.trait), p.n, format_shortest(p.mape), format_shortest(p.mae),
                       p.verdict);
  std::string md = "# Baseline history\n\nThe standard suite's committed baselines at each commit that changed them "
                   "(oldest first): MAPE % over the samples ok with a truth, and the paired verdict against the job's "
                   "previous commit (`worse` and `better` are beyond noise, harness/run_comparison.hpp).\n";
  std::map<std::pair<std::string, Trait>, std::vector<const HistoryPoint*>> tables;
  for (const auto& p : points) tables[{p.job, p.trait}].push_back(&p);
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& [key, ps] : tables) {
    const std::string trait(trait_id(key.second));
    std::vector<std::string> commits, methods;
    for (const auto* p : ps) {
      if (std::find(commits.begin(), commits.end(), p->commit) == commits.end()) commits.push_back(p->commit);
      if (std::find(methods.begin(), methods.end(), p->method) == methods.end()) methods.push_back(p->method);
    }
    std::sort(methods.begin(), methods.end());
    md += fmt::format("\n## {} — {}\n\n| commit | date | method | n | MAPE % | vs previous |\n| --- | --- | --- | ---: | ---: | --- |\n",
                      key.first, trait);
    for (const auto* p : ps)
      md += fmt::format("| `{}` | {} | `{}` | {} | {} | {} |\n", p->commit, p->date, p->method, p->n,
                        format_significant(p->mape, 4), p->verdict);
    std::vector<PlotSeries> series;
    for (const auto& m : methods) {
      PlotSeries s;
      s.name = m;
      for (const auto* p : ps)
        if (p->method == m) {
          const auto idx = std::find(commits.begin(), commits.end(), p->commit) - commits.begin();
          s.x.push_back(static_cast<double>(idx));
          s.y.push_back(p->mape);
          s.highlight.push_back(p->verdict == "worse" || p->verdict == "better");
        }
      series.push_back(std::move(s));
    }
    PlotSpec spec;
    spec.title = fmt::format("{} {}: MAPE over baseline commits (filled: beyond noise)", key.first, trait);
    spec.x_label = fmt::format("commit ({} to {})", commits.front(), commits.back());
    spec.y_label = "MAPE %";
    spec.identity_line = false;
    spec.connect = true;
    const std::string file = fmt::format("plots/history_{}_{}.png", key.first, trait);
    files.emplace_back(file, plot_png(spec, series));
    md += fmt::format("\n![{} {}]({})\n", key.first, trait, file);
  }
  std::error_code ec;
  fs::create_directories(out / "plots", ec);
  if (ec) fail_input(fmt::format("history: cannot create {}: {}", (out / "plots").string(), ec.message()));
  for (const auto& [file, bytes] : files) write_file_atomic(out / file, bytes);
  write_file_atomic(out / "history.csv", csv);
  write_file_atomic(out / "history.md", md);
  return md;
}

}  // namespace tb
