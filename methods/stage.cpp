#include "methods/stage.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace tb {
namespace {

std::string known_ids(const std::map<std::string, Stage>& stages) {
  std::string s;
  for (const auto& [id, st] : stages) s += (s.empty() ? "" : ", ") + id;
  return s.empty() ? "none" : s;
}

}  // namespace

std::string leaf_part_name(int number) { return fmt::format("leaf_{:03d}", number); }

bool is_leaf_part(const std::string& name) {
  if (name.size() <= 5 || name.compare(0, 5, "leaf_") != 0) return false;
  for (std::size_t i = 5; i < name.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return false;
  return true;
}

void clear_leaf_parts(Sample& sample) {
  for (auto it = sample.parts.begin(); it != sample.parts.end();)
    it = is_leaf_part(it->first) ? sample.parts.erase(it) : std::next(it);
}

void StageRegistry::add(Stage stage) {
  if (stage.id.empty()) fail_usage("stages: a stage has an empty id");
  if (!stage.apply) fail_usage("stages: stage " + stage.id + " has no apply function");
  if (stage.citation.paper.empty()) fail_usage("stages: stage " + stage.id + " has no citation");
  if (stages_.count(stage.id)) fail_usage("stages: duplicate stage id " + stage.id);
  auto id = stage.id;
  stages_.emplace(std::move(id), std::move(stage));
}

const Stage* StageRegistry::find(const std::string& id) const noexcept {
  const auto it = stages_.find(id);
  return it == stages_.end() ? nullptr : &it->second;
}

const Stage& StageRegistry::get(const std::string& id) const {
  if (const auto* s = find(id)) return *s;
  fail_usage(fmt::format("unknown stage '{}' (known: {})", id, known_ids(stages_)));
}

std::vector<const Stage*> StageRegistry::all() const {
  std::vector<const Stage*> out;
  for (const auto& [id, s] : stages_) out.push_back(&s);
  return out;
}

StageReport apply_stage(const Stage& stage, Sample& sample, const StageCall& call) {
  validate_settings(stage.id, stage.options, call.settings);
  StageReport report;
  stage.apply(sample, call, report);
  return report;
}

// Families registered from their own files.
void register_lettuce_stages(StageRegistry& registry);
void register_filter_stages(StageRegistry& registry);        // methods/stage/filter_stages.cpp
void register_registration_stages(StageRegistry& registry);  // methods/stage/registration_stages.cpp
void register_mvs_stages(StageRegistry& registry);           // methods/stage/mvs_stages.cpp
void register_corn_stages(StageRegistry& registry);          // methods/stage/corn_stages.cpp

void register_builtin_stages(StageRegistry& registry) {
  register_lettuce_stages(registry);
  register_filter_stages(registry);
  register_registration_stages(registry);
  register_mvs_stages(registry);
  register_corn_stages(registry);
}

const StageRegistry& builtin_stages() {
  static const StageRegistry registry = [] {
    StageRegistry r;
    register_builtin_stages(r);
    return r;
  }();
  return registry;
}

}  // namespace tb
