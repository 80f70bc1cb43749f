#include "harness/audit_engine.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <unordered_map>
#include <utility>

#include "core/error.hpp"
#include "core/parse.hpp"
#include "core/random.hpp"

namespace tb {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------- intervals

Interval abs_of(Interval x) {
  if (x.low >= 0) return x;
  if (x.high <= 0) return {-x.high, -x.low};
  return {0.0, std::max(-x.low, x.high)};
}

// e - t.
Interval difference(Interval e, Interval t) { return {e.low - t.high, e.high - t.low}; }

// 100*|e - t|/denominator over the box, the denominator (t or e) positive:
// on either side of e = t the ratio is monotone in both cells, so its extremes
// are corners, or 0 where the box meets e = t.
Interval relative_error(Interval t, Interval e, bool over_truth) {
  Interval out{kInf, -kInf};
  for (const double tv : {t.low, t.high})
    for (const double ev : {e.low, e.high}) {
      const double g = 100.0 * std::abs(ev - tv) / (over_truth ? tv : ev);
      out.low = std::min(out.low, g);
      out.high = std::max(out.high, g);
    }
  if (e.low <= t.high && t.low <= e.high) out.low = 0.0;
  return out;
}

// ------------------------------------------------------------ aggregates

double aggregate(Aggregate how, const std::vector<double>& terms, const std::vector<std::size_t>& groups) {
  const auto mean = [](auto first, auto last) {
    double s = 0;
    for (auto it = first; it != last; ++it) s += *it;
    return s / static_cast<double>(last - first);
  };
  switch (how) {
    case Aggregate::Mean: return mean(terms.begin(), terms.end());
    case Aggregate::Max: return *std::max_element(terms.begin(), terms.end());
    case Aggregate::AbsOfMean: return std::abs(mean(terms.begin(), terms.end()));
    case Aggregate::MeanOfGroupMeans:
    case Aggregate::MaxOfGroupMeans: {
      double sum = 0, max = -kInf;
      auto first = terms.begin();
      for (const std::size_t size : groups) {
        const double m = mean(first, first + static_cast<std::ptrdiff_t>(size));
        sum += m;
        max = std::max(max, m);
        first += static_cast<std::ptrdiff_t>(size);
      }
      return how == Aggregate::MaxOfGroupMeans ? max : sum / static_cast<double>(groups.size());
    }
  }
  return kNan;
}

// Minimises sign*f by coordinate descent over a grid of five points per cell
// (the ends, the middle and the quarter points of its rounding interval).
double descend(const std::function<double(std::span<const double>)>& f, std::vector<double> x,
               std::span<const RoundedCell> cells, double sign) {
  double best = sign * f(x);
  for (int sweep = 0; sweep < 50; ++sweep) {
    bool improved = false;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double keep = x[i];
      double best_here = keep;
      for (const double step : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
        x[i] = cells[i].value + step * cells[i].half_unit;
        const double y = sign * f(x);
        if (std::isfinite(y) && y < best - 1e-15 * std::max(1.0, std::abs(best))) {
          best = y;
          best_here = x[i];
          improved = true;
        }
      }
      x[i] = best_here;
    }
    if (!improved) break;
  }
  return sign * best;
}

struct Extremes {
  double low = kInf, high = -kInf;
  std::vector<double> at_low, at_high;
  void add(double y, std::span<const double> x) {
    if (!std::isfinite(y)) return;
    if (y < low) {
      low = y;
      at_low.assign(x.begin(), x.end());
    }
    if (y > high) {
      high = y;
      at_high.assign(x.begin(), x.end());
    }
  }
};

// Widens `found` (the extremes of the Monte Carlo draws) by the corners of the
// box and a descent from the best points.
Interval search_range(const std::function<double(std::span<const double>)>& f, std::span<const RoundedCell> cells,
                      Extremes found, Rng& rng) {
  const std::size_t k = cells.size();
  std::vector<double> x(k);
  const auto corner = [&](auto&& bit) {
    for (std::size_t i = 0; i < k; ++i) x[i] = cells[i].value + (bit(i) ? 1.0 : -1.0) * cells[i].half_unit;
    found.add(f(x), x);
  };
  if (k <= 12) {
    for (std::uint32_t mask = 0; mask < (1u << k); ++mask) corner([mask](std::size_t i) { return (mask >> i) & 1u; });
  } else {
    for (int r = 0; r < 2000; ++r) corner([&rng](std::size_t) { return rng.below(2) == 1; });
  }
  if (found.at_low.empty()) return {};
  return {descend(f, found.at_low, cells, 1.0), descend(f, found.at_high, cells, -1.0)};
}
}  // namespace

