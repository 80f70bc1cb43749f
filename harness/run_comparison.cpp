#include "harness/run_comparison.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstring>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/random.hpp"
#include "harness/results_file.hpp"
#include "harness/paired_stats.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using Key = std::tuple<std::string, std::string, Trait>;  // method, sample, trait

// Display units for the text (SI inside; converted only here).
struct Shown {
  const char* unit;
  double per_si;
};
Shown shown(Trait t) {
  switch (trait_info(t).quantity) {
    case Quantity::Length: return {"mm", 1e3};
    case Quantity::Area: return {"cm²", 1e4};
    case Quantity::Volume: return {"cm³", 1e6};
    case Quantity::Angle: return {"deg", 1.0};
  }
  return {"", 1.0};
}

double median_of(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool same_bits(const std::optional<double>& a, const std::optional<double>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return std::memcmp(&*a, &*b, sizeof(double)) == 0;
}

// The verdict of an interval against a tolerance (see the header).
std::string verdict_of(const PairedInterval& ci, double tol) {
  if (!std::isfinite(ci.low) || !std::isfinite(ci.high)) return "undecided";
  if (ci.low >= -tol && ci.high <= tol) return "equivalent";
  if (ci.low > 0) return "worse";
  if (ci.high < 0) return "better";
  return "undecided";
}

struct Paired {
  std::string sample;
  const ResultRow* base;
  const ResultRow* cur;
};

ComparisonRow judge(const std::string& method, Trait trait, const std::string& metric, const std::vector<Paired>& pairs,
                    const std::map<std::string, std::string>& groups, const RunComparisonOptions& o, double tol) {
  ComparisonRow row;
  row.method = method;
  row.trait = std::string(trait_id(trait));
  row.metric = metric;
  const bool pct = metric == "ape";
  row.unit = pct ? "%" : std::string(si_unit(trait_info(trait).quantity));
  std::vector<double> d, base_loss, cur_loss, truths;
  std::vector<std::string> labels, ids;
  for (const auto& p : pairs) {
    if (!p.base->ok || !p.cur->ok || !p.base->truth || !p.base->estimate || !p.cur->estimate) continue;
    const double t = *p.base->truth;
    if (pct && t == 0.0) continue;
    const double scale = pct ? 100.0 / std::abs(t) : 1.0;
    const double lb = std::abs(*p.base->estimate - t) * scale, lc = std::abs(*p.cur->estimate - t) * scale;
    base_loss.push_back(lb);
    cur_loss.push_back(lc);
    d.push_back(lc - lb);
    truths.push_back(std::abs(t));
    ids.push_back(p.sample);
    auto g = groups.find(p.sample);
    labels.push_back(g == groups.end() ? std::string() : g->second);
  }
  row.tolerance = pct ? 100.0 * tol / median_of(truths) : tol;
  row.n = d.size();
  row.baseline = mean_of(base_loss);
  row.current = mean_of(cur_loss);
  const auto cl = cluster_ids(labels);
  const std::size_t clusters = cl.empty() ? 0 : static_cast<std::size_t>(*std::max_element(cl.begin(), cl.end()) + 1);
  // The plan depends only on the number of clusters: every method x trait
  // with the same samples is resampled with the same indices.
  const ResamplePlan plan(clusters, o.resamples, derive_seed(o.seed, "compare"));
  const auto ci = paired_bootstrap(d, cl, plan, o.level);
  row.delta = ci.mean;
  row.ci_low = ci.low;
  row.ci_high = ci.high;
  row.clusters = ci.clusters;
  row.p = wilcoxon_signed_rank(cluster_means(d, cl)).p;
  row.verdict = row.n == 0 ? "undecided" : verdict_of(ci, row.tolerance);
  std::vector<std::size_t> order(d.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return std::abs(d[a]) > std::abs(d[b]); });
  for (std::size_t k = 0; k < std::min(o.moved_samples, order.size()); ++k)
    if (d[order[k]] != 0.0) row.moved.emplace_back(ids[order[k]], d[order[k]]);
  return row;
}

}  // namespace

bool RunComparison::any_worse() const {
  return std::any_of(rows.begin(), rows.end(), [](const ComparisonRow& r) { return r.verdict == "worse"; });
}

bool RunComparison::any_truth_changed() const {
  return std::any_of(rows.begin(), rows.end(), [](const ComparisonRow& r) { return r.verdict == "truth_changed"; });
}

