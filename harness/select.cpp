#include "harness/select.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/parse.hpp"
#include "core/random.hpp"
#include "core/units.hpp"
#include "harness/paired_stats.hpp"
#include "harness/plots.hpp"

namespace tb {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// One trait's losses: methods x scored samples, NaN where a method failed.
struct LossTable {
  std::vector<std::string> methods;              // first appearance in the rows
  std::vector<std::string> samples;              // scored, first appearance
  std::vector<double> truth;                     // per scored sample, SI
  std::vector<std::vector<double>> loss;         // [method][sample]
  std::vector<std::vector<double>> seconds;      // per method: seconds of its calls on scored samples
  std::vector<int> cluster;                      // per scored sample
  std::size_t clusters = 0;
  std::size_t failed_by_all = 0;
};

LossTable loss_table(const std::vector<ResultRow>& rows, Trait trait, const std::map<std::string, std::string>& cluster_of) {
  LossTable t;
  std::map<std::string, std::size_t> method_index;
  std::vector<std::string> sample_order;
  std::map<std::string, std::optional<double>> truth_of;
  std::map<std::pair<std::size_t, std::string>, const ResultRow*> cell;
  for (const auto& r : rows) {
    if (r.trait != trait) continue;
    auto [it, fresh] = method_index.emplace(r.method, t.methods.size());
    if (fresh) t.methods.push_back(r.method);
    if (!truth_of.count(r.sample_id)) {
      sample_order.push_back(r.sample_id);
      truth_of[r.sample_id] = std::nullopt;
    }
    if (r.truth) truth_of[r.sample_id] = r.truth;
    cell[{it->second, r.sample_id}] = &r;
  }
  const std::size_t m = t.methods.size();
  t.loss.resize(m);
  t.seconds.resize(m);
  for (const auto& s : sample_order) {
    const auto truth = truth_of[s];
    if (!truth) continue;
    std::vector<double> l(m, kNaN);
    bool any = false;
    for (std::size_t k = 0; k < m; ++k) {
      auto c = cell.find({k, s});
      if (c == cell.end()) continue;
      const ResultRow& r = *c->second;
      if (r.ok && r.estimate && std::isfinite(*r.estimate)) {
        l[k] = std::abs(*r.estimate - *truth);
        any = true;
      }
    }
    if (!any) {
      ++t.failed_by_all;
      continue;
    }
    t.samples.push_back(s);
    t.truth.push_back(*truth);
    for (std::size_t k = 0; k < m; ++k) {
      t.loss[k].push_back(l[k]);
      if (auto c = cell.find({k, s}); c != cell.end() && !c->second->load_failed)
        t.seconds[k].push_back(c->second->seconds);
    }
  }
  std::vector<std::string> labels;
  for (const auto& s : t.samples) {
    auto c = cluster_of.find(s);
    labels.push_back(c == cluster_of.end() ? std::string() : c->second);
  }
  t.cluster = cluster_ids(labels);
  t.clusters = t.cluster.empty() ? 0 : static_cast<std::size_t>(*std::max_element(t.cluster.begin(), t.cluster.end()) + 1);
  return t;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// d = loss_x - loss_y on the samples both measured, with their clusters.
struct Differences {
  std::vector<double> d;
  std::vector<int> cluster;
};
Differences differences(const LossTable& t, std::size_t x, std::size_t y) {
  Differences out;
  for (std::size_t s = 0; s < t.samples.size(); ++s)
    if (std::isfinite(t.loss[x][s]) && std::isfinite(t.loss[y][s])) {
      out.d.push_back(t.loss[x][s] - t.loss[y][s]);
      out.cluster.push_back(t.cluster[s]);
    }
  return out;
}

std::string accuracy_verdict(const PairedInterval& ci, double p_adjusted, double rope, double alpha) {
  if (ci.n == 0 || !std::isfinite(ci.low) || !std::isfinite(ci.high)) return "undecided";
  if (ci.low >= -rope && ci.high <= rope) return "equivalent";
  if (ci.high < 0 && p_adjusted < alpha) return "a_better";
  if (ci.low > 0 && p_adjusted < alpha) return "b_better";
  return "undecided";
}

std::string swapped_verdict(const std::string& v) {
  if (v == "a_better") return "b_better";
  if (v == "b_better") return "a_better";
  return v;
}

void flip(SelectPair& p) {
  std::swap(p.a, p.b);
  p.delta = -p.delta;
  const double lo = p.ci_low;
  p.ci_low = -p.ci_high;
  p.ci_high = -lo;
  std::swap(p.failed_a, p.failed_b);
  std::swap(p.clusters_a_failed_more, p.clusters_b_failed_more);
  p.accuracy = swapped_verdict(p.accuracy);
  p.verdict = swapped_verdict(p.verdict);
}

// "+ 0.0": a difference of exactly nothing is shown as 0, not -0.
std::string show(double si, const DisplayUnit& u, int digits = 3) {
  return format_significant(si * u.per_si + 0.0, digits);
}

// Milliseconds as a person reads them: 0.012, 4.7, 370 (not 3.7e+02).
std::string show_ms(double seconds) {
  const double ms = seconds * 1e3;
  return std::isfinite(ms) && ms >= 100 ? format_fixed(ms, 0) : format_significant(ms, 2);
}

std::string count_text(double clusters) {
  return std::isfinite(clusters) ? fmt::format("{}", static_cast<long long>(std::ceil(clusters))) : "no finite number";
}

// Why a pair got its verdict, in words (display units).
std::string reason_of(const SelectPair& p, const DisplayUnit& u, double rope, double alpha) {
  const auto acc = [&] {
    if (p.n == 0) return std::string("no sample measured by both");
    if (p.clusters < 2) return fmt::format("{} cluster(s) measured by both: no interval", p.clusters);
    return fmt::format("delta {} {} [{}, {}], Holm p {}", show(p.delta, u), u.name, show(p.ci_low, u),
                       show(p.ci_high, u), format_significant(p.p_adjusted, 2));
  }();
  if (p.p_failures_adjusted < alpha && p.failed_a != p.failed_b)
    return fmt::format("{} fails on fewer samples ({} vs {}; McNemar Holm p {}), which decides; accuracy: {}",
                       p.failed_a < p.failed_b ? p.a : p.b, std::min(p.failed_a, p.failed_b),
                       std::max(p.failed_a, p.failed_b), format_significant(p.p_failures_adjusted, 2), acc);
  if (p.failed_a != p.failed_b && p.verdict == "undecided" && p.accuracy != "undecided")
    return fmt::format("accuracy alone: {} ({}), but {} failed on more samples ({} vs {}): its advantage may come "
                       "from the samples it skipped",
                       p.accuracy, acc, p.failed_a > p.failed_b ? p.a : p.b, std::max(p.failed_a, p.failed_b),
                       std::min(p.failed_a, p.failed_b));
  if (p.verdict == "equivalent") return fmt::format("interval within ±{} {}: {}", show(rope, u), u.name, acc);
  if (p.verdict == "undecided" && p.clusters >= 2 && (p.ci_high < 0 || p.ci_low > 0)) {
    // The interval clears 0 but the test does not: say why, or a user reads
    // "undecided" beside an interval far from zero as a contradiction.
    const std::string floor = p.clusters <= 50 ? fmt::format("; on {} clusters no exact test goes below p = {}", p.clusters,
                                                             format_significant(std::ldexp(2.0, -static_cast<int>(p.clusters)), 3))
                                               : std::string();
    return fmt::format("the interval lies beyond 0, but the Wilcoxon test is not significant after Holm{}: {}", floor,
                       acc);
  }
  if (p.verdict == "undecided")
    return fmt::format("the interval reaches both sides of 0 and beyond ±{} {}: {}", show(rope, u), u.name, acc);
  return acc;
}

TraitSelection decide(Trait trait, const LossTable& t, const SelectOptions& o) {
  TraitSelection out;
  out.trait = trait;
  const TraitInfo& info = trait_info(trait);
  const DisplayUnit u = display_unit(trait);
  if (auto r = o.rope.find(trait); r != o.rope.end()) {
    out.rope = r->second;
    out.rope_basis = "set with --rope";
  } else {
    out.rope = info.negligible;
    out.rope_basis = std::string(info.negligible_basis);
  }
  out.scored = t.samples.size();
  out.clusters = t.clusters;
  out.failed_by_all = t.failed_by_all;
  const std::size_t m = t.methods.size();

  // Per method.
  std::vector<double> worst(t.samples.size(), 0.0);
  for (std::size_t s = 0; s < t.samples.size(); ++s)
    for (std::size_t k = 0; k < m; ++k)
      if (std::isfinite(t.loss[k][s])) worst[s] = std::max(worst[s], t.loss[k][s]);
  std::vector<SelectRank> ranks(m);
  for (std::size_t k = 0; k < m; ++k) {
    SelectRank& r = ranks[k];
    r.method = t.methods[k];
    std::vector<double> ok, ape;
    double charged = 0.0;
    for (std::size_t s = 0; s < t.samples.size(); ++s) {
      const double l = t.loss[k][s];
      if (std::isfinite(l)) {
        ok.push_back(l);
        if (t.truth[s] != 0.0) ape.push_back(100.0 * l / std::abs(t.truth[s]));
      }
      charged += std::isfinite(l) ? l : worst[s];
    }
    r.n = ok.size();
    r.n_failed = t.samples.size() - ok.size();
    r.mae = mean_of(ok);
    r.mape = mean_of(ape);
    r.seconds_median = median_of(t.seconds[k]);
    r.charged_loss = t.samples.empty() ? kNaN : charged / static_cast<double>(t.samples.size());
  }

  // Every pair, in method order first (x < y).
  const ResamplePlan plan(t.clusters, o.resamples, derive_seed(o.seed, "select", info.id));
  std::vector<SelectPair> pairs;
  std::vector<std::pair<std::size_t, std::size_t>> index;
  for (std::size_t x = 0; x < m; ++x)
    for (std::size_t y = x + 1; y < m; ++y) {
      SelectPair p;
      p.a = t.methods[x];
      p.b = t.methods[y];
      const Differences dd = differences(t, x, y);
      const auto ci = paired_bootstrap(dd.d, dd.cluster, plan, o.level);
      p.n = ci.n;
      p.clusters = ci.clusters;
      p.delta = ci.mean;
      p.ci_low = ci.low;
      p.ci_high = ci.high;
      p.p = wilcoxon_signed_rank(cluster_means(dd.d, dd.cluster)).p;
      // Failures per cluster: which of the two failed on more of its samples.
      std::vector<int> fx(t.clusters, 0), fy(t.clusters, 0);
      for (std::size_t s = 0; s < t.samples.size(); ++s) {
        const bool a_failed = !std::isfinite(t.loss[x][s]), b_failed = !std::isfinite(t.loss[y][s]);
        p.failed_a += a_failed;
        p.failed_b += b_failed;
        fx[static_cast<std::size_t>(t.cluster[s])] += a_failed;
        fy[static_cast<std::size_t>(t.cluster[s])] += b_failed;
      }
      std::vector<bool> x_more(t.clusters), y_more(t.clusters);
      for (std::size_t c = 0; c < t.clusters; ++c) {
        x_more[c] = fx[c] > fy[c];
        y_more[c] = fy[c] > fx[c];
      }
      const auto mc = mcnemar_exact(x_more, y_more);
      p.clusters_a_failed_more = mc.only_a_failed;
      p.clusters_b_failed_more = mc.only_b_failed;
      p.p_failures = mc.p;
      pairs.push_back(std::move(p));
      index.emplace_back(x, y);
    }
  {
    std::vector<double> pa, pf;
    for (const auto& p : pairs) pa.push_back(p.p), pf.push_back(p.p_failures);
    const auto ha = holm_adjust(pa), hf = holm_adjust(pf);
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      pairs[i].p_adjusted = ha[i];
      pairs[i].p_failures_adjusted = hf[i];
    }
  }
  for (auto& p : pairs) {
    const PairedInterval ci{p.n, p.clusters, p.delta, p.ci_low, p.ci_high};
    p.accuracy = accuracy_verdict(ci, p.p_adjusted, out.rope, o.alpha);
    p.verdict = p.accuracy;
    if (p.failed_a != p.failed_b) {
      if (p.p_failures_adjusted < o.alpha) {
        p.verdict = p.failed_a < p.failed_b ? "a_better" : "b_better";
      } else {
        const std::string more_failing_better = p.failed_a > p.failed_b ? "a_better" : "b_better";
        if (p.accuracy == more_failing_better || p.accuracy == "equivalent") p.verdict = "undecided";
      }
    }
  }
  const auto pair_of = [&](std::size_t x, std::size_t y) -> std::pair<const SelectPair*, bool> {  // (pair, x is its a)
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      if (index[i] == std::make_pair(x, y)) return {&pairs[i], true};
      if (index[i] == std::make_pair(y, x)) return {&pairs[i], false};
    }
    return {nullptr, true};
  };
  const auto better = [&](std::size_t x, std::size_t y) {  // the verdicts call x better than y
    auto [p, x_is_a] = pair_of(x, y);
    return p && p->verdict == (x_is_a ? "a_better" : "b_better");
  };
  const auto separated = [&](std::size_t x, std::size_t y) { return better(x, y) || better(y, x); };

