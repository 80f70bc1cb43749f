// Summaries of a run: per method x trait (and optionally per group), the
// agreement metrics of design.md with bootstrap intervals over the rows that
// succeeded and have a known truth, plus counts of failures and of rows
// without truth, and the method's time per sample.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "harness/calibration.hpp"
#include "harness/metrics.hpp"
#include "harness/run.hpp"

namespace tb {

struct SummaryRow {
  std::string method;
  Trait trait = Trait::LeafLength;
  std::string group;             // empty: all samples
  std::size_t n_failed = 0;      // rows whose method call (or load) failed
  // Of those, the ones whose unit's process died, timed out or ran out of
  // memory, by status (results.csv's crashed, timeout, memory); empty when
  // every failure is an error.
  std::map<std::string, std::size_t> failed_by_status;
  std::size_t n_no_truth = 0;    // succeeded, but no truth to score against
  // Coverage (issue 17), beside n and n_failed: n_truth the true organs or
  // samples with truth of the trait (rows with truth, whatever their
  // status); of those, n_unmatched the ones a pipeline never delivered
  // (status not_found; a not-found row without truth of the trait is in
  // neither), n_matched = n_truth - n_unmatched the ones it did (scored
  // as n, or failed); n_spurious the predicted leaves that match no true
  // leaf (pipelines, leaf traits; 0 otherwise).
  std::size_t n_truth = 0;
  std::size_t n_unmatched = 0;
  std::size_t n_spurious = 0;
  [[nodiscard]] std::size_t n_matched() const { return n_truth > n_unmatched ? n_truth - n_unmatched : 0; }
  double median_seconds = 0.0;   // per sample, over all rows that ran
  Agreement agreement;           // over succeeded rows with truth; agreement.n is n
};

// Rows in method order then trait order (then group order when by_group).
[[nodiscard]] std::vector<SummaryRow> summarize(const RunResult& run, const BootstrapOptions& bootstrap,
                                                bool by_group = false);

// Calibration of a method against the reference, as lettuce-kinect reports
// it (Table 3): the truth fitted as a function of the estimate (reference =
// f(measured)) by each model of calibration.hpp, over the rows that
// succeeded and have truth. A model that cannot be fitted (too few points,
// x not positive for the power laws) is left out.
struct CalibrationRow {
  std::string method;
  Trait trait = Trait::LeafLength;
  Fit fit;
};
[[nodiscard]] std::vector<CalibrationRow> calibrate(const RunResult& run);

}  // namespace tb
