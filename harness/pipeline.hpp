// Named pipelines (issue 6; methods.md "Stages that turn raw scans into
// leaves"): a paper's sequence of stages followed by its measurements, run
// from raw scans to per-plant and per-leaf traits with
//   traitbench run --pipeline NAME --dataset DIR --out OUT
//
// What a plant pipeline run does with a dataset (a leaf pipeline runs its
// stages and leaf methods on each leaf row instead):
//   plants     each distinct scan file is one plant: its plant row (level
//              plant, no label) when the manifest has one, else a plant made
//              from the file itself (a labelled real file listed only by its
//              leaf rows). Leaf rows of the same file (with a label) are the
//              true leaves, and their truth scores the matched leaves.
//   stages     applied in order to the plant sample; a step marked per_view
//              is applied to each raw view's cloud instead (corn-tof 2.1.2
//              filters each view before merging), one marked per_leaf to
//              each predicted leaf part (corn-tof 2.3.4 smooths each leaf). A stage that throws stops
//              that plant: its rows fail with the stage's message; the other
//              plants go on.
//   methods    plant-level methods measure the final plant sample (its
//              cloud and parts); leaf-level methods measure each predicted
//              leaf part that matched a true leaf (harness/organ_match.hpp),
//              as a leaf Sample whose part "stem" holds the plant's stem for
//              methods that need it (angle.ransac_plane's stem axis; the
//              plant cloud itself is not copied per leaf). Leaf rows carry the true
//              leaf's sample id and truth: measurement error on matched
//              leaves only, kept apart from matching failures, which
//              segmentation.csv counts.
//   outputs    the run files of design.md (results.csv, summary.csv,
//              summary.json, report.md, plots) plus segmentation.csv (per
//              plant: leaves true / predicted / found, point precision and
//              recall), matches.csv (per predicted leaf), stages.csv (per
//              plant x stage: seconds, points in and out, the stage's named
//              values such as registration residuals), and a pipeline
//              section in report.md.
// Each plant is one work unit of the executor (harness/executor.hpp).
// Seeds: every stage and method call gets derive_seed(run seed, plant id,
// step), so results do not depend on --jobs.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "datasets/manifest.hpp"
#include "harness/executor.hpp"
#include "harness/journal.hpp"
#include "harness/progress.hpp"
#include "harness/organ_match.hpp"
#include "harness/result_rows.hpp"
#include "methods/method.hpp"
#include "methods/stage.hpp"

