#include "harness/paired_stats.hpp"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "core/error.hpp"
#include "core/random.hpp"

namespace tb {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double z_quantile(double p) { return boost::math::quantile(boost::math::normal(), p); }

// Percentile of a sorted sample by linear interpolation between order
// statistics (type 7, numpy's default), as harness/metrics.cpp does.
double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return kNaN;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

std::vector<int> cluster_ids(std::span<const std::string> labels) {
  std::map<std::string, int> ids;
  std::vector<int> out;
  out.reserve(labels.size());
  if (labels.size() > 1 && !labels.front().empty() &&
      std::all_of(labels.begin(), labels.end(), [&](const std::string& l) { return l == labels.front(); })) {
    for (std::size_t i = 0; i < labels.size(); ++i) out.push_back(static_cast<int>(i));
    return out;
  }
  int next = 0;
  for (const auto& l : labels) {
    if (l.empty()) {
      out.push_back(next++);
      continue;
    }
    auto [it, fresh] = ids.emplace(l, next);
    if (fresh) ++next;
    out.push_back(it->second);
  }
  return out;
}

ResamplePlan::ResamplePlan(std::size_t clusters, int resamples, std::uint64_t seed)
    : clusters_(clusters), resamples_(std::max(0, resamples)) {
  if (resamples < 0) fail_usage("paired bootstrap: resamples must be >= 0");
  draws_.resize(clusters_ * static_cast<std::size_t>(resamples_));
  Rng rng(seed);
  for (auto& d : draws_) d = static_cast<std::uint32_t>(rng.below(clusters_));
}

std::vector<double> cluster_means(std::span<const double> d, std::span<const int> cluster) {
  if (d.size() != cluster.size()) fail_usage("paired statistics: values and clusters differ in length");
  std::map<int, std::pair<double, std::size_t>> acc;
  for (std::size_t i = 0; i < d.size(); ++i) {
    auto& a = acc[cluster[i]];
    a.first += d[i];
    ++a.second;
  }
  std::vector<double> out;
  out.reserve(acc.size());
  for (const auto& [id, a] : acc) out.push_back(a.first / static_cast<double>(a.second));
  return out;
}

PairedInterval paired_bootstrap(std::span<const double> d, std::span<const int> cluster, const ResamplePlan& plan,
                                double level) {
  if (d.size() != cluster.size()) fail_usage("paired bootstrap: values and clusters differ in length");
  if (!(level > 0.0 && level < 1.0)) fail_usage("paired bootstrap: level must be in (0, 1)");
  PairedInterval out;
  out.n = d.size();
  out.low = out.high = kNaN;
  out.mean = kNaN;
  if (d.empty()) return out;
  // Per cluster id of the plan: sum and count of the units present.
  std::vector<double> sum(plan.clusters(), 0.0);
  std::vector<std::size_t> count(plan.clusters(), 0);
  for (std::size_t i = 0; i < d.size(); ++i) {
    const int c = cluster[i];
    if (c < 0 || static_cast<std::size_t>(c) >= plan.clusters())
      fail_usage("paired bootstrap: a cluster id is outside the resample plan");
    sum[static_cast<std::size_t>(c)] += d[i];
    ++count[static_cast<std::size_t>(c)];
  }
  double total = 0.0;
  for (double v : d) total += v;
  out.mean = total / static_cast<double>(d.size());
  for (auto n : count) out.clusters += n > 0;
  if (out.clusters < 2 || plan.resamples() == 0) return out;
  std::vector<double> stats;
  stats.reserve(static_cast<std::size_t>(plan.resamples()));
  for (int b = 0; b < plan.resamples(); ++b) {
    double s = 0.0;
    std::size_t n = 0;
    for (std::size_t j = 0; j < plan.clusters(); ++j) {
      const auto c = plan.draw(b, j);
      s += sum[c];
      n += count[c];
    }
    if (n > 0) stats.push_back(s / static_cast<double>(n));
  }
  std::sort(stats.begin(), stats.end());
  const double alpha = 1.0 - level;
  out.low = percentile(stats, alpha / 2.0);
  out.high = percentile(stats, 1.0 - alpha / 2.0);
  return out;
}

WilcoxonResult wilcoxon_signed_rank(std::span<const double> d) {
  WilcoxonResult r;
  std::vector<double> nz;
  for (double v : d)
    if (v != 0.0 && std::isfinite(v)) nz.push_back(v);
  r.n = nz.size();
  if (r.n == 0) return r;
  // Average ranks of |d|.
  std::vector<std::size_t> order(r.n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return std::abs(nz[a]) < std::abs(nz[b]); });
  std::vector<double> rank(r.n);
  bool ties = false;
  double tie_term = 0.0;  // sum of t (t^2 - 1) over tie groups
  for (std::size_t i = 0; i < r.n;) {
    std::size_t j = i;
    while (j + 1 < r.n && std::abs(nz[order[j + 1]]) == std::abs(nz[order[i]])) ++j;
    const double avg = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = avg;
    const double t = static_cast<double>(j - i + 1);
    if (t > 1) {
      ties = true;
      tie_term += t * (t * t - 1.0);
    }
    i = j + 1;
  }
  double w_minus = 0.0;
  for (std::size_t i = 0; i < r.n; ++i) (nz[i] > 0 ? r.w_plus : w_minus) += rank[i];
  r.statistic = std::min(r.w_plus, w_minus);
  const double n = static_cast<double>(r.n);
  if (r.n <= 50 && !ties && nz.size() == d.size()) {
    // Exact: counts of subsets of {1..n} by their sum (a DP; exact in
    // doubles up to 2^53, and 2^50 is the most there can be).
    r.exact = true;
    const auto max_sum = static_cast<std::size_t>(r.n * (r.n + 1) / 2);
    std::vector<double> cnt(max_sum + 1, 0.0);
    cnt[0] = 1.0;
    for (std::size_t k = 1; k <= r.n; ++k)
      for (std::size_t s = max_sum; s >= k; --s) cnt[s] += cnt[s - k];
    const double all = std::ldexp(1.0, static_cast<int>(r.n));
    const auto wp = static_cast<std::size_t>(std::llround(r.w_plus));
    if (2 * wp == max_sum) {
      r.p = 1.0;
    } else {
      double less = 0.0, greater = 0.0;
      for (std::size_t s = 0; s <= wp; ++s) less += cnt[s];
      for (std::size_t s = wp; s <= max_sum; ++s) greater += cnt[s];
      r.p = std::min(1.0, 2.0 * std::min(less, greater) / all);
    }
    return r;
  }
  const double mn = n * (n + 1.0) / 4.0;
  const double se = std::sqrt((n * (n + 1.0) * (2.0 * n + 1.0) - 0.5 * tie_term) / 24.0);
  if (!(se > 0.0)) return r;
  const double z = (r.statistic - mn) / se;
  r.p = std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(boost::math::normal(), std::abs(z))));
  return r;
}

