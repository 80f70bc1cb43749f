#include "harness/twin.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/format.hpp"
#include "harness/paired_stats.hpp"

namespace tb {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const SelectRank* rank_of(const TraitSelection& s, const std::string& method) {
  for (const auto& r : s.ranking)
    if (r.method == method) return &r;
  return nullptr;
}

// The verdict of x against y on one side, oriented so that a_better means x
// is better; "" when the side has no such pair.
std::string oriented(const TraitSelection& s, const std::string& x, const std::string& y) {
  const SelectPair* p = find_pair(s, x, y);
  if (!p) return "";
  if (p->a == x) return p->verdict;
  if (p->verdict == "a_better") return "b_better";
  if (p->verdict == "b_better") return "a_better";
  return p->verdict;
}

// Mean signed error and mean signed relative error (%) of a method's
// measured rows of a trait with truth.
std::pair<double, double> signed_errors(const std::vector<ResultRow>& rows, const std::string& method, Trait trait) {
  double sum = 0.0, rel = 0.0;
  std::size_t n = 0, n_rel = 0;
  for (const auto& r : rows) {
    if (r.method != method || r.trait != trait || !r.ok || !r.estimate || !r.truth) continue;
    sum += *r.estimate - *r.truth;
    ++n;
    if (*r.truth != 0.0) {
      rel += 100.0 * (*r.estimate - *r.truth) / std::abs(*r.truth);
      ++n_rel;
    }
  }
  return {n ? sum / static_cast<double>(n) : kNaN, n_rel ? rel / static_cast<double>(n_rel) : kNaN};
}

std::string show(double si, const DisplayUnit& u) { return format_significant(si * u.per_si + 0.0, 3); }
std::string show_pct(double v) { return format_significant(v + 0.0, 3); }
std::string show_rank(int r) { return r > 0 ? std::to_string(r) : "–"; }

}  // namespace

std::vector<TwinTrait> compare_twin(const std::vector<TraitSelection>& real, const std::vector<ResultRow>& real_rows,
                                    const std::vector<TraitSelection>& synthetic,
                                    const std::vector<ResultRow>& synthetic_rows) {
  std::vector<TwinTrait> out;
  for (const auto& r : real) {
    const auto s_it = std::find_if(synthetic.begin(), synthetic.end(),
                                   [&](const TraitSelection& s) { return s.trait == r.trait; });
    if (s_it == synthetic.end())
      fail_usage(fmt::format("twin: trait {} was selected on the real data but not on the synthetic twin",
                             trait_id(r.trait)));
    const TraitSelection& s = *s_it;
    TwinTrait t;
    t.trait = r.trait;
    t.scored_real = r.scored;
    t.scored_synthetic = s.scored;
    t.clusters_real = r.clusters;
    t.clusters_synthetic = s.clusters;
    t.decided_real = r.decided;
    t.decided_synthetic = s.decided;

    const auto fill = [&](const std::string& id) {
      TwinMethod m;
      m.method = id;
      const SelectRank* a = rank_of(r, id);
      const SelectRank* b = rank_of(s, id);
      if (a) {
        m.rank_real = a->rank, m.group_real = a->group, m.n_real = a->n, m.failed_real = a->n_failed;
        m.mae_real = a->mae, m.mape_real = a->mape;
      }
      if (b) {
        m.rank_synthetic = b->rank, m.group_synthetic = b->group, m.n_synthetic = b->n;
        m.failed_synthetic = b->n_failed, m.mae_synthetic = b->mae, m.mape_synthetic = b->mape;
      }
      std::tie(m.bias_real, m.signed_real) = signed_errors(real_rows, id, r.trait);
      std::tie(m.bias_synthetic, m.signed_synthetic) = signed_errors(synthetic_rows, id, r.trait);
      if (!a) m.mae_real = m.mape_real = kNaN;
      if (!b) m.mae_synthetic = m.mape_synthetic = kNaN;
      return m;
    };
    // Common methods in real rank order; then those of one side only.
    std::vector<std::string> common;
    for (const auto& x : r.ranking)
      if (rank_of(s, x.method)) common.push_back(x.method);
    for (const auto& id : common) t.methods.push_back(fill(id));
    for (const auto& x : r.ranking)
      if (!rank_of(s, x.method)) t.methods.push_back(fill(x.method));
    for (const auto& x : s.ranking)
      if (!rank_of(r, x.method)) t.methods.push_back(fill(x.method));
    t.common = common.size();

    // Rank positions among the common methods only (1..k on each side).
    std::vector<double> real_pos, synth_pos;
    for (std::size_t i = 0; i < common.size(); ++i) {
      real_pos.push_back(static_cast<double>(i + 1));
      synth_pos.push_back(static_cast<double>(rank_of(s, common[i])->rank));
    }
    t.tau = common.size() >= 2 ? kendall_tau_b(real_pos, synth_pos) : kNaN;
    t.tau_p = common.size() >= 2 ? kendall_tau_exact_p(real_pos, synth_pos) : kNaN;
    if (!r.ranking.empty() && !s.ranking.empty()) {
      const std::string& best = r.ranking.front().method;
      t.same_best = s.ranking.front().method == best;
      const SelectRank* b = rank_of(s, best);
      t.best_in_synthetic_group1 = b && b->group == 1;
    }
    for (std::size_t i = 0; i < common.size(); ++i)
      for (std::size_t j = i + 1; j < common.size(); ++j) {
        TwinPair p{common[i], common[j], oriented(r, common[i], common[j]), oriented(s, common[i], common[j]), ""};
        const bool opposite = (p.verdict_real == "a_better" && p.verdict_synthetic == "b_better") ||
                              (p.verdict_real == "b_better" && p.verdict_synthetic == "a_better");
        const bool same = p.verdict_real == p.verdict_synthetic;
        const bool undecided = same && p.verdict_real == "undecided";
        p.agreement = undecided ? "both_undecided" : same ? "agree" : opposite ? "contradict" : "differ";
        (undecided ? t.both_undecided : same ? t.agree : opposite ? t.contradict : t.differ) += 1;
        t.pairs.push_back(std::move(p));
      }
    out.push_back(std::move(t));
  }
  for (const auto& s : synthetic)
    if (std::none_of(real.begin(), real.end(), [&](const TraitSelection& r) { return r.trait == s.trait; }))
      fail_usage(fmt::format("twin: trait {} was selected on the synthetic twin but not on the real data",
                             trait_id(s.trait)));
  return out;
}

