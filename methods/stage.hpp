// The interface of a processing stage: one step that turns raw scans into
// what methods measure (methods.md, "Stages that turn raw scans into
// leaves"): filters, segmentation, registration, smoothing. A stage has the
// same discipline as a method: an id (`fam.name`: `filter.`, `seg.`, `reg.`,
// `smooth.`, living in methods/stage/fam/name.{hpp,cpp}), its paper and
// section, options declared once (methods/options.hpp) and clear errors
// naming the value (the harness prefixes the stage id).
//
// A stage edits a Sample in place: it may replace `cloud` (the points the
// next stage and the methods see: after a segmentation, the plant) and put
// the point sets it separated into `parts` under documented names ("soil",
// "in_pot_plant", "pot", "non_plant", ...), where later stages and methods
// find them. Point attributes (colours, normals, labels) travel with the
// points they belong to, so that a synthetic sample's true labels can score
// a segmentation afterwards.
//
// A pipeline (harness/pipeline.hpp) is a named sequence of stages, each with
// settings, followed by methods; methods/stage/catalogue.cpp lists every
// stage.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "core/sample.hpp"
#include "methods/catalogue.hpp"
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

// What a stage is, apart from its options and its function.
struct StageInfo {
  std::string id = {};
  Citation citation = {};
  std::string summary = {};          // one line: what it does
  bool deterministic = true;         // same sample + seed -> same result
};

struct Stage : StageInfo {
  std::vector<OptionSpec> options;   // from the options struct's table()
  // Throws tb::Error naming the value it declined.
  std::function<void(Sample&, const StageCall&, StageReport&)> apply;
};

// The catalogue entry of a typed stage: `fn(Sample&, const Opts&,
// StageReport&)` or `fn(Sample&, const Opts&, std::uint64_t seed,
// StageReport&)`; the options come from Opts::table(), bound from the call's
// settings.
template <class Opts, class Fn>
[[nodiscard]] Stage make_stage(StageInfo info, Fn fn) {
  Stage s;
  static_cast<StageInfo&>(s) = std::move(info);
  s.options = Opts::table().specs();
  s.apply = [fn = std::move(fn)](Sample& sample, const StageCall& call, StageReport& report) {
    const Opts options = Opts::table().apply(call.settings);
    if constexpr (std::is_invocable_v<const Fn&, Sample&, const Opts&, std::uint64_t, StageReport&>)
      fn(sample, options, call.seed, report);
    else
      fn(sample, options, report);
  };
  return s;
}

// Throws tb::Error (Usage) when a stage has no apply function or no
// citation (Catalogue::add calls it).
void check_entry(const Stage& stage);

class StageCatalogue : public Catalogue<Stage> {
 public:
  StageCatalogue() : Catalogue("stage") {}
};

// Every built-in stage (methods/stage/catalogue.cpp).
[[nodiscard]] const StageCatalogue& builtin_stages();

// Runs one stage: validates the settings against its options first, then
// applies it. Throws what the stage throws, its message prefixed with the
// stage id.
StageReport apply_stage(const Stage& stage, Sample& sample, const StageCall& call);

}  // namespace tb
