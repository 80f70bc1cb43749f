#include "harness/executor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <new>
#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/error.hpp"

namespace tb {

int clamp_jobs(int jobs, std::size_t batches) {
  const int cores = tbb::this_task_arena::max_concurrency();
  const int most = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(4 * cores), batches));
  return std::clamp(jobs > 0 ? jobs : cores, 1, std::max(1, most));
}

void run_batches(std::size_t batches, int jobs, const std::function<void(std::size_t)>& work) {
  tbb::task_arena arena(clamp_jobs(jobs, batches));
  arena.execute([&] { tbb::parallel_for(std::size_t{0}, batches, [&](std::size_t b) { work(b); }); });
}

MethodOutcome run_one(const Method& method, const Sample& sample, const MethodCall& call) {
  MethodOutcome out;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    out.measurement = method.measure(sample, call);
    out.ok = true;
    for (const auto& [trait, value] : out.measurement.values)
      if (!std::isfinite(value)) {
        out.ok = false;
        out.error = fmt::format("{}: produced a non-finite {} ({})", method.id, trait_id(trait), value);
      }
  } catch (const std::bad_alloc&) {
    out.ok = false;
    out.failure = Failure::Memory;
    out.error = method.id + ": out of memory (std::bad_alloc)";
  } catch (const std::exception& e) {
    out.ok = false;
    out.error = with_owner(method.id, e.what());
  } catch (...) {
    out.ok = false;
    out.error = method.id + ": unknown exception";
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void add_method_rows(std::vector<ResultRow>& rows, const Sample& meta, const Method& m, const MethodOutcome& outcome,
                     bool load_failed) {
  for (Trait t : m.traits) {
    ResultRow row;
    row.sample_id = meta.id;
    row.method = m.id;
    row.trait = t;
    if (auto it = meta.truth.find(t); it != meta.truth.end()) row.truth = it->second;
    row.ok = outcome.ok;
    row.load_failed = load_failed;
    row.error = outcome.error;
    row.failure = outcome.failure;
    row.seconds = outcome.seconds;
    row.group = meta.group;
    row.species = meta.species;
    for (const auto& n : outcome.measurement.notes) row.notes += (row.notes.empty() ? "" : "; ") + n;
    row.details = outcome.measurement.details;
    if (outcome.ok) {
      if (auto v = outcome.measurement.values.find(t); v != outcome.measurement.values.end()) {
        row.estimate = v->second;
      } else {
        row.ok = false;
        row.error = fmt::format("{}: declared {} but did not produce it", m.id, trait_id(t));
      }
    }
    rows.push_back(std::move(row));
  }
}

const Method& MethodRunContext::method(const std::string& id) const {
  for (const auto* m : methods)
    if (m->id == id) return *m;
  fail_usage(fmt::format("method unit: {} is not a method of this run", id));
}

const Sample* SampleCache::get(const Dataset& dataset, std::size_t position) {
  if (position_ != position) {
    position_ = position;
    sample_.reset();
    error_.clear();
    try {
      sample_ = dataset.samples.at(position).load();
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }
  return sample_ ? &*sample_ : nullptr;
}

namespace {

const SampleSource& source_of(const MethodUnit& unit, const MethodRunContext& context) {
  const auto& samples = context.dataset->samples;
  if (unit.sample >= samples.size() || samples[unit.sample].meta.id != unit.sample_id)
    fail_usage(fmt::format("method unit: sample {} is not at position {} of dataset {}", unit.sample_id, unit.sample,
                           context.dataset->name));
  return samples[unit.sample];
}

}  // namespace

MethodUnitOutput run_method_unit(const MethodUnit& unit, const MethodRunContext& context, SampleCache& cache) {
  const SampleSource& source = source_of(unit, context);
  const Method& method = context.method(unit.method);
  MethodOutcome outcome;
  const Sample* sample = cache.get(*context.dataset, unit.sample);
  if (sample) {
    MethodCall call;
    call.settings = unit.settings;
    call.seed = unit.seed;
    outcome = run_one(method, *sample, call);
  } else {
    outcome.error = "load failed: " + cache.error();
  }
  MethodUnitOutput out;
  add_method_rows(out.rows, source.meta, method, outcome, !sample);
  return out;
}

MethodUnitOutput failed_method_unit(const MethodUnit& unit, const MethodRunContext& context,
                                    const std::string& message, Failure failure) {
  const Method& method = context.method(unit.method);
  Sample meta;
  meta.id = unit.sample_id;
  if (unit.sample < context.dataset->samples.size() && context.dataset->samples[unit.sample].meta.id == unit.sample_id)
    meta = context.dataset->samples[unit.sample].meta;
  MethodOutcome outcome;
  outcome.error = with_owner(method.id, message);
  outcome.failure = failure;
  MethodUnitOutput out;
  add_method_rows(out.rows, meta, method, outcome);
  return out;
}

}  // namespace tb