RunComparison compare_rows(const std::vector<ResultRow>& baseline, const std::vector<ResultRow>& current,
                           const std::map<std::string, std::string>& groups, const RunComparisonOptions& o) {
  std::map<Key, const ResultRow*> b, c;
  for (const auto& r : baseline) b[{r.method, r.sample_id, r.trait}] = &r;
  for (const auto& r : current) c[{r.method, r.sample_id, r.trait}] = &r;
  std::set<std::pair<std::string, Trait>> pairs_of;
  for (const auto& [k, r] : b) pairs_of.insert({std::get<0>(k), std::get<2>(k)});
  for (const auto& [k, r] : c) pairs_of.insert({std::get<0>(k), std::get<2>(k)});

  RunComparison out;
  for (const auto& [method, trait] : pairs_of) {
    std::vector<Paired> paired;
    std::vector<std::string> truth_changed, newly_failing, newly_ok;
    std::size_t only_b = 0, only_c = 0;
    bool identical = true;
    for (auto it = b.lower_bound({method, "", trait}); it != b.end() && std::get<0>(it->first) == method; ++it) {
      if (std::get<2>(it->first) != trait) continue;
      const auto& sample = std::get<1>(it->first);
      auto jt = c.find(it->first);
      if (jt == c.end()) {
        ++only_b;
        identical = false;
        if (it->second->ok) newly_failing.push_back(sample + " (missing)");
        continue;
      }
      const ResultRow& rb = *it->second;
      const ResultRow& rc = *jt->second;
      paired.push_back({sample, &rb, &rc});
      if (!same_bits(rb.truth, rc.truth)) truth_changed.push_back(sample);
      if (rb.ok && !rc.ok) newly_failing.push_back(sample);
      if (!rb.ok && rc.ok) newly_ok.push_back(sample);
      if (rb.ok != rc.ok || !same_bits(rb.estimate, rc.estimate)) identical = false;
    }
    for (auto it = c.lower_bound({method, "", trait}); it != c.end() && std::get<0>(it->first) == method; ++it)
      if (std::get<2>(it->first) == trait && !b.count(it->first)) {
        ++only_c;
        identical = false;
      }
    double tol = trait_info(trait).negligible;
    if (auto t = o.tolerance.find(trait); t != o.tolerance.end()) tol = t->second;
    for (const char* metric : {"abs_error", "ape"}) {
      ComparisonRow row = judge(method, trait, metric, paired, groups, o, tol);
      row.only_baseline = only_b;
      row.only_current = only_c;
      row.truth_changed = truth_changed;
      row.newly_failing = newly_failing;
      row.newly_ok = newly_ok;
      if (!truth_changed.empty()) row.verdict = "truth_changed";
      else if (!newly_failing.empty()) row.verdict = "worse";
      // In one run only, with nothing that was ok lost: said, not judged.
      else if (paired.empty() && only_c == 0) row.verdict = "missing";
      else if (paired.empty() && only_b == 0) row.verdict = "new";
      else if (identical) row.verdict = "unchanged";
      else if (row.verdict == "equivalent" && !newly_ok.empty()) row.verdict = "better";
      out.rows.push_back(std::move(row));
    }
  }
  if (o.runtime) {
    // One call per sample and method: the seconds of its first trait's row.
    std::map<std::string, std::map<std::string, std::pair<double, double>>> secs;  // method -> sample -> (b, c)
    for (const auto& [k, rb] : b) {
      auto jt = c.find(k);
      if (jt == c.end() || !rb->ok || !jt->second->ok) continue;
      secs[std::get<0>(k)].emplace(std::get<1>(k), std::make_pair(rb->seconds, jt->second->seconds));
    }
    for (const auto& [method, per] : secs) {
      ComparisonRow row;
      row.method = method;
      row.trait = "";
      row.metric = "seconds";
      row.unit = "s";
      row.tolerance = kNaN;
      std::vector<double> sb, sc, logs;
      for (const auto& [s, v] : per) {
        sb.push_back(v.first);
        sc.push_back(v.second);
        if (v.first > 0 && v.second > 0) logs.push_back(std::log(v.second / v.first));
      }
      row.n = per.size();
      row.baseline = median_of(sb);
      row.current = median_of(sc);
      row.delta = row.baseline > 0 ? row.current / row.baseline : kNaN;
      row.ci_low = row.ci_high = kNaN;
      row.p = wilcoxon_signed_rank(logs).p;
      row.verdict = row.p < 0.05 ? (row.delta > 1 ? "slower" : "faster") : "same";
      if (o.runtime_gate && row.delta > *o.runtime_gate && row.p < 0.05) row.verdict = "worse";
      out.rows.push_back(std::move(row));
    }
  }
  return out;
}