std::vector<double> holm_adjust(std::span<const double> p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> out(m, 1.0);
  double running = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    const double adj = std::min(1.0, static_cast<double>(m - k) * p[order[k]]);
    running = std::max(running, adj);
    out[order[k]] = std::isnan(p[order[k]]) ? kNaN : running;
  }
  return out;
}

McNemarResult mcnemar_exact(const std::vector<bool>& a_failed, const std::vector<bool>& b_failed) {
  if (a_failed.size() != b_failed.size()) fail_usage("mcnemar: the two failure lists differ in length");
  McNemarResult r;
  for (std::size_t i = 0; i < a_failed.size(); ++i) {
    r.only_a_failed += a_failed[i] && !b_failed[i];
    r.only_b_failed += b_failed[i] && !a_failed[i];
  }
  const std::size_t n = r.only_a_failed + r.only_b_failed;
  if (n == 0) return r;
  const auto k = static_cast<double>(std::min(r.only_a_failed, r.only_b_failed));
  const boost::math::binomial bin(static_cast<double>(n), 0.5);
  r.p = std::min(1.0, 2.0 * boost::math::cdf(bin, k));
  return r;
}

double clusters_to_detect(double mean, double sd, double alpha, double power) {
  if (!std::isfinite(mean) || !std::isfinite(sd) || mean == 0.0) return kInf;
  if (sd == 0.0) return 0.0;
  const double z = z_quantile(1.0 - alpha / 2.0) + z_quantile(power);
  return std::pow(z * sd / std::abs(mean), 2);
}

double clusters_for_equivalence(double mean, double sd, double rope, double alpha, double power) {
  if (!std::isfinite(mean) || !std::isfinite(sd) || !(rope > std::abs(mean))) return kInf;
  if (sd == 0.0) return 0.0;
  const double z = z_quantile(1.0 - alpha) + z_quantile(power);
  return std::pow(z * sd / (rope - std::abs(mean)), 2);
}

double kendall_tau_b(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) fail_usage("kendall tau: the two lists differ in length");
  double concordant = 0.0, discordant = 0.0, ties_x = 0.0, ties_y = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const double dx = x[i] - x[j], dy = y[i] - y[j];
      if (dx == 0.0 && dy == 0.0) continue;
      if (dx == 0.0) ties_x += 1.0;
      else if (dy == 0.0) ties_y += 1.0;
      else (dx * dy > 0 ? concordant : discordant) += 1.0;
    }
  const double denom = std::sqrt((concordant + discordant + ties_x) * (concordant + discordant + ties_y));
  return denom > 0.0 ? (concordant - discordant) / denom : kNaN;
}

double kendall_tau_exact_p(std::span<const double> x, std::span<const double> y) {
  const double observed = kendall_tau_b(x, y);
  if (!std::isfinite(observed) || x.size() > 10) return kNaN;
  std::vector<double> perm(y.begin(), y.end());
  std::sort(perm.begin(), perm.end());
  // Every ordering of y's values once (std::next_permutation skips
  // repeated orderings of equal values), weighted by how many of the n!
  // index permutations give it: prod(multiplicity!) each.
  double weight = 1.0;
  for (std::size_t i = 0, run = 1; i < perm.size(); ++i) {
    run = (i > 0 && perm[i] == perm[i - 1]) ? run + 1 : 1;
    weight *= static_cast<double>(run);
  }
  double extreme = 0.0, total = 0.0;
  do {
    total += weight;
    if (std::abs(kendall_tau_b(x, perm)) >= std::abs(observed) - 1e-12) extreme += weight;
  } while (std::next_permutation(perm.begin(), perm.end()));
  return extreme / total;
}

double mean_of(std::span<const double> x) {
  if (x.empty()) return kNaN;
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double sd_of(std::span<const double> x) {
  if (x.size() < 2) return kNaN;
  const double m = mean_of(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

}  // namespace tb