std::string twin_markdown(const std::vector<TwinTrait>& traits, const std::vector<std::string>& context) {
  std::string s = "# traitbench twin: does the synthetic twin predict the real ranking?\n\n";
  for (const auto& c : context) s += "- " + c + "\n";
  s += R"(
## Definitions

- Each side is a `traitbench select` run (its own `select.md` holds the ranking, the pair tests and their definitions): `real/` on the real dataset, `synthetic/` on the crop file's samples, with the same methods, seed and ROPE.
- **Common methods**: ranked on both sides. A method that measured nothing on one side is listed below the common ones and left out of the comparison.
- **Rank agreement**: Kendall's τ-b between the two sides' rank positions of the common methods (1 = identical order, −1 = reversed, 0 = unrelated), with its exact two-sided p-value under independence (the share of all orderings at least as extreme). With few methods, even a perfect τ is weak evidence: with 4 methods the smallest possible p is 1/12.
- **Best**: whether the real data's rank 1 is the twin's rank 1, and whether it is in the twin's group 1 (the methods the twin's data does not separate from its best).
- **Error gap**: real minus synthetic, per method: MAE and MAPE over each side's own measured samples, and the signed bias (mean estimate − truth) and mean signed relative error, so that a twin whose errors run the other way is visible even where the MAPE looks alike.
- **Pair verdicts**: for every pair of common methods, each side's `select` verdict, oriented the same way (a is the method ranked higher on the real data): `agree` (the same decided verdict: both say a is better, or b, or both say equivalent), `both_undecided` (neither side's data decides the pair: they agree on nothing), `contradict` (one side says a is better, the other b), `differ` (any other mismatch, such as decided on one side only). With few clusters on a side most pairs are `undecided` there (with 4 clusters no exact Wilcoxon test reaches p < 0.125), so only the decided pairs test the twin.
)";
  for (const auto& t : traits) {
    const DisplayUnit u = display_unit(t.trait);
    s += fmt::format("\n## {}\n\n", trait_id(t.trait));
    s += fmt::format("Real: {} scored samples in {} clusters, {}. Synthetic: {} scored samples in {} clusters, {}.\n\n",
                     t.scored_real, t.clusters_real, t.decided_real ? "decided" : "undecided", t.scored_synthetic,
                     t.clusters_synthetic, t.decided_synthetic ? "decided" : "undecided");
    s += fmt::format(
        "Kendall τ-b over {} common methods: **{}** (exact p = {}). Real best {} the twin's best; {} in the twin's "
        "group 1. Pair verdicts (of {}): {} agree, {} undecided on both sides, {} contradict, {} differ.\n\n",
        t.common, format_significant(t.tau, 3), format_significant(t.tau_p, 2),
        t.same_best ? "is" : "is not", t.best_in_synthetic_group1 ? "it is" : "it is not", t.pairs.size(), t.agree,
        t.both_undecided, t.contradict, t.differ);
    s += fmt::format(
        "| method | rank real | rank synthetic | n real / synthetic | failed real / synthetic | MAE real ({0}) | MAE "
        "synthetic ({0}) | MAE real − synthetic ({0}) | MAPE real (%) | MAPE synthetic (%) | MAPE real − synthetic "
        "| bias real ({0}) | bias synthetic ({0}) | signed % real | signed % synthetic |\n"
        "| --- | ---: | ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n",
        u.name);
    for (const auto& m : t.methods)
      s += fmt::format("| {} | {} | {} | {} / {} | {} / {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                       m.method, show_rank(m.rank_real), show_rank(m.rank_synthetic), m.n_real, m.n_synthetic,
                       m.failed_real, m.failed_synthetic, show(m.mae_real, u), show(m.mae_synthetic, u),
                       show(m.mae_real - m.mae_synthetic, u), show_pct(m.mape_real), show_pct(m.mape_synthetic),
                       show_pct(m.mape_real - m.mape_synthetic), show(m.bias_real, u), show(m.bias_synthetic, u),
                       show_pct(m.signed_real), show_pct(m.signed_synthetic));
    if (!t.pairs.empty()) {
      s += "\n| a | b | verdict real | verdict synthetic | agreement |\n| --- | --- | --- | --- | --- |\n";
      for (const auto& p : t.pairs)
        s += fmt::format("| {} | {} | `{}` | `{}` | {} |\n", p.a, p.b, p.verdict_real, p.verdict_synthetic,
                         p.agreement);
    }
  }
  return s;
}