// ------------------------------------------------------------ row terms
//
// Columns by convention: 1 truth (or the only column), 2 estimate, 3 and 4
// the paper's printed per-row errors.

const std::vector<RowTerm>& row_terms() {
  using Row = std::span<const double>;
  using Boxes = std::span<const Interval>;
  static const std::vector<RowTerm> terms{
      {"column1", 1, [](Row r) { return r[0]; }, [](Boxes r) { return r[0]; }},
      {"column2", 2, [](Row r) { return r[1]; }, [](Boxes r) { return r[1]; }},
      {"column3", 3, [](Row r) { return r[2]; }, [](Boxes r) { return r[2]; }},
      {"column4", 4, [](Row r) { return r[3]; }, [](Boxes r) { return r[3]; }},
      {"abs_error", 2, [](Row r) { return std::abs(r[1] - r[0]); },
       [](Boxes r) { return abs_of(difference(r[1], r[0])); }},
      {"signed_error", 2, [](Row r) { return r[1] - r[0]; }, [](Boxes r) { return difference(r[1], r[0]); }},
      {"error_pct_of_truth", 2, [](Row r) { return 100.0 * std::abs(r[1] - r[0]) / r[0]; },
       [](Boxes r) { return relative_error(r[0], r[1], true); }},
      {"error_pct_of_estimate", 2, [](Row r) { return 100.0 * std::abs(r[1] - r[0]) / r[1]; },
       [](Boxes r) { return relative_error(r[0], r[1], false); }},
      // The printed absolute error (column 3) over truth: increasing in the
      // first, decreasing in the second.
      {"column3_pct_of_truth", 3, [](Row r) { return 100.0 * r[2] / r[0]; },
       [](Boxes r) { return Interval{100.0 * r[2].low / r[0].high, 100.0 * r[2].high / r[0].low}; }},
      {"100_minus_column1", 1, [](Row r) { return 100.0 - r[0]; },
       [](Boxes r) { return Interval{100.0 - r[0].high, 100.0 - r[0].low}; }},
  };
  return terms;
}

const RowTerm* find_row_term(std::string_view name) noexcept {
  for (const auto& t : row_terms())
    if (t.name == name) return &t;
  return nullptr;
}

std::optional<Aggregate> parse_aggregate(std::string_view name) noexcept {
  if (name == "mean") return Aggregate::Mean;
  if (name == "max") return Aggregate::Max;
  if (name == "abs_of_mean") return Aggregate::AbsOfMean;
  if (name == "mean_of_group_means") return Aggregate::MeanOfGroupMeans;
  if (name == "max_of_group_means") return Aggregate::MaxOfGroupMeans;
  return std::nullopt;
}

std::string_view aggregate_names() noexcept {
  return "mean, max, abs_of_mean, mean_of_group_means, max_of_group_means";
}

FigureCandidate over_rows(std::string definition, const AuditLayout& layout, const RowTerm& term, Aggregate how) {
  AuditLayout l = layout;
  if (l.groups.empty()) l.groups = {l.n};
  if (term.columns > l.columns || l.columns > kMaxAuditColumns)
    fail_input(fmt::format("audit: {}: the term {} reads {} columns of {}", definition, term.name, term.columns,
                           l.columns));
  auto value = [l, term, how](std::span<const double> cells) {
    std::vector<double> terms(l.n);
    std::array<double, kMaxAuditColumns> row{};
    for (std::size_t i = 0; i < l.n; ++i) {
      for (std::size_t k = 0; k < l.columns; ++k) row[k] = cells[k * l.n + i];
      terms[i] = term.value(row);
    }
    return aggregate(how, terms, l.groups);
  };
  auto range = [l, term, how](std::span<const Interval> boxes) {
    std::vector<double> low(l.n), high(l.n);
    std::array<Interval, kMaxAuditColumns> row{};
    for (std::size_t i = 0; i < l.n; ++i) {
      for (std::size_t k = 0; k < l.columns; ++k) row[k] = boxes[k * l.n + i];
      const Interval t = term.range(row);
      low[i] = t.low;
      high[i] = t.high;
    }
    if (how == Aggregate::AbsOfMean)
      return abs_of({aggregate(Aggregate::Mean, low, l.groups), aggregate(Aggregate::Mean, high, l.groups)});
    return Interval{aggregate(how, low, l.groups), aggregate(how, high, l.groups)};
  };
  return {std::move(definition), value, range};
}

