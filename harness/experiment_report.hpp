// The sections of an experiment's report.md (experiment.hpp): the main run's
// segmentation and registration tables, the paper's printed figures, rows and
// fitted models beside ours, and each sweep's plots and table. Internal to the
// experiment runner (harness/experiment.cpp).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "harness/experiment.hpp"
#include "harness/pipeline.hpp"
#include "harness/plots.hpp"
#include "harness/run.hpp"
#include "harness/summary.hpp"

namespace tb::internal {

// Our dataset + run for one configuration.
struct Configured {
  RunResult run;
  std::vector<SummaryRow> summary;
  std::string segmentation_md;  // pipelines: leaves found per plant
  std::string registration_md;  // pipelines with a reg.* stage: residual per plant
  std::string targets_md;       // pipelines with targets: met or not, with the numbers
};

// Per plant: leaves found of leaves true (mvs-ornamentals III-C's count) and
// the point precision / recall of leaf and stem (III-B); "" when no plant
// was scored or stopped.
[[nodiscard]] std::string segmentation_table(const PipelineResult& result);
// The experiment's targets (ExperimentSpec::targets) checked on the run: a
// table of figure, bound, ours and met / not met, headed by how many were
// not met; "" without targets.
[[nodiscard]] std::string targets_section(const ExperimentSpec& e, const PipelineResult& result);
// Per plant and registration step: the residual against the true poses; ""
// without a registration step.
[[nodiscard]] std::string registration_table(const PipelineResult& result);

// The experiment's reference_truth protocol: per trait the instrument model,
// its source, and how far the reference truth of the main run's samples lies
// from the exact truth; "" without one.
[[nodiscard]] std::string reference_truth_section(const ExperimentSpec& e, const Configured& main);

// The paper's figures (`published`), rows (`rows`) and fitted models (`fits`)
// beside ours; the tables are read from context.paper_tables. With the
// experiment's reference_truth, `published` and `fits` score ours against the
// reference truth and show the exact-truth figures beside (labelled).
[[nodiscard]] std::string published_section(const ExperimentSpec& e, const PublishedSpec& p, const Configured& main,
                                            const ExperimentContext& context);

[[nodiscard]] std::string rows_section(const ExperimentSpec& e, const RowsSpec& spec, const Configured& main,
                                       const ExperimentContext& context);
[[nodiscard]] std::string fits_section(const ExperimentSpec& e, const FitsSpec& f, const Configured& main,
                                       const ExperimentContext& context);

// What a sweep measured: one curve per (method, trait), and for a pipeline
// swept at an option, one table row per value (leaves found, registration).
struct SweepCurves {
  std::map<std::pair<std::string, Trait>, PlotSeries> curves;
  // The signed relative error (metric mpe) at the same points: beside a
  // MAPE it shows when errors of both signs cancel (issue 17, point 4).
  std::map<std::pair<std::string, Trait>, PlotSeries> signed_curves;
  std::string pipeline_rows;
};

// The sweep's section; writes its plots (sweeps/<name>/<trait>.png) under `out`.
[[nodiscard]] std::string sweep_section(const ExperimentSpec& e, const SweepSpec& sweep, const SweepCurves& measured,
                                        const std::filesystem::path& out);

}  // namespace tb::internal
