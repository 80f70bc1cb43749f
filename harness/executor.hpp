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
// its own output slot.
//
// Isolation (ExecutionPolicy, the default): units run in a pool of forked
// worker processes (harness/worker_pool.hpp), --jobs of them (at most one
// per batch), sharing --jobs TBB threads. A worker is a fork of this process, so it
// holds the same plan: it is sent the positions of the units to run and
// sends back each unit's output as JSON. A unit whose worker dies becomes
// failed(unit, "killed by signal 11 (SIGSEGV)", Failure::Crashed); past
// --timeout, failed(unit, "timed out after 60 s", Failure::Timeout); a
// std::bad_alloc (under --memory-limit or not), Failure::Memory. The rest of
// a dead worker's batch goes to a fresh worker. Each unit's output reaches
// this process as it ends (UnitHooks::finished: the journal, progress), and
// units already done (a resumed run) are not run again.
//
// Scheduling: consecutive units of the same batch (a method run's units of
// one sample) run in order on one worker, whose Worker state lives as long
// as the batch (a method run keeps the last loaded sample there, so a sample
// is loaded once for all its methods). Batches run in parallel on --jobs
// workers. Outputs come back in unit order, so rows, seeds and files do not
// depend on --jobs or on scheduling. A unit that throws gets the output
// `failed` makes of its message: it costs its own rows and nothing else.
#pragma once

#include <cstddef>
#include <exception>
#include <functional>
#include <map>
#include <mutex>
#include <new>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.hpp"
#include "datasets/manifest.hpp"
#include "harness/result_rows.hpp"
#include "harness/worker_pool.hpp"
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

// How units run. isolate: each in a worker process (harness/worker_pool.hpp:
// a crash, a timeout or an allocation past the memory limit costs only its
// unit, a `crashed`, `timeout` or `memory` row); else on threads of this
// process (a debugger's view; timeout and memory limit do not apply there,
// and a crash ends the run).
struct ExecutionPolicy {
  bool isolate = true;
  double timeout_seconds = 0.0;           // per unit; 0: none
  std::uint64_t memory_limit_bytes = 0;   // per worker process; 0: none
};

// What a caller adds to a run of units: outputs it already has (a resumed
// run's journal), and a call in this process as each unit that runs ends.
template <class Output>
struct UnitHooks {
  std::map<std::size_t, Output> done;  // by unit position: not run again
  // (position, output), in the order units end (under a lock when threaded).
  std::function<void(std::size_t, const Output&)> finished;
};

template <class Output>
struct Execution {
  std::vector<Output> outputs;  // unit order; default-constructed where !ended
  std::vector<bool> ended;      // per unit: it finished (or was done before)
  bool interrupted = false;     // SIGINT/SIGTERM stopped it (isolated runs)
};

