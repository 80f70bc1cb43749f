// The interface of a processing stage: one step that turns raw scans into
// what methods measure (methods.md, "Stages that turn raw scans into
// leaves"): filters, segmentation, registration, smoothing. A stage has the
// same discipline as a method: an id (family prefix: `filter.`, `seg.`,
// `reg.`, `smooth.`), its paper and section, options with the paper's
// defaults and ranges, and clear errors naming itself and the value.
//
// A stage edits a Sample in place: it may replace `cloud` (the points the
// next stage and the methods see: after a segmentation, the plant) and put
// the point sets it separated into `parts` under documented names ("soil",
// "in_pot_plant", "pot", "non_plant", ...), where later stages and methods
// find them. Point attributes (colours, normals, labels) travel with the
// points they belong to, so that a synthetic sample's true labels can score
// a segmentation afterwards.
//
// A pipeline (issue 6) is a named sequence of stages, each with settings,
// followed by methods; stages are registered explicitly, like methods.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/sample.hpp"
#include "methods/method.hpp"
#include "methods/options.hpp"

namespace tb {

// Organ parts a leaf segmentation leaves in Sample::parts: predicted leaves
// "leaf_001", "leaf_002", ... (numbered from 1 in the stage's own order, no
// gaps) and "stem". Their points keep the input's attributes, the true
// labels included, so that organ matching (harness/organ_match.hpp) scores
// every pipeline the same way. A stage that segments leaves replaces any
// leaf parts an earlier stage left.
inline constexpr const char* kPartStem = "stem";
// Points on the stem's centre line, bottom to top, where a stage models one
// (seg.corn_leaf_cut: the slice-ellipse centres through which corn-tof's L
// is fitted, 2.2); leaf angle methods take it as the stem axis.
inline constexpr const char* kPartStemAxis = "stem_axis";
[[nodiscard]] std::string leaf_part_name(int number);      // 1 -> "leaf_001"
[[nodiscard]] bool is_leaf_part(const std::string& name);  // "leaf_" followed by digits
// Removes every leaf part from `sample.parts`.
void clear_leaf_parts(Sample& sample);

struct StageCall {
  Settings settings;        // key=value overrides of the stage's options
  std::uint64_t seed = 0;   // for every random choice the stage makes
};

// What a stage says about one sample: counts and fitted values for the
// report ("soil: 812 points", "cone apex z = 0.31 m").
struct StageReport {
  std::vector<std::string> notes;
  std::map<std::string, double> values;  // SI; named diagnostics
};

struct Stage {
  std::string id;
  Citation citation;
  std::string summary;               // one line: what it does
  std::vector<OptionSpec> options;   // with defaults and ranges
  bool deterministic = true;         // same sample + seed -> same result
  // Throws tb::Error naming the stage and the value it declined.
  std::function<void(Sample&, const StageCall&, StageReport&)> apply;
};

class StageRegistry {
 public:
  // Throws tb::Error (Usage) on a duplicate id or an incomplete stage.
  void add(Stage stage);
  // Throws tb::Error (Usage) listing the known ids when `id` is unknown.
  [[nodiscard]] const Stage& get(const std::string& id) const;
  [[nodiscard]] const Stage* find(const std::string& id) const noexcept;
  [[nodiscard]] std::vector<const Stage*> all() const;

 private:
  std::map<std::string, Stage> stages_;
};

// The registry with every built-in stage.
[[nodiscard]] const StageRegistry& builtin_stages();
void register_builtin_stages(StageRegistry& registry);

// Runs one stage: validates the settings against its options first, then
// applies it. Throws what the stage throws.
StageReport apply_stage(const Stage& stage, Sample& sample, const StageCall& call);

}  // namespace tb
