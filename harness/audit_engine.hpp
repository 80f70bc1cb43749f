// The audit's interval and definition engine (audit.hpp says what the audit
// does): what a printed figure stands for under rounding, candidate
// definitions as functions of a figure's cells (with the exact interval where
// a definition is monotone or separable), and check_figure, which recomputes a
// figure under each candidate from its rounded cells: point value, the range
// the rounding allows, and the probability of reproducing the printed figure.
// The papers' knowledge (harness/audit/papers.yaml) names the row terms,
// aggregates and metrics below.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "harness/metrics.hpp"

namespace tb {

// One candidate definition recomputed for one figure.
struct AuditCandidate {
  std::string definition;
  double recomputed = std::numeric_limits<double>::quiet_NaN();  // from the rows as printed
  Interval range;            // values the rounded rows allow
  double probability = 0.0;  // fraction of rounding draws that reproduce the printed figure
  // probability / that of the value the draws round to most often, at the
  // printed precision: near 1 when the rows favour the printed figure over
  // its neighbours, however precisely it is printed. NaN for stated bounds.
  double relative_probability = std::numeric_limits<double>::quiet_NaN();
  bool consistent = false;   // range overlaps what the printed figure stands for
  // Reuses the paper's own printed per-row errors where truth and estimate
  // are printed too: explains the figure, never decides it (see audit.hpp).
  bool explanation_only = false;
};

// A printed number and the half unit of its last decimal: "1.12" -> {1.12,
// 0.005}, "6" -> {6, 0.5}, "2.5e-3" -> {0.0025, 0.00005}. nullopt when the
// text (spaces trimmed) is not a number, or when its exponent or its last
// decimal lies more than kMaxDecimalExponent places from the units (e.g.
// "0e-2147483648": no paper prints such a cell, and its half unit would not
// be a finite, nonzero double).
inline constexpr int kMaxDecimalExponent = 300;
struct RoundedCell {
  double value = 0.0;
  double half_unit = 0.0;
};
[[nodiscard]] std::optional<RoundedCell> parse_rounded(std::string_view text);

// Printed decimals of a half unit (0.005 -> 2), within 0 to 8.
[[nodiscard]] int decimals_of(double half_unit) noexcept;
// Two decimals more than a printed figure ("< 4.0" -> 3), at most 6, for
// showing values recomputed for it; 2 when the text is no number.
[[nodiscard]] int display_decimals(const std::string& published_text);

// What a printed figure stands for.
struct PrintedFigure {
  enum class Kind {
    Rounded,  // value +- half_unit
    Below,    // a stated bound: every value < value
    AtMost,   // a stated bound: every value <= value
  };
  std::string text;  // as printed
  double value = 0.0;
  double half_unit = 0.0;
  Kind kind = Kind::Rounded;

  // Whether a recomputed value reproduces the figure (rounds to it, or keeps
  // the bound); ties at the edges count, within 1e-6 of a half unit, so that
  // floating-point noise in the recomputation does not decide.
  [[nodiscard]] bool admits(double v) const noexcept;
  // Whether some value of `range` is admitted.
  [[nodiscard]] bool overlaps(Interval range) const noexcept;
  // Distance from `range` to the admitted values (0 when they overlap).
  [[nodiscard]] double gap(Interval range) const noexcept;
};

// A printed cell as a figure of the given kind: its text gets "< " or "<= "
// in front for a stated bound.
[[nodiscard]] PrintedFigure printed_figure(const RoundedCell& cell, const std::string& text,
                                           PrintedFigure::Kind kind = PrintedFigure::Kind::Rounded);

// A candidate definition as a function of the figure's cells. `range`, when
// set, gives the exact interval of the function over a box of cell intervals
// (for monotone or separable figures); otherwise check_figure searches.
// `reuses_printed`, when not empty, makes the candidate an explanation only
// (AuditCandidate::explanation_only) and names, for the note, the printed
// column it reuses, e.g. "the printed abs_error 3.86, which its own truth and
// estimate contradict (3.93)".
struct FigureCandidate {
  std::string definition;
  std::function<double(std::span<const double>)> value;
  std::function<Interval(std::span<const Interval>)> range;
  std::string reuses_printed = {};
};

// Recomputes a figure from its rounded cells under each candidate: the point
// value, the range the rounding allows, whether it is consistent with
// `printed`, and the probability of reproducing it over `draws` seeded
// rounding draws (the same draws for every candidate).
[[nodiscard]] std::vector<AuditCandidate> check_figure(const PrintedFigure& printed,
                                                       std::span<const RoundedCell> cells,
                                                       std::span<const FigureCandidate> candidates,
                                                       std::uint64_t seed, int draws = 20000);

// ---- Candidate definitions over the rows of a figure
//
// The cells of a figure over rows are laid out column by column: column k of
// row i is cell k*n + i. Columns are whatever the definitions need, by
// convention the truth first, the estimate second, then the paper's printed
// per-row errors, e.g. (truth, estimate, printed abs error).

inline constexpr std::size_t kMaxAuditColumns = 4;

struct AuditLayout {
  std::size_t n = 0;                 // rows
  std::size_t columns = 1;
  std::vector<std::size_t> groups;   // rows per sample, in order; empty: one group
};

// A per-row term of a figure and its exact interval over the row's box.
struct RowTerm {
  std::string_view name;  // as the paper knowledge names it: "abs_error"
  std::size_t columns;    // how many of the row's first columns it reads
  double (*value)(std::span<const double> row);
  Interval (*range)(std::span<const Interval> row);
};
// column1 .. column4, abs_error (|column2 - column1|), signed_error,
// error_pct_of_truth (100*|e|/truth), error_pct_of_estimate,
// column3_pct_of_truth (100*column3/column1), 100_minus_column1.
[[nodiscard]] const std::vector<RowTerm>& row_terms();
[[nodiscard]] const RowTerm* find_row_term(std::string_view name) noexcept;

// How the per-row terms become the figure: mean, max, abs_of_mean,
// mean_of_group_means, max_of_group_means.
enum class Aggregate { Mean, Max, AbsOfMean, MeanOfGroupMeans, MaxOfGroupMeans };
[[nodiscard]] std::optional<Aggregate> parse_aggregate(std::string_view name) noexcept;
[[nodiscard]] std::string_view aggregate_names() noexcept;  // for messages

// The mean (or other aggregate) of a row term over the rows; its range is exact.
[[nodiscard]] FigureCandidate over_rows(std::string definition, const AuditLayout& layout, const RowTerm& term,
                                        Aggregate how);

// A metric of the truth and estimate columns that is not separable by rows
// (its range is searched): r2, r2_identity, pearson_r, rmse, accuracy_pct
// (100 - mape), p_two_sided and p_one_sided (t-tests of Pearson r).
struct PairMetric {
  std::string_view name;
  double (*value)(std::span<const double> truth, std::span<const double> estimate);
};
[[nodiscard]] const std::vector<PairMetric>& pair_metrics();
[[nodiscard]] const PairMetric* find_pair_metric(std::string_view name) noexcept;
[[nodiscard]] FigureCandidate pair_metric(std::string definition, std::size_t n, const PairMetric& metric);

// A value that does not depend on the cells (the number of rows).
[[nodiscard]] FigureCandidate constant(std::string definition, double value);

}  // namespace tb