namespace {

struct RunFiles {
  std::vector<ResultRow> rows;
  std::map<std::string, std::string> groups;
  nlohmann::json provenance;  // run.json, or null
};

RunFiles read_run(const fs::path& dir) {
  if (!fs::is_directory(dir)) fail_input(fmt::format("compare: {}: not a run folder", dir.string()));
  RunFiles f;
  f.rows = read_results_csv(dir / "results.csv");
  const fs::path rj = dir / "run.json";
  if (fs::exists(rj)) {
    std::ifstream in(rj);
    try {
      f.provenance = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      fail_input(fmt::format("compare: {}: not JSON: {}", rj.string(), e.what()));
    }
    if (auto s = f.provenance.find("samples"); s != f.provenance.end() && s->is_array())
      for (const auto& x : *s)
        if (x.contains("id") && x.contains("group") && x["group"].is_string())
          f.groups[x["id"].get<std::string>()] = x["group"].get<std::string>();
  }
  return f;
}

}  // namespace

RunComparison compare_runs(const fs::path& baseline, const fs::path& current, const RunComparisonOptions& o) {
  const RunFiles b = read_run(baseline), c = read_run(current);
  std::map<std::string, std::string> groups = b.groups;
  for (const auto& [k, v] : c.groups) groups.emplace(k, v);
  RunComparison out = compare_rows(b.rows, c.rows, groups, o);
  if (!b.provenance.is_null() && !c.provenance.is_null())
    for (const char* key : {"dataset_hash", "seed", "commit"}) {
      const auto x = b.provenance.value(key, nlohmann::json()), y = c.provenance.value(key, nlohmann::json());
      if (x != y) out.notes.push_back(fmt::format("{} differs: {} (baseline) vs {} (current)", key, x.dump(), y.dump()));
    }
  return out;
}

std::map<Trait, double> read_tolerance_file(const fs::path& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const std::exception& e) {
    fail_usage(fmt::format("compare: tolerance file {}: {}", path.string(), e.what()));
  }
  if (!root.IsMap()) fail_usage(fmt::format("compare: tolerance file {}: expected a mapping of trait ids to SI values", path.string()));
  std::map<Trait, double> out;
  for (const auto& kv : root) {
    const auto key = kv.first.as<std::string>();
    const auto line = kv.first.Mark().line + 1;
    const auto t = find_trait(key);
    if (!t) fail_usage(fmt::format("{}:{}: {}: not a trait id (traitbench list traits)", path.string(), line, key));
    double v = kNaN;
    try {
      v = kv.second.as<double>();
    } catch (const std::exception&) {
    }
    if (!(v > 0) || !std::isfinite(v))
      fail_usage(fmt::format("{}:{}: {}: the tolerance must be a positive number in SI units, got '{}'", path.string(),
                             line, key, kv.second.Scalar()));
    out[*t] = v;
  }
  return out;
}