const std::vector<PairMetric>& pair_metrics() {
  using S = std::span<const double>;
  static const std::vector<PairMetric> metrics{
      {"r2", [](S t, S e) { return r2(t, e); }},
      {"r2_identity", [](S t, S e) { return r2_identity(t, e); }},
      {"pearson_r", [](S t, S e) { return pearson_r(t, e); }},
      {"rmse", [](S t, S e) { return rmse(t, e); }},
      {"accuracy_pct", [](S t, S e) { return 100.0 - mape(t, e); }},
      {"p_two_sided", [](S t, S e) { return pearson_p_value(t, e, false); }},
      {"p_one_sided", [](S t, S e) { return pearson_p_value(t, e, true); }},
  };
  return metrics;
}

const PairMetric* find_pair_metric(std::string_view name) noexcept {
  for (const auto& m : pair_metrics())
    if (m.name == name) return &m;
  return nullptr;
}

FigureCandidate pair_metric(std::string definition, std::size_t n, const PairMetric& metric) {
  const auto f = metric.value;
  return {std::move(definition), [n, f](std::span<const double> c) { return f(c.subspan(0, n), c.subspan(n, n)); }, {}};
}

FigureCandidate constant(std::string definition, double value) {
  return {std::move(definition), [value](std::span<const double>) { return value; },
          [value](std::span<const Interval>) { return Interval{value, value}; }};
}

int decimals_of(double half_unit) noexcept {
  return std::clamp(static_cast<int>(std::lround(-std::log10(2.0 * half_unit))), 0, 8);
}

int display_decimals(const std::string& published_text) {
  const auto cell = parse_rounded(published_text.substr(published_text.rfind(' ') + 1));
  return cell ? std::min(decimals_of(cell->half_unit) + 2, 6) : 2;
}

PrintedFigure printed_figure(const RoundedCell& cell, const std::string& text, PrintedFigure::Kind kind) {
  PrintedFigure p;
  p.value = cell.value;
  p.half_unit = cell.half_unit;
  p.kind = kind;
  p.text = kind == PrintedFigure::Kind::Below    ? "< " + text
           : kind == PrintedFigure::Kind::AtMost ? "<= " + text
                                                 : text;
  return p;
}

// ---------------------------------------------------- rounding and figures

std::optional<RoundedCell> parse_rounded(std::string_view text) {
  text = trim(text);
  if (text.empty()) return std::nullopt;
  double value = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (*first == '+') ++first;  // from_chars refuses a plus sign
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || end != last || !std::isfinite(value)) return std::nullopt;
  // Decimals of the mantissa, less the exponent: the last printed digit.
  const std::string_view s(first, static_cast<std::size_t>(last - first));
  const std::size_t e = s.find_first_of("eE");
  const std::string_view mantissa = s.substr(0, e);
  const std::size_t dot = mantissa.find('.');
  long long decimals = dot == std::string_view::npos ? 0 : static_cast<long long>(mantissa.size() - dot - 1);
  if (e != std::string_view::npos) {
    // from_chars(double) accepted it, so an exponent follows; refuse one that
    // does not fit or lies beyond the sane range, rather than wrap around.
    const char* exp_first = s.data() + e + 1;
    const char* exp_last = s.data() + s.size();
    if (exp_first != exp_last && *exp_first == '+') ++exp_first;
    int exponent = 0;
    const auto [exp_end, exp_ec] = std::from_chars(exp_first, exp_last, exponent);
    if (exp_ec != std::errc() || exp_end != exp_last || exponent < -kMaxDecimalExponent ||
        exponent > kMaxDecimalExponent)
      return std::nullopt;
    decimals -= exponent;
  }
  if (decimals < -kMaxDecimalExponent || decimals > kMaxDecimalExponent) return std::nullopt;
  return RoundedCell{value, 0.5 * std::pow(10.0, -static_cast<double>(decimals))};
}