  // Ranking: the charged loss, then verdicts respected.
  std::vector<std::size_t> order(m);
  for (std::size_t k = 0; k < m; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    const double lx = ranks[x].charged_loss, ly = ranks[y].charged_loss;
    if (lx != ly && !(std::isnan(lx) && std::isnan(ly))) return std::isnan(ly) || lx < ly;
    if (ranks[x].n_failed != ranks[y].n_failed) return ranks[x].n_failed < ranks[y].n_failed;
    return ranks[x].method < ranks[y].method;
  });
  for (std::size_t pass = 0; pass < m * m; ++pass) {
    bool moved = false;
    for (std::size_t i = 0; i < m && !moved; ++i)
      for (std::size_t j = i + 1; j < m && !moved; ++j)
        if (better(order[j], order[i])) {
          const std::size_t v = order[j];
          order.erase(order.begin() + static_cast<std::ptrdiff_t>(j));
          order.insert(order.begin() + static_cast<std::ptrdiff_t>(i), v);
          moved = true;
        }
    if (!moved) break;
  }
  int group = 0;
  std::size_t leader = 0;
  for (std::size_t i = 0; i < m; ++i) {
    if (i == 0 || separated(order[leader], order[i])) {
      ++group;
      leader = i;
    }
    SelectRank r = ranks[order[i]];
    r.rank = static_cast<int>(i) + 1;
    r.group = group;
    out.ranking.push_back(std::move(r));
  }
  for (std::size_t i = 0; i < m; ++i) {
    std::size_t j = i;
    while (j + 1 < m) {
      bool clear = true;
      for (std::size_t k = i; k <= j && clear; ++k) clear = !separated(order[k], order[j + 1]);
      if (!clear) break;
      ++j;
    }
    if (j > i && (out.bars.empty() || j > out.bars.back().second)) out.bars.emplace_back(i, j);
  }
  // Pairs in rank order, oriented so that a ranks above b.
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j) {
      auto [p, x_is_a] = pair_of(order[i], order[j]);
      SelectPair q = *p;
      if (!x_is_a) flip(q);
      q.reason = reason_of(q, u, out.rope, o.alpha);
      out.pairs.push_back(std::move(q));
    }

  out.clusters_to_detect = out.clusters_for_equivalence = out.more_clusters = kNaN;
  const std::string unit = u.name;
  if (m == 0 || out.scored == 0) {
    out.decided = false;
    out.advice = fmt::format("no sample with a known {} was measured by any method: nothing decides", info.id);
    return out;
  }
  if (m == 1) {
    out.decided = true;
    out.advice = fmt::format("only {} measures {} here: nothing to compare", out.ranking[0].method, info.id);
    return out;
  }
  // Methods equivalent to rank 1 are interchangeable with it; the question
  // is whether rank 1 beats the best of the rest (the runner-up).
  const auto& r1 = out.ranking[0];
  const SelectPair* top = nullptr;
  for (std::size_t k = 1; k < m && !top; ++k) {
    const SelectPair* p = find_pair(out, r1.method, out.ranking[k].method);
    if (p->verdict == "equivalent") out.equivalent_to_best.push_back(out.ranking[k].method);
    else top = p;
  }
  std::string best = r1.method;
  if (!out.equivalent_to_best.empty())
    best += fmt::format(" (or, equivalent to it within ±{} {}: {})", show(out.rope, u), unit,
                        fmt::format("{}", fmt::join(out.equivalent_to_best, ", ")));
  const auto fastest = [&] {
    const SelectRank* f = &r1;
    for (const auto& r : out.ranking)
      if (r.method == r1.method || std::find(out.equivalent_to_best.begin(), out.equivalent_to_best.end(), r.method) !=
                                       out.equivalent_to_best.end())
        if (r.seconds_median < f->seconds_median) f = &r;
    return fmt::format("fastest of them: {}, {} s per sample", f->method, format_significant(f->seconds_median, 2));
  };
  if (!top) {
    out.decided = true;
    out.advice = fmt::format("all {} methods are equivalent for {} within ±{} {} ({}): choose by runtime ({}) or "
                             "failures",
                             m, info.id, show(out.rope, u), unit, out.rope_basis, fastest());
    return out;
  }
  out.runner_up = top->b;
  out.decided = top->verdict != "undecided";
  const std::string choice = out.equivalent_to_best.empty() ? std::string() : "; " + fastest();
  if (top->verdict == "a_better") {
    out.advice = fmt::format("use {} for {}: better than {}: {}{}", best, info.id,
                             out.equivalent_to_best.empty() ? top->b + " (rank 2)" : top->b + ", the best of the rest",
                             top->reason, choice);
  } else if (top->verdict == "b_better") {
    out.advice = fmt::format("{} is better than {} ({}); the verdicts contradict each other, see the pairs", top->b,
                             top->a, top->reason);
  } else {
    const auto index_of = [&](const std::string& id) {
      return static_cast<std::size_t>(std::find(t.methods.begin(), t.methods.end(), id) - t.methods.begin());
    };
    const Differences dd = differences(t, index_of(top->a), index_of(top->b));
    const auto cm = cluster_means(dd.d, dd.cluster);
    const double mean = mean_of(cm), sd = sd_of(cm);
    // Telling them apart must pass Holm's first step (alpha over the number
    // of pairs), and an exact Wilcoxon test on n clusters cannot go below
    // p = 2 / 2^n; showing equivalence must put the level's two-sided
    // interval inside the ROPE (two one-sided tests at (1 - level) / 2).
    const double alpha_family = o.alpha / static_cast<double>(out.pairs.size());
    const double wilcoxon_floor = std::floor(std::log2(2.0 / alpha_family)) + 1.0;
    out.clusters_to_detect = std::max(clusters_to_detect(mean, sd, alpha_family, o.power), wilcoxon_floor);
    out.clusters_for_equivalence = clusters_for_equivalence(mean, sd, out.rope, (1.0 - o.level) / 2.0, o.power);
    const double need = std::min(out.clusters_to_detect, out.clusters_for_equivalence);
    out.more_clusters = std::isfinite(need) ? std::max(1.0, std::ceil(need) - static_cast<double>(cm.size())) : kInf;
    std::string estimate;
    if (cm.size() < 2)
      estimate = "fewer than 2 clusters were measured by both, so there is no spread to size a study from";
    else if (!std::isfinite(need))
      estimate = "the observed differences give no finite estimate (no mean difference and a spread too wide for the ROPE)";
    else
      estimate = fmt::format("about {} more cluster(s) would likely decide them at {:.0f} % power ({} in all to tell "
                             "them apart, {} to show them equivalent within ±{} {}; from the observed cluster-mean "
                             "differences, mean {} sd {} {})",
                             count_text(out.more_clusters), 100.0 * o.power, count_text(out.clusters_to_detect),
                             std::isfinite(out.clusters_for_equivalence)
                                 ? count_text(out.clusters_for_equivalence)
                                 : std::string("none would suffice"),
                             show(out.rope, u), unit, show(mean, u), show(sd, u), unit);
    std::vector<std::string> group1;
    for (const auto& r : out.ranking)
      if (r.group == 1) group1.push_back(r.method);
    out.advice = fmt::format("{} and {} cannot be told apart on {} cluster(s) ({}); {}. Meanwhile the data do not "
                             "separate these from rank 1 (group 1): {}",
                             best,
                             out.equivalent_to_best.empty() ? top->b + " (rank 2)" : top->b + ", the best of the rest",
                             cm.size(), top->reason, estimate, fmt::join(group1, ", "));
  }
  return out;
}

}  // namespace

