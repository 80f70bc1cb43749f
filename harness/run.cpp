#include "harness/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/error.hpp"
#include "core/random.hpp"

namespace tb {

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
  } catch (const std::exception& e) {
    out.error = with_owner(method.id, e.what());
  } catch (...) {
    out.error = method.id + ": unknown exception";
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

RunResult run_methods(const Dataset& dataset, const std::vector<const Method*>& methods,
                      const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  RunResult result;
  result.dataset = dataset.name;
  result.seed = options.seed;
  result.shard = options.shard;
  for (const auto* m : methods) result.methods.push_back(m->id);
  for (const auto& [id, settings] : options.settings)
    if (std::none_of(methods.begin(), methods.end(), [&](const Method* m) { return m->id == id; }))
      fail_usage(fmt::format("--set for method {}, which is not among the methods of this run", id));
  // Refuse bad settings before any work: an unknown key or a value out of
  // range is the same for every sample.
  for (const auto* m : methods)
    if (auto it = options.settings.find(m->id); it != options.settings.end())
      validate_settings(m->id, m->options, it->second);

  std::vector<std::size_t> chosen;
  for (std::size_t i = 0; i < dataset.samples.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(options.shard.count)) == options.shard.index)
      chosen.push_back(i);
  result.samples = chosen.size();
  std::vector<std::vector<ResultRow>> per_sample(chosen.size());

  const auto work = [&](std::size_t k) {
    const SampleSource& src = dataset.samples[chosen[k]];
    auto& rows = per_sample[k];
    std::optional<Sample> sample;
    std::string load_error;
    try {
      sample = src.load();
    } catch (const std::exception& e) {
      load_error = e.what();
    }
    for (const auto* m : methods) {
      if (m->level != src.meta.level) continue;
      MethodOutcome outcome;
      if (sample) {
        MethodCall call;
        if (auto it = options.settings.find(m->id); it != options.settings.end()) call.settings = it->second;
        call.seed = derive_seed(options.seed, src.meta.id, m->id);
        outcome = run_one(*m, *sample, call);
      } else {
        outcome.error = "load failed: " + load_error;
      }
      const bool load_failed = !sample;
      for (Trait t : m->traits) {
        ResultRow row;
        row.sample_id = src.meta.id;
        row.method = m->id;
        row.trait = t;
        if (auto it = src.meta.truth.find(t); it != src.meta.truth.end()) row.truth = it->second;
        row.ok = outcome.ok;
        row.load_failed = load_failed;
        row.error = outcome.error;
        row.seconds = outcome.seconds;
        row.group = src.meta.group;
        row.species = src.meta.species;
        for (const auto& n : outcome.measurement.notes) row.notes += (row.notes.empty() ? "" : "; ") + n;
        row.details = outcome.measurement.details;
        if (outcome.ok) {
          auto v = outcome.measurement.values.find(t);
          if (v == outcome.measurement.values.end()) {
            row.ok = false;
            row.error = fmt::format("{}: declared {} but did not produce it", m->id, trait_id(t));
          } else {
            row.estimate = v->second;
          }
        }
        rows.push_back(std::move(row));
      }
    }
  };
  // More threads than samples is useless; TBB fails on absurd counts.
  const int cores = tbb::this_task_arena::max_concurrency();
  const int jobs = std::clamp(options.jobs > 0 ? options.jobs : cores, 1,
                              std::max(1, std::min<int>(4 * cores, static_cast<int>(chosen.size()))));
  tbb::task_arena arena(jobs);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, chosen.size(), [&](std::size_t k) { work(k); });
  });
  for (auto& rows : per_sample)
    for (auto& r : rows) result.rows.push_back(std::move(r));
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tb