std::string comparison_text(const RunComparison& cmp) {
  const auto rank = [](const std::string& v) {
    if (v == "worse") return 0;
    if (v == "truth_changed") return 1;
    if (v == "undecided") return 2;
    if (v == "slower") return 3;
    if (v == "better") return 4;
    if (v == "faster") return 5;
    if (v == "missing" || v == "new") return 6;
    return 9;
  };
  std::vector<const ComparisonRow*> shown_rows;
  std::map<std::string, int> counts;
  for (const auto& r : cmp.rows) {
    if (r.metric == "ape") continue;  // judged alike; shown in --json
    ++counts[r.verdict];
    if (rank(r.verdict) < 9) shown_rows.push_back(&r);
  }
  std::stable_sort(shown_rows.begin(), shown_rows.end(),
                   [&](const ComparisonRow* a, const ComparisonRow* b) { return rank(a->verdict) < rank(b->verdict); });
  std::string s;
  for (const auto& n : cmp.notes) s += "note: " + n + "\n";
  std::set<std::vector<std::string>> truth_lines_done;
  for (const auto* r : shown_rows) {
    if (r->metric == "seconds") {
      s += fmt::format("{:<13} {} seconds per sample: median {} s -> {} s ({}x, Wilcoxon p {}, n {})\n", r->verdict,
                       r->method, format_significant(r->baseline, 3), format_significant(r->current, 3),
                       format_significant(r->delta, 3), format_significant(r->p, 2), r->n);
      continue;
    }
    const Trait t = parse_trait(r->trait);
    const Shown u = shown(t);
    if (r->verdict == "truth_changed") {
      // One line per set of samples whose truth differs: a changed dataset
      // is one finding, not one per method and trait.
      if (!truth_lines_done.insert(r->truth_changed).second) continue;
      std::vector<std::string> pairs;
      for (const auto* o : shown_rows)
        if (o->verdict == "truth_changed" && o->truth_changed == r->truth_changed) pairs.push_back(o->method + " " + o->trait);
      std::string ids;
      for (std::size_t i = 0; i < std::min<std::size_t>(r->truth_changed.size(), 3); ++i)
        ids += (i ? ", " : "") + r->truth_changed[i];
      if (r->truth_changed.size() > 3) ids += fmt::format(" and {} more", r->truth_changed.size() - 3);
      s += fmt::format("{:<13} {}: the truth of {} sample(s) differs ({}): the runs did not score the same samples, so "
                       "nothing is judged\n",
                       r->verdict, pairs.size() == 1 ? pairs.front() : fmt::format("{} method x trait ({})", pairs.size(), fmt::join(pairs, ", ")),
                       r->truth_changed.size(), ids);
      continue;
    }
    s += fmt::format("{:<13} {} {}", r->verdict, r->method, r->trait);
    if (r->verdict == "missing" || r->verdict == "new") {
      s += r->verdict == "missing"
               ? fmt::format(": {} row(s) in the baseline only, none of them ok there: not judged\n", r->only_baseline)
               : fmt::format(": {} row(s) in the current run only: not judged\n", r->only_current);
      continue;
    }
    s += fmt::format(": mean |error| {} -> {} {} (change {} [{}, {}], tolerance {} {}; n {}, {} clusters, Wilcoxon p {})",
                     format_significant(r->baseline * u.per_si, 4), format_significant(r->current * u.per_si, 4), u.unit,
                     format_significant(r->delta * u.per_si, 3), format_significant(r->ci_low * u.per_si, 3),
                     format_significant(r->ci_high * u.per_si, 3), format_significant(r->tolerance * u.per_si, 3), u.unit,
                     r->n, r->clusters, format_significant(r->p, 2));
    if (!r->newly_failing.empty()) {
      s += fmt::format("; now failing: {}", r->newly_failing.front());
      for (std::size_t i = 1; i < std::min<std::size_t>(r->newly_failing.size(), 5); ++i) s += ", " + r->newly_failing[i];
      if (r->newly_failing.size() > 5) s += fmt::format(" and {} more", r->newly_failing.size() - 5);
    }
    if (!r->newly_ok.empty()) s += fmt::format("; now ok: {} sample(s)", r->newly_ok.size());
    if (!r->moved.empty()) {
      s += "; moved most:";
      for (const auto& [id, v] : r->moved) s += fmt::format(" {} {:+.3g} {}", id, v * u.per_si, u.unit);
    }
    s += "\n";
  }
  std::string line;
  for (const char* v : {"unchanged", "equivalent", "better", "undecided", "worse", "truth_changed", "missing", "new", "same",
                        "faster", "slower"})
    if (counts[v] > 0 || std::string(v) == "worse") line += fmt::format("{}{} {}", line.empty() ? "" : ", ", counts[v], v);
  s += fmt::format("{}method x trait: {}\n", shown_rows.empty() ? "" : "\n", line);
  return s;
}

std::string comparison_json(const RunComparison& cmp) {
  const auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& r : cmp.rows) {
    nlohmann::json o;
    o["method"] = r.method;
    o["trait"] = r.trait;
    o["metric"] = r.metric;
    o["unit"] = r.unit;
    o["baseline"] = num(r.baseline);
    o["current"] = num(r.current);
    o["delta"] = num(r.delta);
    o["ci_low"] = num(r.ci_low);
    o["ci_high"] = num(r.ci_high);
    o["tolerance"] = num(r.tolerance);
    o["p"] = num(r.p);
    o["n"] = r.n;
    o["clusters"] = r.clusters;
    o["verdict"] = r.verdict;
    o["newly_failing"] = r.newly_failing;
    o["newly_ok"] = r.newly_ok;
    o["truth_changed"] = r.truth_changed;
    nlohmann::json moved = nlohmann::json::array();
    for (const auto& [id, v] : r.moved) moved.push_back({{"sample_id", id}, {"delta", v}});
    o["moved"] = moved;
    o["only_baseline"] = r.only_baseline;
    o["only_current"] = r.only_current;
    arr.push_back(std::move(o));
  }
  return arr.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace tb