bool PrintedFigure::admits(double v) const noexcept {
  if (!std::isfinite(v)) return false;
  const double eps = 1e-6 * (half_unit > 0 ? half_unit : 1e-9);
  switch (kind) {
    case Kind::Rounded: return std::abs(v - value) <= half_unit + eps;
    case Kind::Below: return v < value - eps;
    case Kind::AtMost: return v <= value + eps;
  }
  return false;
}

bool PrintedFigure::overlaps(Interval range) const noexcept { return std::isfinite(range.low) && gap(range) == 0.0; }

double PrintedFigure::gap(Interval range) const noexcept {
  if (!std::isfinite(range.low) || !std::isfinite(range.high)) return kInf;
  const double eps = 1e-6 * (half_unit > 0 ? half_unit : 1e-9);
  switch (kind) {
    case Kind::Rounded: {
      const double lo = value - half_unit - eps, hi = value + half_unit + eps;
      return std::max({0.0, lo - range.high, range.low - hi});
    }
    case Kind::Below: return range.low < value - eps ? 0.0 : range.low - value + eps;
    case Kind::AtMost: return range.low <= value + eps ? 0.0 : range.low - value - eps;
  }
  return kInf;
}

std::vector<AuditCandidate> check_figure(const PrintedFigure& printed, std::span<const RoundedCell> cells,
                                         std::span<const FigureCandidate> candidates, std::uint64_t seed, int draws) {
  if (draws <= 0) fail_usage(fmt::format("audit: draws must be positive, got {}", draws));
  const std::size_t k = cells.size();
  std::vector<double> x(k);
  std::vector<Interval> boxes(k);
  for (std::size_t i = 0; i < k; ++i) {
    x[i] = cells[i].value;
    boxes[i] = {cells[i].value - cells[i].half_unit, cells[i].value + cells[i].half_unit};
  }
  std::vector<AuditCandidate> out(candidates.size());
  std::vector<Extremes> extremes(candidates.size());
  std::vector<std::size_t> hits(candidates.size(), 0);
  // Draws by the printed value they round to (offset from the printed one in
  // printed units), for relative_probability.
  const bool rounded = printed.kind == PrintedFigure::Kind::Rounded && printed.half_unit > 0;
  std::vector<std::unordered_map<long long, std::size_t>> bins(candidates.size());
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    out[c].definition = candidates[c].definition;
    out[c].explanation_only = !candidates[c].reuses_printed.empty();
    out[c].recomputed = candidates[c].value(x);
    extremes[c].add(out[c].recomputed, x);
  }
  Rng rng(seed);
  for (int d = 0; d < draws; ++d) {
    for (std::size_t i = 0; i < k; ++i) x[i] = cells[i].value + cells[i].half_unit * (2.0 * rng.uniform() - 1.0);
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const double y = candidates[c].value(x);
      if (printed.admits(y)) ++hits[c];
      if (rounded && std::isfinite(y)) ++bins[c][std::llround((y - printed.value) / (2.0 * printed.half_unit))];
      if (!candidates[c].range) extremes[c].add(y, x);
    }
  }
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    out[c].probability = static_cast<double>(hits[c]) / draws;
    if (rounded) {
      std::size_t mode = hits[c];
      for (const auto& [bin, count] : bins[c]) mode = std::max(mode, count);
      out[c].relative_probability = mode > 0 ? static_cast<double>(hits[c]) / static_cast<double>(mode) : 0.0;
    }
    out[c].range = candidates[c].range ? candidates[c].range(boxes)
                                       : search_range(candidates[c].value, cells, std::move(extremes[c]), rng);
    out[c].consistent = printed.overlaps(out[c].range);
  }
  return out;
}

}  // namespace tb
