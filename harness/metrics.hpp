// Agreement metrics between a method's estimates and the truth, with seeded
// bootstrap confidence intervals. The metric names are a contract
// (../shared/spec/design.md, "Metrics"): summary.csv/summary.json columns,
// `traitbench compare` and the report all use them.
//
// Conventions: e = estimate - truth for each pair. Every function takes the
// truth first and the estimate second, as two spans of equal length with
// finite values; otherwise it throws tb::Error (Input) whose message starts
// with "metrics:", e.g. "metrics: rmse: truth has 5 values, estimate 4".
// A metric that is undefined for the data is NaN, never an exception:
//   - every metric with n == 0;
//   - r2, r2_identity, pearson_r, slope, intercept, ccc, loa_low, loa_high
//     with n < 2, and the correlations / fits when truth or estimate has zero
//     variance (r2_identity and the fit need variance of truth only);
//   - mape and laa when any truth value is 0 (the relative error is
//     unbounded). They divide by |truth|, which is the contract's
//     100*mean(|e|/truth) for the positive traits measured here.
// Thread safety: all functions are pure; call them from any thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tb {

struct Interval {
  double low = std::numeric_limits<double>::quiet_NaN();
  double high = std::numeric_limits<double>::quiet_NaN();
};

struct MetricValue {
  double value = std::numeric_limits<double>::quiet_NaN();  // NaN when the metric is undefined for the data
  Interval ci95;        // bootstrap percentile interval; NaN when not computed or undefined
};

// Which direction of a metric is better. Toward target: the best value is
// MetricInfo::target (bias 0, slope 1, ...) and distance from it is worse.
enum class Better { Higher, Lower, TowardTarget, None };

struct MetricInfo {
  std::string_view name;        // contract name
  bool higher_is_better;        // true only for Better::Higher
  std::string_view unit_kind;   // "trait" (the trait's unit), "percent", "none"
  std::string_view definition;  // one line, as printed in reports
  Better better;
  double target;                // the ideal value; NaN for n
};

// The 14 metrics in contract order: n, bias, mae, rmse, mape, laa, r2,
// r2_identity, pearson_r, slope, intercept, ccc, loa_low, loa_high.
[[nodiscard]] std::span<const MetricInfo> metric_infos() noexcept;
// nullptr when `name` is not a metric name.
[[nodiscard]] const MetricInfo* find_metric(std::string_view name) noexcept;

struct BootstrapOptions {
  int resamples = 2000;              // resamples of pairs; 0 skips the intervals
  std::uint64_t seed = 20261213;     // seeds std::mt19937_64; same seed, same intervals
  double level = 0.95;               // two-sided coverage, in (0, 1)
};

struct Agreement {
  std::size_t n = 0;
  // Every metric name except "n", in name order.
  std::map<std::string, MetricValue, std::less<>> metrics;

  // Throws tb::Error (Usage) naming the unknown metric and the known ones.
  [[nodiscard]] const MetricValue& at(std::string_view name) const;
};

// All metrics with percentile bootstrap intervals: `resamples` resamples of
// the n (truth, estimate) pairs drawn with replacement (unbiased bounded
// draws from std::mt19937_64, so the intervals are the same with every
// standard library). A resample on which a metric is undefined (e.g. all
// truth values equal) is left out of that metric's interval. With n < 2 the
// intervals are NaN. Throws as described above, and tb::Error (Usage) for
// resamples < 0 or level outside (0, 1).
[[nodiscard]] Agreement agreement(std::span<const double> truth, std::span<const double> estimate,
                                  const BootstrapOptions& options = {});

// Point values, one function per metric (the definitions of metric_infos()).
[[nodiscard]] double bias(std::span<const double> truth, std::span<const double> estimate);
[[nodiscard]] double mae(std::span<const double> truth, std::span<const double> estimate);
[[nodiscard]] double rmse(std::span<const double> truth, std::span<const double> estimate);
[[nodiscard]] double mape(std::span<const double> truth, std::span<const double> estimate);
[[nodiscard]] double mpe(std::span<const double> truth, std::span<const double> estimate);
[[nodiscard]] double laa(std::span<const double> truth, std::span<const double> estimate);
[[nodiscard]] double r2(std::span<const double> truth, std::span<const double> estimate);
[[nodiscard]] double r2_identity(std::span<const double> truth, std::span<const double> estimate);
[[nodiscard]] double pearson_r(std::span<const double> truth, std::span<const double> estimate);
[[nodiscard]] double slope(std::span<const double> truth, std::span<const double> estimate);
[[nodiscard]] double intercept(std::span<const double> truth, std::span<const double> estimate);
[[nodiscard]] double ccc(std::span<const double> truth, std::span<const double> estimate);
[[nodiscard]] double loa_low(std::span<const double> truth, std::span<const double> estimate);
[[nodiscard]] double loa_high(std::span<const double> truth, std::span<const double> estimate);

// The median of `values` (the mean of the middle two for an even count);
// NaN when empty. Not a metric: for times and diagnostics in reports.
[[nodiscard]] double median(std::vector<double> values);

// Not a contract metric: the p-value of the t-test of Pearson's r against 0,
// t = r*sqrt((n-2)/(1-r^2)) with n-2 degrees of freedom, two-sided unless
// `one_sided` (then the upper tail, for H1: r > 0). This is the test corn-tof
// reports in its Table 3. NaN where pearson_r is NaN or n < 3.
[[nodiscard]] double pearson_p_value(std::span<const double> truth, std::span<const double> estimate,
                                     bool one_sided = false);
[[nodiscard]] double pearson_p_value(double r, std::size_t n, bool one_sided = false);

}  // namespace tb