std::vector<TraitSelection> select_methods(const std::vector<ResultRow>& rows,
                                           const std::map<std::string, std::string>& cluster_of,
                                           const SelectOptions& o) {
  if (o.traits.empty()) fail_usage("select: no trait given");
  std::vector<TraitSelection> out;
  for (Trait t : o.traits) {
    const LossTable table = loss_table(rows, t, cluster_of);
    if (table.methods.empty())
      fail_usage(fmt::format("select: no method produced {} on these samples (traitbench list methods says which "
                             "methods measure it, and at which level)",
                             trait_id(t)));
    out.push_back(decide(t, table, o));
  }
  return out;
}

const SelectPair* find_pair(const TraitSelection& s, const std::string& x, const std::string& y) {
  for (const auto& p : s.pairs)
    if ((p.a == x && p.b == y) || (p.a == y && p.b == x)) return &p;
  return nullptr;
}

std::map<Trait, double> parse_rope(const std::string& text, const std::vector<Trait>& traits) {
  std::string value = text;
  std::optional<Trait> only;
  if (const auto eq = text.find('='); eq != std::string::npos) {
    only = parse_trait(text.substr(0, eq));
    if (std::find(traits.begin(), traits.end(), *only) == traits.end())
      fail_usage(fmt::format("--rope {}: {} is not one of the selected traits (--trait)", text, trait_id(*only)));
    value = text.substr(eq + 1);
  }
  std::size_t split = 0;
  while (split < value.size() && (std::isdigit(static_cast<unsigned char>(value[split])) || value[split] == '.' ||
                                  value[split] == 'e' || value[split] == 'E' || value[split] == '+' || value[split] == '-'))
    ++split;
  // "1e" would eat the exponent's letter of nothing: step back over a trailing e.
  while (split > 0 && (value[split - 1] == 'e' || value[split - 1] == 'E')) --split;
  std::string number = value.substr(0, split), unit = value.substr(split);
  while (!unit.empty() && unit.front() == ' ') unit.erase(unit.begin());
  std::string known;
  for (const auto& u : unit_table())
    if (u.name != "pct") known += (known.empty() ? "" : ", ") + std::string(u.name);
  double v = kNaN;
  if (!parse_double(number, v) || !std::isfinite(v) || v < 0)
    fail_usage(fmt::format("--rope {}: expected a number >= 0 and a unit, e.g. 1mm, 0.5cm2, 1deg", text));
  const UnitInfo* u = find_unit(unit);
  if (unit.empty() || !u || u->name == "pct")
    fail_usage(fmt::format("--rope {}: {} (a ROPE is in the trait's unit; known: {})", text,
                           unit.empty() ? "the unit is missing" : "unknown unit '" + unit + "'", known));
  std::map<Trait, double> out;
  for (Trait t : traits) {
    if (only && t != *only) continue;
    if (length_power(trait_info(t).quantity) == u->length_power) out[t] = v * u->si_per_unit;
    else if (only)
      fail_usage(fmt::format("--rope {}: {} does not measure {} (its unit is {})", text, u->name, trait_id(t),
                             si_unit(trait_info(t).quantity)));
  }
  if (out.empty()) {
    std::string units;
    for (Trait t : traits) units += (units.empty() ? "" : ", ") + fmt::format("{} in {}", trait_id(t), si_unit(trait_info(t).quantity));
    fail_usage(fmt::format("--rope {}: {} fits none of the selected traits ({})", text, u->name, units));
  }
  return out;
}

