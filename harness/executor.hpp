// The one executor of traitbench's work units: method runs (a unit is one
// sample x one method, harness/run.hpp) and pipelines (one plant x one
// pipeline, harness/pipeline.hpp) both run here.
//
// A unit's input is plain data and self-contained: which sample of the
// read-only dataset, which method or pipeline, its settings and its derived
// seed. Its output is one plain value: the unit's result rows (for a plant
// also its plant and stage records). Both have to_json/from_json
// (harness/unit_json.hpp). Units share nothing mutable: a unit reads the
// dataset and the run's methods or pipeline (its context) and writes only
// its own output slot. That is what lets a later executor run each unit in a
// worker process and append each finished output to a journal: hand the
// worker the unit's JSON, read back the output's JSON.
//
// Scheduling: consecutive units of the same batch (a method run's units of
// one sample) run in order on one worker, whose Worker state lives as long
// as the batch (a method run keeps the last loaded sample there, so a sample
// is loaded once for all its methods). Batches run in parallel on --jobs
// threads of one TBB arena. Outputs come back in unit order, so rows, seeds
// and files do not depend on --jobs or on scheduling. A unit that throws
// gets the output `failed` makes of its message: it costs its own rows and
// nothing else.
#pragma once

#include <cstddef>
#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "datasets/manifest.hpp"
#include "harness/result_rows.hpp"
#include "methods/method.hpp"

namespace tb {

// Threads for `batches` independent batches: `jobs` (0: all cores), at
// least 1, at most 4x the cores and the batch count (more threads than
// batches only idle; TBB fails on absurd counts).
[[nodiscard]] int clamp_jobs(int jobs, std::size_t batches);

// Calls work(b) for every b in [0, batches) on clamp_jobs(jobs, batches)
// threads of one TBB arena; returns when all are done. An exception from
// work cancels the rest and is rethrown here.
void run_batches(std::size_t batches, int jobs, const std::function<void(std::size_t)>& work);

// Runs every unit as run(unit, worker) and returns the outputs in unit
// order (see above). `Unit::batch()` groups consecutive units; a Worker is
// default-constructed per batch. failed(unit, message) is the output of a
// unit whose run throws.
template <class Worker, class Unit, class Run, class Fail>
[[nodiscard]] auto execute_units(const std::vector<Unit>& units, int jobs, const Run& run, const Fail& failed) {
  using Output = std::invoke_result_t<const Run&, const Unit&, Worker&>;
  std::vector<std::size_t> starts;
  for (std::size_t k = 0; k < units.size(); ++k)
    if (k == 0 || units[k].batch() != units[k - 1].batch()) starts.push_back(k);
  starts.push_back(units.size());
  std::vector<Output> outputs(units.size());
  run_batches(starts.size() - 1, jobs, [&](std::size_t b) {
    Worker worker;
    for (std::size_t k = starts[b]; k < starts[b + 1]; ++k) {
      try {
        outputs[k] = run(units[k], worker);
      } catch (const std::exception& e) {
        outputs[k] = failed(units[k], std::string(e.what()));
      } catch (...) {
        outputs[k] = failed(units[k], std::string("unknown exception"));
      }
    }
  });
  return outputs;
}

// One method on one sample, timed, errors caught (the message prefixed with
// the method id), non-finite values refused: the call inside every method
// unit, a pipeline's measurements and `traitbench measure`.
struct MethodOutcome {
  bool ok = false;
  Measurement measurement;
  std::string error;
  double seconds = 0.0;
};
[[nodiscard]] MethodOutcome run_one(const Method& method, const Sample& sample, const MethodCall& call);

// Appends the rows of one method call on `meta` (its id, truth, group and
// species): one per trait the method declares, in its order, failed with
// the outcome's error, or because the method did not produce the trait.
void add_method_rows(std::vector<ResultRow>& rows, const Sample& meta, const Method& method,
                     const MethodOutcome& outcome, bool load_failed = false);

// A method run's unit: one method on one sample.
struct MethodUnit {
  std::size_t sample = 0;   // position in the dataset's samples
  std::string sample_id;    // that sample's id (checked: a unit of another dataset is refused)
  std::string method;       // method id, one of the run's methods
  Settings settings;        // the run's settings for the method (--set)
  std::uint64_t seed = 0;   // derive_seed(run seed, sample id, method id)
  [[nodiscard]] std::size_t batch() const { return sample; }
};

struct MethodUnitOutput {
  std::vector<ResultRow> rows;  // one per trait of the method
};

// What method units read: the dataset and the run's methods.
struct MethodRunContext {
  const Dataset* dataset = nullptr;
  std::vector<const Method*> methods;
  // Throws tb::Error (Usage) when `id` is not one of the methods.
  [[nodiscard]] const Method& method(const std::string& id) const;
};

// A worker's memory between the units of a batch: the last sample it
// loaded, or the message of its failed load, so that neither a load nor a
// load failure repeats for the next method of the same sample.
class SampleCache {
 public:
  // The sample at `position`; nullptr when it cannot be loaded (error()
  // says why).
  [[nodiscard]] const Sample* get(const Dataset& dataset, std::size_t position);
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  std::optional<std::size_t> position_;
  std::optional<Sample> sample_;
  std::string error_;
};

[[nodiscard]] MethodUnitOutput run_method_unit(const MethodUnit& unit, const MethodRunContext& context,
                                               SampleCache& cache);
// The output of a unit whose run threw: every trait's row failed with `message`.
[[nodiscard]] MethodUnitOutput failed_method_unit(const MethodUnit& unit, const MethodRunContext& context,
                                                  const std::string& message);

}  // namespace tb
