#include "harness/run.hpp"

#include <algorithm>
#include <chrono>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/random.hpp"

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
  auto outputs = execute_units<SampleCache>(
      plan_method_units(dataset, methods, options), options.jobs,
      [&](const MethodUnit& unit, SampleCache& cache) { return run_method_unit(unit, context, cache); },
      [&](const MethodUnit& unit, const std::string& message) { return failed_method_unit(unit, context, message); });
  for (auto& out : outputs)
    for (auto& r : out.rows) result.rows.push_back(std::move(r));
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tb