std::string selection_json(const std::vector<TraitSelection>& selections) {
  const auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& s : selections) {
    nlohmann::json o;
    o["trait"] = std::string(trait_id(s.trait));
    o["unit"] = std::string(si_unit(trait_info(s.trait).quantity));
    o["rope"] = num(s.rope);
    nlohmann::json ranking = nlohmann::json::array();
    for (const auto& r : s.ranking)
      ranking.push_back({{"method", r.method},
                         {"rank", r.rank},
                         {"group", r.group},
                         {"n", r.n},
                         {"n_failed", r.n_failed},
                         {"mae", num(r.mae)},
                         {"mape", num(r.mape)},
                         {"seconds_median", num(r.seconds_median)}});
    o["ranking"] = ranking;
    nlohmann::json pairs = nlohmann::json::array();
    for (const auto& p : s.pairs)
      pairs.push_back({{"a", p.a},
                       {"b", p.b},
                       {"n", p.n},
                       {"delta", num(p.delta)},
                       {"ci_low", num(p.ci_low)},
                       {"ci_high", num(p.ci_high)},
                       {"p", num(p.p)},
                       {"p_adjusted", num(p.p_adjusted)},
                       {"verdict", p.verdict}});
    o["pairs"] = pairs;
    o["decided"] = s.decided;
    o["advice"] = s.advice;
    arr.push_back(std::move(o));
  }
  return arr.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string selection_text(const std::vector<TraitSelection>& selections) {
  std::string s;
  for (const auto& sel : selections) {
    const DisplayUnit u = display_unit(sel.trait);
    s += fmt::format("{}: {} scored samples in {} clusters, ROPE ±{} {}\n", trait_id(sel.trait), sel.scored,
                     sel.clusters, show(sel.rope, u), u.name);
    std::size_t width = 6;
    for (const auto& r : sel.ranking) width = std::max(width, r.method.size());
    s += fmt::format("  {:>4} {:>5}  {:<{}} {:>5} {:>6} {:>10} {:>7} {:>10}\n", "rank", "group", "method", width, "n",
                     "failed", fmt::format("MAE {}", u.name), "MAPE %", "ms/sample");
    for (const auto& r : sel.ranking)
      s += fmt::format("  {:>4} {:>5}  {:<{}} {:>5} {:>6} {:>10} {:>7} {:>10}\n", r.rank, r.group, r.method, width, r.n,
                       r.n_failed, show(r.mae, u), format_significant(r.mape, 3),
                       show_ms(r.seconds_median));
    s += "  " + std::string(sel.decided ? "decided: " : "undecided: ") + sel.advice + "\n\n";
  }
  return s;
}

