// `traitbench list TOPIC [--options]`: the catalogues, traits, metrics,
// presets and pipelines, one line each (design.md: `list methods` is a
// contract), or docs/catalogue.md.
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/format.hpp"
#include "harness/catalogue_docs.hpp"
#include "harness/commands/commands.hpp"
#include "harness/metrics.hpp"
#include "harness/pipeline.hpp"
#include "synthetic/presets.hpp"

namespace tb {

int list_command(const ListArgs& a) {
  const std::string& what = a.topic;
  if (what == "methods") {
    fmt::print("{}", methods_listing(a.with_options));
  } else if (what == "docs") {
    fmt::print("{}", catalogue_markdown());
  } else if (what == "traits") {
    for (const auto& t : all_traits())
      fmt::print("{}\t{}\t{}\t{}\t{}\t{}\n", t.id, si_unit(t.quantity), level_name(t.level), t.definition,
                 t.negligible, t.negligible_basis);
  } else if (what == "metrics") {
    for (const auto& m : metric_infos())
      fmt::print("{}\t{}\t{}\n", m.name,
                 m.better == Better::Higher         ? std::string("higher is better")
                 : m.better == Better::Lower        ? std::string("lower is better")
                 : m.better == Better::TowardTarget ? fmt::format("closer to {} is better", format_shortest(m.target))
                                                    : std::string("a count"),
                 m.definition);
  } else if (what == "presets") {
    // name, level, sensor, count, one line (synthetic/crops/NAME.yaml).
    for (const auto& p : all_presets())
      fmt::print("{}\t{}\t{}\t{}\t{}\n", p.name, p.plants ? "plant" : "leaf", sensor_name(p.sensor), p.count,
                 p.description);
  } else if (what == "stages") {
    fmt::print("{}", stages_listing(a.with_options));
  } else if (what == "pipelines") {
    for (const auto& p : builtin_pipelines()) {
      std::string steps;
      for (const auto& st : p.steps) steps += (steps.empty() ? "" : ",") + st.stage;
      std::string methods;
      for (const auto& m : p.measures) methods += (methods.empty() ? "" : ",") + m.method;
      fmt::print("{}\t{}\t{}\t{}\t{}\n", p.name, level_name(p.level), steps, methods, p.citation.text());
    }
  } else {
    fail_usage(fmt::format("list: unknown topic '{}' (known: methods, traits, metrics, presets, stages, pipelines, docs)",
                           what));
  }
  return 0;
}

}  // namespace tb
