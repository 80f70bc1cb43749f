#include "methods/stage.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace tb {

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

void check_entry(const Stage& stage) {
  if (!stage.apply) fail_usage("stage catalogue: stage " + stage.id + " has no apply function");
  if (stage.citation.paper.empty()) fail_usage("stage catalogue: stage " + stage.id + " has no citation");
}

StageReport apply_stage(const Stage& stage, Sample& sample, const StageCall& call) {
  validate_settings(stage.id, stage.options, call.settings);
  StageReport report;
  try {
    stage.apply(sample, call, report);
  } catch (const Error& e) {
    throw Error(e.kind(), with_owner(stage.id, e.what()));
  }
  return report;
}

}  // namespace tb
