// Agreement metrics and their bootstrap intervals (see metrics.hpp).
#include "harness/metrics.hpp"

#include <algorithm>
#include <array>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "core/random.hpp"

namespace tb {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Position of each metric in the arrays below: contract order without n
// (mpe, added later, last so that the contract's order holds).
enum Index : std::size_t {
  Bias, Mae, Rmse, Mape, Laa, R2, R2Identity, PearsonR, Slope, Intercept, Ccc, LoaLow, LoaHigh, Mpe,
  kCount
};
using Values = std::array<double, kCount>;

constexpr std::array<MetricInfo, kCount + 1> kInfos{{
    {"n", false, "none", "number of (truth, estimate) pairs", Better::None, kNan},
    {"bias", false, "trait", "mean(estimate - truth)", Better::TowardTarget, 0.0},
    {"mae", false, "trait", "mean(|estimate - truth|)", Better::Lower, 0.0},
    {"rmse", false, "trait", "sqrt(mean((estimate - truth)^2))", Better::Lower, 0.0},
    {"mape", false, "percent", "100 * mean(|estimate - truth| / truth)", Better::Lower, 0.0},
    {"laa", true, "percent", "100 * mean(1 - |estimate - truth| / truth) (leaf area accuracy, mvs-ornamentals)",
     Better::Higher, 100.0},
    {"r2", true, "none", "squared Pearson correlation of estimate and truth (the papers' R^2)", Better::Higher,
     1.0},
    {"r2_identity", true, "none",
     "1 - SS_res/SS_tot, residuals about estimate = truth, SS_tot of truth about its mean", Better::Higher,
     1.0},
    {"pearson_r", true, "none", "Pearson correlation of estimate and truth", Better::Higher, 1.0},
    {"slope", false, "none", "least-squares slope of estimate on truth", Better::TowardTarget, 1.0},
    {"intercept", false, "trait", "least-squares intercept of estimate on truth", Better::TowardTarget, 0.0},
    {"ccc", true, "none",
     "Lin's concordance 2*s_te / (s_t^2 + s_e^2 + (mean_e - mean_t)^2), population moments (Lin 1989)",
     Better::Higher, 1.0},
    {"loa_low", false, "trait", "bias - 1.96 * SD(estimate - truth), sample SD (Bland-Altman)",
     Better::TowardTarget, 0.0},
    {"loa_high", false, "trait", "bias + 1.96 * SD(estimate - truth), sample SD (Bland-Altman)",
     Better::TowardTarget, 0.0},
    {"mpe", false, "percent",
     "100 * mean((estimate - truth) / |truth|), the signed relative error: errors of both signs cancel in it, so it "
     "shows the bias MAPE hides",
     Better::TowardTarget, 0.0},
}};

// `what` is "" for agreement() and the metric name for the point functions.
void check_inputs(std::string_view what, std::span<const double> truth, std::span<const double> estimate) {
  const std::string prefix = what.empty() ? "metrics" : fmt::format("metrics: {}", what);
  if (truth.size() != estimate.size())
    fail_input(fmt::format("{}: truth has {} values, estimate {}", prefix, truth.size(), estimate.size()));
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!std::isfinite(truth[i]))
      fail_input(fmt::format("{}: truth[{}] is {}; metrics need finite values", prefix, i, truth[i]));
    if (!std::isfinite(estimate[i]))
      fail_input(fmt::format("{}: estimate[{}] is {}; metrics need finite values", prefix, i, estimate[i]));
  }
}

bool all_equal(std::span<const double> v) {
  return std::all_of(v.begin(), v.end(), [&](double x) { return x == v.front(); });
}

// Every metric of one sample, in two passes (means, then centred sums) so that
// large offsets do not cancel the variances. Inputs already checked.
Values compute(std::span<const double> truth, std::span<const double> estimate) {
  Values out;
  out.fill(kNan);
  const std::size_t n = truth.size();
  if (n == 0) return out;
  const double nd = static_cast<double>(n);

  double sum_t = 0, sum_e = 0, sum_d = 0, sum_abs = 0, sum_sq = 0, sum_rel = 0, sum_signed = 0;
  bool zero_truth = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = estimate[i] - truth[i];
    sum_t += truth[i];
    sum_e += estimate[i];
    sum_d += d;
    sum_abs += std::abs(d);
    sum_sq += d * d;
    if (truth[i] == 0.0)
      zero_truth = true;
    else {
      sum_rel += std::abs(d) / std::abs(truth[i]);
      sum_signed += d / std::abs(truth[i]);
    }
  }
  const double mean_t = sum_t / nd, mean_e = sum_e / nd, mean_d = sum_d / nd;
  out[Bias] = mean_d;
  out[Mae] = sum_abs / nd;
  out[Rmse] = std::sqrt(sum_sq / nd);
  if (!zero_truth) {
    out[Mape] = 100.0 * sum_rel / nd;
    out[Mpe] = 100.0 * sum_signed / nd;
    out[Laa] = 100.0 * (1.0 - sum_rel / nd);
  }
  if (n < 2) return out;

  double sxx = 0, syy = 0, sxy = 0, sdd = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dt = truth[i] - mean_t, de = estimate[i] - mean_e;
    const double dd = (estimate[i] - truth[i]) - mean_d;
    sxx += dt * dt;
    syy += de * de;
    sxy += dt * de;
    sdd += dd * dd;
  }
  // Exact zero variance is tested on the data, not on the sums: the mean of
  // equal values is not always exactly that value in floating point.
  const bool truth_constant = all_equal(truth), estimate_constant = all_equal(estimate);
  if (truth_constant) sxx = 0;
  if (estimate_constant) syy = 0;
  if (truth_constant || estimate_constant) sxy = 0;

  if (!truth_constant) {
    out[R2Identity] = 1.0 - sum_sq / sxx;
    out[Slope] = sxy / sxx;
    out[Intercept] = mean_e - out[Slope] * mean_t;
    if (!estimate_constant) {
      out[PearsonR] = std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
      out[R2] = out[PearsonR] * out[PearsonR];
    }
  }
  const double ccc_denominator = sxx + syy + nd * (mean_e - mean_t) * (mean_e - mean_t);
  if (ccc_denominator > 0) out[Ccc] = 2.0 * sxy / ccc_denominator;
  const double sd = std::sqrt(sdd / (nd - 1.0));
  out[LoaLow] = mean_d - 1.96 * sd;
  out[LoaHigh] = mean_d + 1.96 * sd;
  return out;
}