namespace internal {

// Compact JSON; text that is not UTF-8 (a file name in a message) replaced,
// not thrown over.
inline std::string json_text(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// The output of one unit inside a worker: run's, or failed's when it throws
// (an allocation failure is a `memory` failure).
template <class Worker, class Unit, class Run, class Fail>
auto run_caught(const Unit& unit, Worker& worker, const Run& run, const Fail& failed) {
  try {
    return run(unit, worker);
  } catch (const std::bad_alloc&) {
    return failed(unit, std::string("out of memory (std::bad_alloc)"), Failure::Memory);
  } catch (const std::exception& e) {
    return failed(unit, std::string(e.what()), Failure::Error);
  } catch (...) {
    return failed(unit, std::string("unknown exception"), Failure::Error);
  }
}

// Consecutive runs of units that share a batch and are not done yet.
template <class Unit, class Done>
std::vector<UnitRange> pending_ranges(const std::vector<Unit>& units, const Done& done) {
  std::vector<UnitRange> ranges;
  for (std::size_t k = 0; k < units.size(); ++k) {
    if (done.count(k)) continue;
    if (!ranges.empty() && ranges.back().last == k && units[k].batch() == units[k - 1].batch()) ++ranges.back().last;
    else ranges.push_back({k, k + 1});
  }
  return ranges;
}

}  // namespace internal

// Runs every unit not in hooks.done as run(unit, worker) and returns the
// outputs in unit order (see above). `Unit::batch()` groups consecutive
// units; a Worker is default-constructed per batch (per rest of a batch
// after a crash). failed(unit, message, failure) is the output of a unit
// whose run throws, crashes or times out. Isolated runs hand outputs over as
// JSON (nlohmann to_json/from_json of Output, exact for doubles).
template <class Worker, class Unit, class Run, class Fail>
[[nodiscard]] auto execute_units(const std::vector<Unit>& units, int jobs, const ExecutionPolicy& policy,
                                 const Run& run, const Fail& failed,
                                 UnitHooks<std::invoke_result_t<const Run&, const Unit&, Worker&>> hooks = {}) {
  using Output = std::invoke_result_t<const Run&, const Unit&, Worker&>;
  Execution<Output> ex;
  ex.outputs.resize(units.size());
  ex.ended.assign(units.size(), false);
  for (auto& [k, out] : hooks.done)
    if (k < units.size()) {
      ex.outputs[k] = std::move(out);
      ex.ended[k] = true;
    }
  const auto ranges = internal::pending_ranges(units, hooks.done);
  const auto finish = [&](std::size_t k, Output out) {
    ex.outputs[k] = std::move(out);
    ex.ended[k] = true;
    if (hooks.finished) hooks.finished(k, ex.outputs[k]);
  };
  if (!policy.isolate) {
    std::mutex lock;
    run_batches(ranges.size(), jobs, [&](std::size_t b) {
      Worker worker;
      for (std::size_t k = ranges[b].first; k < ranges[b].last; ++k) {
        Output out = internal::run_caught(units[k], worker, run, failed);
        const std::lock_guard guard(lock);
        finish(k, std::move(out));
      }
    });
    return ex;
  }
  if constexpr (!std::is_constructible_v<nlohmann::json, const Output&>) {
    fail_usage("executor: this kind of unit's output has no JSON form; it runs in this process only");
  } else {
    WorkerPoolJob job;
    job.ranges = ranges;
    job.workers = clamp_jobs(jobs, ranges.size());
    // --jobs threads in all, as on threads: N workers of one thread each, or
    // fewer workers (fewer batches) sharing the threads, so a unit's inner
    // parallelism, and any result that depends on it, is what it was.
    job.threads_per_worker = std::max(1, clamp_jobs(jobs, std::size_t{1} << 20) / job.workers);
    job.timeout_seconds = policy.timeout_seconds;
    job.memory_limit_bytes = policy.memory_limit_bytes;
    job.child = [&](const UnitRange& r, const std::function<void(std::size_t, const std::string&)>& emit) {
      Worker worker;
      for (std::size_t k = r.first; k < r.last; ++k) {
        std::string bytes;
        try {
          bytes = internal::json_text(nlohmann::json(internal::run_caught(units[k], worker, run, failed)));
        } catch (const std::bad_alloc&) {
          bytes = internal::json_text(
              nlohmann::json(failed(units[k], std::string("out of memory (std::bad_alloc)"), Failure::Memory)));
        }
        emit(k, bytes);
      }
    };
    job.finished = [&](std::size_t k, std::string bytes) {
      finish(k, nlohmann::json::parse(bytes).template get<Output>());
    };
    job.died = [&](std::size_t k, Failure failure, const std::string& message) {
      finish(k, failed(units[k], message, failure));
    };
    ex.interrupted = !run_worker_pool(job);
    return ex;
  }
}

// The same in this process's threads (no isolation, no hooks): the outputs.
template <class Worker, class Unit, class Run, class Fail>
[[nodiscard]] auto execute_units(const std::vector<Unit>& units, int jobs, const Run& run, const Fail& failed) {
  return execute_units<Worker>(units, jobs, ExecutionPolicy{.isolate = false}, run, failed).outputs;
}

// One method on one sample, timed, errors caught (the message prefixed with
// the method id), non-finite values refused: the call inside every method
// unit, a pipeline's measurements and `traitbench measure`.
struct MethodOutcome {
  bool ok = false;
  Measurement measurement;
  std::string error;
  Failure failure = Failure::Error;  // Memory when the method ran out of memory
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
// The output of a unit whose run threw, crashed or timed out: every trait's
// row failed with `message` and `failure`.
[[nodiscard]] MethodUnitOutput failed_method_unit(const MethodUnit& unit, const MethodRunContext& context,
                                                  const std::string& message, Failure failure = Failure::Error);

}  // namespace tb