std::string twin_json(const std::vector<TwinTrait>& traits) {
  const auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& t : traits) {
    nlohmann::json o;
    o["trait"] = trait_id(t.trait);
    o["common_methods"] = t.common;
    o["kendall_tau_b"] = num(t.tau);
    o["kendall_p_exact"] = num(t.tau_p);
    o["same_best"] = t.same_best;
    o["best_in_synthetic_group1"] = t.best_in_synthetic_group1;
    o["real"] = {{"scored", t.scored_real}, {"clusters", t.clusters_real}, {"decided", t.decided_real}};
    o["synthetic"] = {{"scored", t.scored_synthetic}, {"clusters", t.clusters_synthetic}, {"decided", t.decided_synthetic}};
    o["pairs_agree"] = t.agree;
    o["pairs_both_undecided"] = t.both_undecided;
    o["pairs_contradict"] = t.contradict;
    o["pairs_differ"] = t.differ;
    nlohmann::json ms = nlohmann::json::array();
    for (const auto& m : t.methods) {
      const auto side = [&](int rank, int group, std::size_t n, std::size_t failed, double mae, double mape,
                            double bias, double signed_pct) {
        return nlohmann::json{{"rank", rank > 0 ? nlohmann::json(rank) : nlohmann::json()},
                              {"group", group > 0 ? nlohmann::json(group) : nlohmann::json()},
                              {"n", n}, {"n_failed", failed}, {"mae", num(mae)}, {"mape", num(mape)},
                              {"bias", num(bias)}, {"signed_relative_error", num(signed_pct)}};
      };
      ms.push_back({{"method", m.method},
                    {"real", side(m.rank_real, m.group_real, m.n_real, m.failed_real, m.mae_real, m.mape_real,
                                  m.bias_real, m.signed_real)},
                    {"synthetic", side(m.rank_synthetic, m.group_synthetic, m.n_synthetic, m.failed_synthetic,
                                       m.mae_synthetic, m.mape_synthetic, m.bias_synthetic, m.signed_synthetic)},
                    {"mae_real_minus_synthetic", num(m.mae_real - m.mae_synthetic)},
                    {"mape_real_minus_synthetic", num(m.mape_real - m.mape_synthetic)}});
    }
    o["methods"] = ms;
    nlohmann::json ps = nlohmann::json::array();
    for (const auto& p : t.pairs)
      ps.push_back({{"a", p.a}, {"b", p.b}, {"verdict_real", p.verdict_real},
                    {"verdict_synthetic", p.verdict_synthetic}, {"agreement", p.agreement}});
    o["pairs"] = ps;
    arr.push_back(std::move(o));
  }
  return arr.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string twin_text(const std::vector<TwinTrait>& traits) {
  std::string s;
  for (const auto& t : traits) {
    s += fmt::format("{}: Kendall tau-b {} over {} common methods (exact p {}); real best {} the twin's best{}; "
                     "pairs: {} agree, {} undecided on both sides, {} contradict, {} differ\n",
                     trait_id(t.trait), format_significant(t.tau, 3), t.common, format_significant(t.tau_p, 2),
                     t.same_best ? "is" : "is not",
                     t.same_best ? "" : (t.best_in_synthetic_group1 ? " (but in its group 1)" : " (nor in its group 1)"),
                     t.agree, t.both_undecided, t.contradict, t.differ);
    for (const auto& m : t.methods)
      s += fmt::format("  {:<28} rank {} / {}  MAPE {} / {} %\n", m.method, show_rank(m.rank_real),
                       show_rank(m.rank_synthetic), show_pct(m.mape_real), show_pct(m.mape_synthetic));
  }
  return s;
}

}  // namespace tb