namespace tb {

struct PipelineStep {
  std::string stage;     // stage id
  Settings settings;     // the paper's values where they differ from the stage's defaults
  bool per_view = false; // apply to each raw view's cloud (before registration merges them)
  bool optional_without_views = false;  // registration steps: skipped when the sample has no views
  bool per_leaf = false; // apply to each predicted leaf part (corn-tof 2.3.4 smooths each leaf)
};

struct PipelineMeasure {
  std::string method;  // method id; its level decides plant or predicted-leaf samples
  Settings settings;
};

struct Pipeline {
  std::string name;          // "lettuce-kinect"
  // Plant: the units are plants (see above). Leaf: the units are the
  // dataset's leaf rows, each a segmented leaf (eggplant-lw measured leaves
  // segmented by hand): the stages clean it and leaf methods measure it.
  Level level = Level::Plant;
  Citation citation;         // paper and sections the sequence follows
  std::string summary;       // one line
  std::vector<PipelineStep> steps;
  std::vector<PipelineMeasure> measures;
  std::vector<std::string> choices;  // where the sequence is ours, one line each
};

[[nodiscard]] const std::vector<Pipeline>& builtin_pipelines();

// Methods run on their own whose paper's pipeline cleans the points first
// (issue 17, point 3): for each built-in pipeline of a method's own paper
// (the same Citation::paper) that measures it and runs filter.* or smooth.*
// stages, one line naming those methods, the stages and the command that
// applies them. Empty when no method given has such a pipeline. For the
// reports of runs and experiments without --pipeline.
[[nodiscard]] std::vector<std::string> preprocessing_notes(const std::vector<std::string>& method_ids);
// Throws tb::Error (Usage) listing the known names.
[[nodiscard]] const Pipeline& find_pipeline(const std::string& name);

// Every stage and method exists and every setting is valid for it; throws
// tb::Error (Usage) naming the pipeline, the step and the problem.
void validate_pipeline(const Pipeline& pipeline, const StageCatalogue& stages, const MethodCatalogue& methods);

struct PipelineOptions {
  std::uint64_t seed = 1;
  int jobs = 0;
  // Overrides "ID:key=value" for a stage or a method of the pipeline, by id.
  std::map<std::string, Settings> settings;
  Shard shard;  // of the plants
  ExecutionPolicy execution;      // worker processes, --timeout, --memory-limit
  Journal* journal = nullptr;     // records finished plants; a resumed one's are not run again
  Progress* progress = nullptr;   // the progress line
};

// One stage applied to one plant.
struct StageRecord {
  std::string plant_id;
  std::size_t step = 0;       // position in the pipeline
  std::string stage;
  bool ok = false;
  std::string error;
  double seconds = 0.0;
  std::size_t points_in = 0, points_out = 0;  // cloud (or summed view clouds for per_view and registration steps)
  StageReport report;
};

struct PlantRecord {
  std::string plant_id;
  std::string group, species;
  bool ok = false;            // every stage ran
  std::string error;
  std::size_t points = 0;     // after the last stage
  std::optional<SegmentationScore> segmentation;  // when a seg.* stage ran and the reference had labels
  // The dataset's leaf rows of a plant that stopped (its true leaves, all
  // not found); 0 otherwise (segmentation->leaves_true counts them then).
  std::size_t listed_leaves = 0;
};

struct PipelineResult {
  std::string pipeline;
  RunResult run;                       // rows in plant order, then plant methods, then matched leaves
  std::vector<PlantRecord> plants;
  std::vector<StageRecord> stages;     // plant order, then step order
  std::map<std::string, Settings> overrides;  // the run's settings over the pipeline's
};

// A step's or measure's settings in a run: the pipeline's, then the run's
// overrides for that stage or method id.
[[nodiscard]] Settings with_overrides(const Settings& base, const std::map<std::string, Settings>& overrides,
                                      const std::string& id);

// One plant of the dataset as a plant pipeline sees it (see above): its
// source and the leaf rows of the same file. A leaf pipeline's plants are
// the dataset's leaf rows.
struct PlantSource {
  SampleSource source;
  std::vector<const SampleSource*> leaves;  // into the dataset
};
// In the dataset's order; throws tb::Error (Input) when two plant rows read
// the same file.
[[nodiscard]] std::vector<PlantSource> plants_of(const Dataset& dataset, Level level);

// What plant units read: the pipeline, its stages and methods (in step and
// measure order) and the dataset's plants.
struct PipelineRunContext {
  const Pipeline* pipeline = nullptr;
  std::vector<const Stage*> stages;
  std::vector<const Method*> methods;
  std::vector<PlantSource> plants;
};
// Validates the pipeline and the options' overrides (tb::Error (Usage)
// naming what is wrong) and finds the plants. `dataset` must outlive it.
[[nodiscard]] PipelineRunContext pipeline_context(const Pipeline& pipeline, const Dataset& dataset,
                                                  const PipelineOptions& options);

// A pipeline's unit: every stage and measurement of the pipeline on one plant.
struct PlantUnit {
  std::size_t plant = 0;      // position in the context's plants
  std::string plant_id;       // that plant's id (checked)
  std::string pipeline;       // pipeline name (checked)
  std::uint64_t seed = 0;     // the run seed: each call's seed derives from it, the plant (or leaf) and the step
  std::vector<Settings> step_settings;     // per step: the pipeline's settings with the run's overrides
  std::vector<Settings> measure_settings;  // per measure, likewise
  [[nodiscard]] std::size_t batch() const { return plant; }
};

struct PlantUnitOutput {
  PlantRecord plant;
  std::vector<StageRecord> stages;  // step order; up to the step that failed
  std::vector<ResultRow> rows;      // plant methods, then matched leaves x leaf methods
};

// The shard's plants in order.
[[nodiscard]] std::vector<PlantUnit> plan_plant_units(const PipelineRunContext& context, const PipelineOptions& options);
[[nodiscard]] PlantUnitOutput run_plant_unit(const PlantUnit& unit, const PipelineRunContext& context);
// The output of a unit whose run threw, crashed or timed out: the plant
// failed with `message`, its methods' rows failed (with `failure`) as after
// a failed stage.
[[nodiscard]] PlantUnitOutput failed_plant_unit(const PlantUnit& unit, const PipelineRunContext& context,
                                                const std::string& message, Failure failure = Failure::Error);

[[nodiscard]] PipelineResult run_pipeline(const Pipeline& pipeline, const Dataset& dataset,
                                          const PipelineOptions& options);

// The extra files and report section of a pipeline run (see above;
// harness/pipeline_outputs.cpp).
[[nodiscard]] std::string segmentation_csv(const PipelineResult& result);
[[nodiscard]] std::string matches_csv(const PipelineResult& result);
[[nodiscard]] std::string stages_csv(const PipelineResult& result);
[[nodiscard]] std::string pipeline_report_md(const Pipeline& pipeline, const PipelineResult& result);

}  // namespace tb
