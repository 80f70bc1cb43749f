#include "harness/run.hpp"

#include <algorithm>
#include <chrono>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/random.hpp"
#include "harness/unit_json.hpp"

namespace tb {

std::vector<MethodUnit> plan_method_units(const Dataset& dataset, const std::vector<const Method*>& methods,
                                          const RunOptions& options) {
  std::vector<MethodUnit> units;
  for (std::size_t i = 0; i < dataset.samples.size(); ++i) {
    if (!options.shard.takes(i)) continue;
    const SampleSource& src = dataset.samples[i];
    for (const auto* m : methods) {
      if (m->level != src.meta.level) continue;
      MethodUnit unit;
      unit.sample = i;
      unit.sample_id = src.meta.id;
      unit.method = m->id;
      if (auto it = options.settings.find(m->id); it != options.settings.end()) unit.settings = it->second;
      unit.seed = derive_seed(options.seed, src.meta.id, m->id);
      units.push_back(std::move(unit));
    }
  }
  return units;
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

  for (std::size_t i = 0; i < dataset.samples.size(); ++i) result.samples += options.shard.takes(i);
  const MethodRunContext context{&dataset, methods};
  const auto units = plan_method_units(dataset, methods, options);
  UnitHooks<MethodUnitOutput> hooks;
  if (options.journal)
    for (std::size_t k = 0; k < units.size(); ++k)
      if (const auto* done = options.journal->find(nlohmann::json(units[k])))
        hooks.done[k] = done->get<MethodUnitOutput>();
  if (options.progress) options.progress->start(units.size(), hooks.done.size());
  hooks.finished = [&](std::size_t k, const MethodUnitOutput& out) {
    if (options.journal) options.journal->append(nlohmann::json(units[k]), nlohmann::json(out));
    if (options.progress) {
      const bool failed = std::any_of(out.rows.begin(), out.rows.end(), [](const ResultRow& r) { return !r.ok; });
      options.progress->unit_done(failed, units[k].method, out.rows.empty() ? 0.0 : out.rows.front().seconds);
    }
  };
  auto ex = execute_units<SampleCache>(
      units, options.jobs, options.execution,
      [&](const MethodUnit& unit, SampleCache& cache) { return run_method_unit(unit, context, cache); },
      [&](const MethodUnit& unit, const std::string& message, Failure failure) {
        return failed_method_unit(unit, context, message, failure);
      },
      std::move(hooks));
  if (options.progress) options.progress->finish();
  for (std::size_t k = 0; k < units.size(); ++k) {
    if (!ex.ended[k]) {
      ++result.units_missing;
      continue;
    }
    for (auto& r : ex.outputs[k].rows) result.rows.push_back(std::move(r));
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tb
