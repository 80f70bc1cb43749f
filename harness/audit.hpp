// `traitbench audit DIR`: recomputes every summary figure the source papers
// printed from the per-item rows they printed beside it
// (../shared/paper-tables, described in its README), and says which metric
// definition reproduces each figure. This is how the project proves that its
// metric code means what each paper meant (corn-tof's "R^2" is the squared
// Pearson r; corn-kinect's is r itself, ...).
//
// Rounding. The rows are printed rounded, so a figure recomputed from them is
// only known to lie in the interval of values that the rounded rows allow:
// each cell stands for its value +- half a unit of its last printed decimal.
// A printed figure is consistent (match) when that interval overlaps the
// interval the figure itself stands for (its own half unit; for a stated
// bound such as "below 4.0", the values the bound allows). The interval is
// exact (interval arithmetic) for figures that are means, maxima or relative
// errors of independent rows; for the others (R^2, Pearson r, p-values) it is
// the widest found by a seeded search (all corners of the rounding box when
// it has at most 12 cells, else random corners, then coordinate descent),
// which can only be narrower than the true one. `probability` is the
// fraction of 20000 seeded draws of the rounding (each cell uniform within
// its half unit) whose recomputed figure rounds to the printed one (or
// satisfies the stated bound): how likely the printed figure is if the rows
// were rounded honestly. A figure printed with more decimals than its rows
// determine has a small probability whatever its value, so
// `relative_probability` divides it by that of the likeliest printed value.
//
// Definitions. Each figure is recomputed under every candidate definition
// (R^2: squared Pearson r, 1 - SS_res/SS_tot about y = x, Pearson r; MAPE:
// relative to truth or to estimate; mean errors: absolute or signed; pooled
// mean or mean of sample means; ...). Figures of the same kind in a paper (a
// "family", e.g. all R^2 of corn-tof Table 3) are first given the definition
// consistent with most of them (ties: the order tried); a figure that only
// another definition reproduces gets that one, and a figure that none
// reproduces is a mismatch reported with the closest definition. The note
// names the other consistent definitions.
//
// Explanations. Where a table prints truth and estimate beside its own
// per-row errors (corn-tof, corn-kinect), candidates that reuse those printed
// errors (the mean of the printed per-row error_pct or abs_error, the printed
// abs_error over truth) only explain a figure: they never decide its status
// or its family's definition, which come from the candidates computed from
// truth and estimate, for otherwise a figure would be "reproduced" by the
// paper's own wrong column. A figure that only an explanation reproduces is a
// mismatch whose note says so ("reproduced only from the printed abs_error
// 3.86, which its own truth and estimate contradict (3.93)"); one that both
// reproduce is a match whose note names the explanation too. Where the
// printed per-row values are the only rows (mvs-ornamentals Tables I and II,
// which print no truth or estimate) they are the data, not an explanation;
// so is corn-kinect's printed MAPE for the accuracy (100 - MAPE) of plant
// height and leaf area, which have no rows: a check of one printed figure
// against another, the only one possible there.
//
// Notes. mvs-ornamentals' summary states in its free-text `note` column
// whether a figure is a bound and over which method a mean LAA is taken; the
// audit accepts only the wordings it knows ("", "stated as below this
// bound", "stated as no higher than this bound", and for mean_laa
// "<method> over both samples"): any other note makes that figure an
// Unreadable row naming the file, line and note, never a silent default.
//
// The knowledge of which table holds which figure, which rows it is
// recomputed from and which definitions to try is data, not code:
// harness/audit/papers.yaml (format: harness/audit_papers.hpp), built in, or
// an audit.yaml beside the paper tables, which replaces it. The layout: the
// interval and definition engine (audit_engine.hpp), the table reading
// (audit_tables.hpp), the builder and family resolution (audit.cpp), the
// output (audit_report.cpp).
//
// Figures with no per-item rows (corn-tof leaf area and length, corn-kinect
// plant height and leaf area, mvs-ornamentals segmentation counts) are
// listed with status NoRows. A file that is missing or garbled makes the
// figures that need it one Unreadable row naming the file and the problem;
// the rest of the audit goes on. Both have match == false, so a caller that
// wants an exit status should count audit_failures() (Mismatch and
// Unreadable), not !match.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "harness/audit_engine.hpp"
#include "harness/audit_papers.hpp"
#include "harness/metrics.hpp"

namespace tb {

enum class AuditStatus { Match, Mismatch, NoRows, Unreadable };

// "match", "mismatch", "no_rows", "unreadable".
[[nodiscard]] std::string_view audit_status_name(AuditStatus status) noexcept;

struct AuditRow {
  std::string paper;           // key of ../shared/paper-tables/README.md, e.g. "corn-tof"
  std::string table;           // the CSV holding the figure, less the paper prefix, e.g. "table3_summary"
  std::string quantity;        // which figure, e.g. "stem_height r2"
  std::string published_text;  // as printed; stated bounds as "< 4.0" or "<= 4.8"
  double published = std::numeric_limits<double>::quiet_NaN();
  double recomputed = std::numeric_limits<double>::quiet_NaN();  // under `definition`
  std::string definition;      // the candidate reported (see the header comment)
  bool match = false;          // status == Match
  double probability = std::numeric_limits<double>::quiet_NaN();
  double relative_probability = std::numeric_limits<double>::quiet_NaN();  // see AuditCandidate
  Interval recomputed_range;
  std::string note;
  AuditStatus status = AuditStatus::Mismatch;
  std::vector<AuditCandidate> candidates;  // every definition tried, in the order tried
};

// Audits the paper tables in `dir` with the knowledge in `dir`/audit.yaml
// when there is one, else the built-in knowledge. Throws tb::Error (Input)
// only when `dir` is not a directory or its audit.yaml cannot be read;
// problems with single tables become Unreadable rows. Same seed, same rows.
[[nodiscard]] std::vector<AuditRow> audit_paper_tables(const std::filesystem::path& dir,
                                                      std::uint64_t seed = 20261213);
// The same with the given knowledge.
[[nodiscard]] std::vector<AuditRow> audit_paper_tables(const std::filesystem::path& dir, const AuditPlan& plan,
                                                      std::uint64_t seed = 20261213);

// An aligned table for the terminal, grouped by paper and table, with notes
// under the rows that have one and a count of each status at the end.
[[nodiscard]] std::string audit_text(const std::vector<AuditRow>& rows);

// An array with one object per row: paper, table, quantity, published_text,
// published, recomputed, recomputed_low, recomputed_high, definition, match,
// status, probability, relative_probability, note, candidates[] (each:
// definition, recomputed, recomputed_low, recomputed_high, probability,
// relative_probability, consistent, explanation_only). NaN is written as null.
[[nodiscard]] nlohmann::json audit_json(const std::vector<AuditRow>& rows);

// Rows with status Mismatch or Unreadable.
[[nodiscard]] std::size_t audit_failures(const std::vector<AuditRow>& rows) noexcept;

}  // namespace tb