double point(Index index, std::span<const double> truth, std::span<const double> estimate) {
  check_inputs(kInfos[index + 1].name, truth, estimate);
  return compute(truth, estimate)[index];
}

// Percentile with linear interpolation between order statistics (R's type 7).
double percentile(const std::vector<double>& sorted, double q) {
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

std::span<const MetricInfo> metric_infos() noexcept { return kInfos; }

const MetricInfo* find_metric(std::string_view name) noexcept {
  for (const auto& info : kInfos)
    if (info.name == name) return &info;
  return nullptr;
}

const MetricValue& Agreement::at(std::string_view name) const {
  if (const auto it = metrics.find(name); it != metrics.end()) return it->second;
  std::string known;
  for (const auto& [key, value] : metrics) known += (known.empty() ? "" : ", ") + key;
  fail_usage(fmt::format("metrics: unknown metric '{}' (known: {})", name, known));
}

Agreement agreement(std::span<const double> truth, std::span<const double> estimate,
                    const BootstrapOptions& options) {
  check_inputs("", truth, estimate);
  if (options.resamples < 0)
    fail_usage(fmt::format("metrics: bootstrap resamples must be >= 0, got {}", options.resamples));
  if (!(options.level > 0.0 && options.level < 1.0))
    fail_usage(fmt::format("metrics: bootstrap level must be in (0, 1), got {}", options.level));

  const std::size_t n = truth.size();
  const Values values = compute(truth, estimate);
  Agreement result;
  result.n = n;
  std::array<Interval, kCount> intervals{};

  if (n >= 2 && options.resamples > 0) {
    std::array<std::vector<double>, kCount> draws;
    for (auto& d : draws) d.reserve(static_cast<std::size_t>(options.resamples));
    std::vector<double> t(n), e(n);
    Rng rng(options.seed);
    for (int r = 0; r < options.resamples; ++r) {
      for (std::size_t i = 0; i < n; ++i) {
        const auto j = static_cast<std::size_t>(rng.below(n));
        t[i] = truth[j];
        e[i] = estimate[j];
      }
      const Values v = compute(t, e);
      for (std::size_t m = 0; m < kCount; ++m)
        if (std::isfinite(v[m])) draws[m].push_back(v[m]);
    }
    const double tail = (1.0 - options.level) / 2.0;
    for (std::size_t m = 0; m < kCount; ++m) {
      if (!std::isfinite(values[m]) || draws[m].empty()) continue;
      std::sort(draws[m].begin(), draws[m].end());
      intervals[m] = {percentile(draws[m], tail), percentile(draws[m], 1.0 - tail)};
    }
  }
  for (std::size_t m = 0; m < kCount; ++m)
    result.metrics.emplace(std::string(kInfos[m + 1].name), MetricValue{values[m], intervals[m]});
  return result;
}

double bias(std::span<const double> t, std::span<const double> e) { return point(Bias, t, e); }
double mae(std::span<const double> t, std::span<const double> e) { return point(Mae, t, e); }
double rmse(std::span<const double> t, std::span<const double> e) { return point(Rmse, t, e); }
double mape(std::span<const double> t, std::span<const double> e) { return point(Mape, t, e); }
double mpe(std::span<const double> t, std::span<const double> e) { return point(Mpe, t, e); }
double laa(std::span<const double> t, std::span<const double> e) { return point(Laa, t, e); }
double r2(std::span<const double> t, std::span<const double> e) { return point(R2, t, e); }
double r2_identity(std::span<const double> t, std::span<const double> e) { return point(R2Identity, t, e); }
double pearson_r(std::span<const double> t, std::span<const double> e) { return point(PearsonR, t, e); }
double slope(std::span<const double> t, std::span<const double> e) { return point(Slope, t, e); }
double intercept(std::span<const double> t, std::span<const double> e) { return point(Intercept, t, e); }
double ccc(std::span<const double> t, std::span<const double> e) { return point(Ccc, t, e); }
double loa_low(std::span<const double> t, std::span<const double> e) { return point(LoaLow, t, e); }
double loa_high(std::span<const double> t, std::span<const double> e) { return point(LoaHigh, t, e); }

double median(std::vector<double> values) {
  if (values.empty()) return kNan;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double pearson_p_value(double r, std::size_t n, bool one_sided) {
  if (!std::isfinite(r) || n < 3) return kNan;
  if (std::abs(r) >= 1.0) return one_sided && r < 0 ? 1.0 : 0.0;
  const double df = static_cast<double>(n - 2);
  const double t = r * std::sqrt(df / (1.0 - r * r));
  const boost::math::students_t dist(df);
  if (one_sided) return boost::math::cdf(boost::math::complement(dist, t));
  return 2.0 * boost::math::cdf(boost::math::complement(dist, std::abs(t)));
}

double pearson_p_value(std::span<const double> truth, std::span<const double> estimate, bool one_sided) {
  check_inputs("pearson_p_value", truth, estimate);
  return pearson_p_value(compute(truth, estimate)[PearsonR], truth.size(), one_sided);
}

}  // namespace tb
