#include "harness/pipeline_file.hpp"

#include "core/yaml.hpp"

namespace tb {
namespace {

using yaml::Value;

Settings settings_of(const Value& v) { return v.get<Settings>("settings", {}); }

PipelineStep read_step(const Value& v) {
  v.expect_keys({"stage", "settings", "per_view", "per_leaf", "optional_without_views"});
  PipelineStep s;
  s.stage = v.required<std::string>("stage");
  s.settings = settings_of(v);
  s.per_view = v.get<bool>("per_view", false);
  s.per_leaf = v.get<bool>("per_leaf", false);
  s.optional_without_views = v.get<bool>("optional_without_views", false);
  return s;
}

PipelineMeasure read_measure(const Value& v) {
  if (v.is_scalar()) return {v.as<std::string>(), {}};
  v.expect_keys({"method", "settings"});
  return {v.required<std::string>("method"), settings_of(v)};
}

}  // namespace

Pipeline parse_pipeline(std::string_view text, const std::string& name) {
  const Value root(yaml::parse_text(text, name, "pipeline"));
  root.expect_keys({"name", "level", "citation", "summary", "steps", "measures", "choices"});
  Pipeline p;
  p.name = root.required<std::string>("name");
  const std::string level = root.get<std::string>("level", "plant");
  if (level != "plant" && level != "leaf") root.fail_at("level", "'" + level + "' (known: plant, leaf)");
  p.level = level == "leaf" ? Level::Leaf : Level::Plant;
  const Value citation = root.at("citation");
  citation.expect_keys({"paper", "section"});
  p.citation = {citation.required<std::string>("paper"), citation.required<std::string>("section")};
  p.summary = root.required<std::string>("summary");
  for (const auto& step : root.at("steps").items()) p.steps.push_back(read_step(step));
  if (const auto measures = root.find("measures"))
    for (const auto& m : measures->items()) p.measures.push_back(read_measure(m));
  p.choices = root.get<std::vector<std::string>>("choices", {});
  return p;
}

}  // namespace tb