std::string selection_markdown(const std::vector<TraitSelection>& selections, const std::vector<std::string>& context,
                               const std::vector<std::string>& plot_files, const SelectOptions& o) {
  std::string s = "# traitbench select\n\n";
  for (const auto& c : context) s += "- " + c + "\n";
  s += "\n## Summary\n\n| trait | decided | advice |\n| --- | --- | --- |\n";
  for (const auto& sel : selections)
    s += fmt::format("| {} | {} | {} |\n", trait_id(sel.trait), sel.decided ? "yes" : "no", sel.advice);
  s += fmt::format(R"(
## Definitions

- **Loss**: the absolute error |estimate − truth| of one sample, in the trait's unit (SI inside, shown in display units here).
- **Scored samples**: those whose truth is known and that at least one compared method measured. A sample no method measured is counted (below) but decides nothing.
- **Failure**: a scored sample on which a method produced no value (it declined the data, threw, or the sample could not be read). A method's failures are `failed` in the ranking.
- **Clusters**: samples that are not independent (the leaves of one plant) form one cluster; every interval and test resamples or counts clusters, never their members. How clusters were formed here is stated above.
- **Paired difference** of a pair (a, b): d = loss(a) − loss(b) on the scored samples both measured; **delta** its mean (negative: a is closer to the truth).
- **Interval**: cluster bootstrap, {} resamples, {:.0f} % percentile interval of delta (with few clusters, under about 10, a percentile interval is too narrow: `a_better` also needs the test, but `equivalent` rests on the interval alone, so read it with the number of clusters); the resample of a cluster takes all its samples, and a resample's statistic is the mean of d over them. All pairs of a trait are resampled with the same seeded cluster indices (common random numbers), so two methods with identical losses get identical intervals. Seed: derived from --seed and the trait id.
- **Test**: two-sided Wilcoxon signed-rank test on the cluster means of d (zero differences dropped; exact null distribution up to 50 untied differences, else the normal approximation with the tie correction); **p_adjusted**: Holm's step-down correction over all pairs of the trait.
- **ROPE** (region of practical equivalence): a difference of losses smaller than it does not matter in practice. Its value and basis per trait are given below; the default is the trait's `negligible` (`traitbench list traits`), `--rope` overrides it.
- **Accuracy verdict**: `equivalent` when the whole interval lies within ± ROPE; `a_better` when the interval lies below 0 and p_adjusted < {}; `b_better` mirrored; `undecided` otherwise (also when fewer than 2 clusters were measured by both).
- **Failures in the verdict**: per cluster, which of the two methods failed on more of its samples; McNemar's exact test (two-sided binomial at ½) on the clusters where they differ, Holm-corrected over the pairs. When that corrected p < {}, the method failing less is better, whatever its accuracy. Otherwise, when the two failed on different numbers of samples, the method failing more is never called better or equivalent: its advantage may come from the samples it skipped, so that verdict becomes `undecided`.
- **Ranking**: by the mean loss over all scored samples with each failure charged the largest loss any compared method made on that sample (so skipping a hard sample never lowers a method's score), ties by fewer failures, then id; then reordered so that no method ranks above one its verdict calls better. MAE and MAPE in the table are over each method's own measured samples.
- **Groups**: in rank order, a method joins the current group when its verdict against the group's first method is not `a_better`/`b_better`, else it starts the next group. Group 1 holds the methods the data does not separate from the first. The diagram's bars join runs of consecutive ranks with no such verdict among them (as in a critical-difference diagram).
- **Decided**: methods `equivalent` to rank 1 are interchangeable with it; the **runner-up** is the best-ranked method that is not. The trait is decided when the verdict of rank 1 against the runner-up is not `undecided` (or every method is equivalent to rank 1). When it is undecided, the **sample size** is estimated from the observed mean m and standard deviation s of the two methods' cluster-mean differences, at {:.0f} % power: to tell them apart, the clusters a paired z-test at level α = {} / (number of pairs) would need (Holm's first step; n = ((z₁₋α/₂ + z_power) s / |m|)²), and at least the smallest n at which an exact Wilcoxon test can reach that level (2 / 2ⁿ < α); to show them equivalent within ± ROPE, the clusters two one-sided z-tests at (1 − {}) / 2 would need (n = ((z₁₋α + z_power) s / (ROPE − |m|))²). The smaller of the two, minus the clusters there are (at least 1). It is an estimate from few clusters: treat it as the order of magnitude.
- **Runtime**: the median wall time of a method's calls on the scored samples, loading excluded (shown in ms; seconds in `--json`).
)",
                   o.resamples, 100.0 * o.level, o.alpha, o.alpha, 100.0 * o.power, o.alpha, o.level);
  for (std::size_t i = 0; i < selections.size(); ++i) {
    const auto& sel = selections[i];
    const DisplayUnit u = display_unit(sel.trait);
    s += fmt::format("\n## {}\n\n", trait_id(sel.trait));
    s += fmt::format("{} scored samples in {} clusters; {} sample(s) with truth that no method measured. ROPE ±{} {} "
                     "({}).\n\n",
                     sel.scored, sel.clusters, sel.failed_by_all, show(sel.rope, u), u.name, sel.rope_basis);
    s += fmt::format("**{}** {}\n\n", sel.decided ? "Decided." : "Undecided.", sel.advice);
    if (i < plot_files.size() && !plot_files[i].empty()) s += fmt::format("![{}]({})\n\n", trait_id(sel.trait), plot_files[i]);
    s += fmt::format("| rank | group | method | n | failed | MAE ({0}) | MAPE (%) | score ({0}) | ms per sample |\n"
                     "| ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n",
                     u.name);
    for (const auto& r : sel.ranking)
      s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", r.rank, r.group, r.method, r.n, r.n_failed,
                       show(r.mae, u), format_significant(r.mape, 3), show(r.charged_loss, u),
                       show_ms(r.seconds_median));
    s += "\n*score*: the ranking's key, the mean loss with each failure charged the sample's worst loss.\n\n";
    if (!sel.pairs.empty()) {
      s += fmt::format("| a | b | n | clusters | delta ({0}) | 95 % interval ({0}) | p | p Holm | failed a / b | "
                       "failures p Holm | verdict | why |\n| --- | --- | ---: | ---: | ---: | --- | ---: | ---: | --- "
                       "| ---: | --- | --- |\n",
                       u.name);
      for (const auto& p : sel.pairs)
        s += fmt::format("| {} | {} | {} | {} | {} | [{}, {}] | {} | {} | {} / {} | {} | `{}` | {} |\n", p.a, p.b, p.n,
                         p.clusters, show(p.delta, u), show(p.ci_low, u), show(p.ci_high, u),
                         format_significant(p.p, 2), format_significant(p.p_adjusted, 2), p.failed_a, p.failed_b,
                         format_significant(p.p_failures_adjusted, 2), p.verdict, p.reason);
      s += "\n";
    }
  }
  return s;
}

std::string selection_png(const TraitSelection& sel) {
  const DisplayUnit u = display_unit(sel.trait);
  CdDiagramSpec spec;
  spec.title = fmt::format("{}: ranking on {} samples, {} clusters ({})", trait_id(sel.trait), sel.scored, sel.clusters,
                           sel.decided ? "decided" : "rank 1 vs the best of the rest undecided");
  spec.axis_label = fmt::format("mean |error|, {} (a failure counts as the sample's worst error)", u.ascii);
  for (const auto& r : sel.ranking) {
    std::string label = fmt::format("{}  {} {}  {} ms", r.method, format_significant(r.charged_loss * u.per_si, 3),
                                    u.ascii, show_ms(r.seconds_median));
    if (r.n_failed > 0) label += fmt::format("  failed {}/{}", r.n_failed, r.n + r.n_failed);
    spec.methods.push_back({label, r.charged_loss * u.per_si});
  }
  spec.bars = sel.bars;
  spec.rope = sel.rope * u.per_si;
  spec.rope_label = fmt::format("ROPE {} {}", format_significant(sel.rope * u.per_si, 3), u.ascii);
  return cd_diagram_png(spec);
}

}  // namespace tb
