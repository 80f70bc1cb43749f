// Experiments as versioned data files (results/experiments/*.yaml): the file
// plus the commit replays the run. An experiment synthesises a preset's
// dataset, runs methods over it, sets our metrics beside the figures the
// paper printed, and sweeps noise or density to show how each method
// degrades. `traitbench experiment FILE --out DIR` writes:
//   DIR/data/            the synthetic dataset (manifest + scans)
//   DIR/run/             the main run (results.csv, summary.*, report.md, plots/)
//   DIR/sweeps/<name>/   sweep.csv and plots; runs/<parameter>_<value>/ the
//                        dataset and run of each value
//   DIR/report.md        the experiment's report: paper beside ours, sweep plots
//   DIR/reference_truth.csv   with reference_truth: per sample and trait the
//                        exact and the reference value and the instrument
//   DIR/journal.jsonl    the experiment's journal (harness/journal.hpp's
//                        format): its fingerprint (experiment_fingerprint:
//                        name, file hash, seed, commit) and one line per
//                        finished step (a dataset synthesised)
// and every run step keeps its own journal beside its outputs
// (DIR/run/journal.jsonl; sweeps/<name>/runs/<parameter>_<value>/run/
// journal.jsonl; an option sweep's, which writes no run folder,
// sweeps/<name>/journals/<option>_<value>.jsonl).
//
// Resume (`experiment --resume`): an interrupted experiment goes on where it
// stopped. A dataset whose synthesis finished is kept; a run step's finished
// units come from its journal and are not run again (a finished step runs
// nothing and writes its files again from its journal, the same bytes but
// for seconds), a step cut short runs only what is missing. The folder rule
// is `run`'s: DIR holding another experiment's outputs (a different file,
// seed or commit: DIR/journal.jsonl's fingerprint), or outputs with no
// journal, is refused (tb::Error, Usage, naming what differs) unless
// --force, which removes the experiment's entries there (journal.jsonl,
// report.md, data, run, sweeps, reference_truth.csv) first; the same experiment without --resume
// starts again from nothing. Ctrl-C (SIGINT, SIGTERM) during a run step
// throws ExperimentInterrupted after the step's journal is consistent; no
// report is written from partial data.
// (reading: harness/experiment_spec.cpp; the report's sections:
// harness/experiment_report.cpp; the commit it names: harness/provenance.hpp)
//
// File format (YAML; every key but name and preset optional):
//   name: eggplant-lw
//   description: one line
//   selection: "..."            # the paper's sample selection and how ours follows it (printed
//                                # under the data; absent: the report says no selection is stated)
//   preset: eggplant-kinect      # traitbench list presets
//   count: 20                    # default: the preset's
//   seed: 1
//   sensor: kinect_v2            # default: the preset's
//   plant_cloud: organs          # scene (default) | organs: see SynthOptions
//   methods: "lw.*"              # globs, as for run
//   pipeline: corn-tof           # instead of methods: a named pipeline on the raw scans
//                                # (run --pipeline); settings then address its stages too
//   write_views: true            # synthesise the raw views too (registration pipelines)
//   pose_rotation_error_deg: 0.5 # errors of the rig's reported view poses (registration)
//   pose_translation_error: 0.002   # m
//   settings:                    # option overrides per method id, as run --set ID:key=value
//     area.facet_delaunay: {facet_radius: 0.060}
//   bootstrap: 2000
//   published:                   # one table or a list of them: ../shared/paper-tables CSVs
//     file: eggplant-lw_summary.csv   #   with columns method[, trait][, species][, ...], column
//     metric: r2                 # our metric the published column holds
//     column: published_r2       # default published_<metric>
//     trait: leaf_area           # when the CSV has no trait column
//     group: "sample_{sample}"   # per group: our group named by the CSV's columns ({col})
//     per_item: true             # with group: also each sample's value, as Table I lists leaves
//     method_prefix: "lw."       # the CSV's method names with this prefix are our ids
//     traits: {plant_height: height_extent}     # the CSV's trait names -> ours
//     methods: {plant_height: height.extent}    # the CSV's (or our) trait -> method, when the CSV has no method column
//     n_from: t.csv              # the paper's n per row: its rows in this per-item table
//     select_largest: leaf_area  # also score ours on the paper's n largest items per group
//     unit: cm                   # unit of the published column for dimensional metrics (mae,
//     unit_column: mae_unit      #   rmse, bias): m, cm, mm, cm2, mm2, m2, cm3, deg; or read per row
//   rows:                        # a per-item table (corn-tof Tables 1-2, corn-kinect Table 1):
//     - file: corn-tof_table1_stem.csv   #   the paper's rows, ours beside them in sample order
//       title: "Table 1: stem per plant"
//       item: [plant]            #   the CSV columns that name the paper's item
//       traits: {..}             #   CSV trait -> ours (a trait column), or trait: leaf_angle
//       methods: {stem_height: height.stem}   # CSV (or our) trait -> method
//       truth: truth             #   columns (defaults truth, estimate; error: relative error %,
//       estimate: estimate       #   computed from truth and estimate when absent)
//       error: published_error_pct
//       columns: {angle.ransac_plane: [plane_fit, plane_fit_error_pct]}  # or per-method columns
//       unit_column: unit        #   or unit: cm (the CSV's values; ours shown in it)
//       error_kind: absolute     #   relative (default: |e - t| / t, %) or absolute (|e - t|, the unit)
//                                #   truth: "" / estimate: "" when the paper prints only errors;
//                                #   a species column keeps the preset's species' rows
//   fits:                        # lettuce-kinect Table 3: reference = f(measured)
//     file: lettuce-kinect_table3_fits.csv  # relation, x, y, model, published_formula,
//     relation: reference_kinect            # published_r2, published_rmse, rmse_unit, n
//     map: {kinect_volume: volume.tetra_grid/volume_tissue}   # x -> our method/trait
//   targets:                     # pipelines: what the paper's pipeline achieved on its own plants,
//     - what: leaves_found       #   checked on ours and stated at the top of the report (met or not,
//       sample: 1                #   with the numbers); what: leaves_found (of plant `sample`, 1-based),
//       min: 20                  #   leaves_found_fraction (all plants' found / true), leaf_precision,
//       source: "III-C: 21 of 23, within one"   # leaf_recall, stem_precision, stem_recall, point_rms_m
//                                #   (the last registration step's residual; plant_point_rms_m: over the
//                                #   plant's own points); sample 0 or absent: every
//                                #   plant must hold it (the fraction: the total); min and / or max
//   reference_truth:             # the paper's measuring instruments, per trait (issue 17, point 3):
//     height_relative:           #   the exact truth through each model gives the reference truth
//       instrument: "ruler, by hand"   # that the published tables and fits are scored against (the
//       unit: mm                 #   exact-truth figures beside); DIR/reference_truth.csv lists both.
//       resolution: 1            #   graduation (rounding), in `unit` (default SI; deg for angles)
//       sd: 1                    #   reading error sd, in `unit`
//       relative_sd: 0           #   relative error sd (fraction); bias (unit), relative_bias (fraction)
//       source: "3.1: measured by hand with a ruler; 1 mm graduation and sd ours"
//   sweeps:
//     - name: noise
//       parameter: noise_mm      # noise_mm | density_per_mm2 | keep_fraction | option
//       values: [0, 0.5, 1, 2, 3]
//       sensor: ideal
//       noise_mm: 0              # the fixed values of the other parameters
//       density_per_mm2: 1
//       count: 20
//       metric: mape             # plotted against the parameter, per method and trait
//     - name: gpt_mu             # an option sweep: the main data, one method glob,
//       parameter: option        # `--set option=value` per value (no new data)
//       method: area.gpt_mesh
//       option: mu
//       values: [2.5, 5, 10]
//       settings: {area.gpt_mesh: {mls_radius: 0}}   # over the experiment's, this sweep only
//     - name: reference_error    # the main run's estimates (not run again) scored against the
//       parameter: reference_scale   # reference truth with every instrument's error times
//       values: [0, 0.5, 1, 2, 4]    # each value (0: the exact truth, 1: the protocol)
//       metric: mape
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/executor.hpp"
#include "harness/progress.hpp"
#include "harness/reference_truth.hpp"
#include "synthetic/presets.hpp"

namespace tb {

struct SweepSpec {
  std::string name;
  std::string parameter;  // noise_mm, density_per_mm2, keep_fraction, option, reference_scale
  std::vector<double> values;
  std::optional<SensorKind> sensor;
  double noise_mm = 0.0;
  double density_per_mm2 = 1.0;
  double keep_fraction = 1.0;
  int count = 0;  // 0: the experiment's
  std::string metric = "mape";
  std::string method, option;  // parameter "option": a method glob and its option
  std::map<std::string, std::map<std::string, std::string>> settings;  // over the experiment's, this sweep only
};

struct PublishedSpec {
  std::string file;           // relative to the paper-tables folder
  std::string metric = "r2";  // our metric name the published column holds
  std::string method_prefix;  // prepended to the CSV's method names
  std::string column;         // default "published_" + metric
  std::string trait;          // fixed trait when the CSV has no trait column
  std::string group;          // pattern naming our group from CSV columns, "{col}"
  bool per_item = false;      // with group: list each sample's value per group
  std::map<std::string, std::string> traits;   // CSV trait name -> our trait id
  std::map<std::string, std::string> methods;  // CSV trait name (or our trait id) -> method id (CSV without a method column)
  std::string unit, unit_column;               // the published column's unit (dimensional metrics)
  // The paper's n of each row (issue 17: both sides' n): the row's `n`
  // column when the table has one; else, with n_from, the rows of that
  // per-item table (same folder) that agree with the row on every column
  // the two tables share (Table I's averages: the leaves of Table I's
  // per-leaf rows of the same method, species and sample).
  std::string n_from;
  // The paper's own selection (issue 17, point 3): with group and the
  // paper's n, ours is also scored on the n items of each group with the
  // largest true value of this trait among the items delivered (not the
  // leaves a pipeline did not find): mvs-ornamentals III-D "We select
  // segmented leaves that are large enough" (12 / 11 / 8 / 8). Empty: no
  // second table.
  std::string select_largest;
};

struct RowsSpec {
  std::string file, title;     // file relative to the paper-tables folder
  std::vector<std::string> item;               // CSV columns naming the paper's item
  std::string trait;                           // fixed trait (no trait column)
  std::map<std::string, std::string> traits;   // CSV trait name -> our trait id
  std::map<std::string, std::string> methods;  // CSV trait (or our trait id) -> method id
  std::string truth = "truth", estimate = "estimate", error;  // columns; error empty: computed
  std::map<std::string, std::pair<std::string, std::string>> columns;  // method -> (estimate, error) columns
  std::string unit, unit_column;
  bool absolute = false;       // error_kind: absolute (|e - t|) instead of relative (%)
};

struct FitsSpec {
  std::string file;      // relative to the paper-tables folder
  std::string relation;  // rows of this relation
  std::map<std::string, std::string> map;  // CSV x name -> "method/trait"
};

// A pipeline target (issue 16): a per-plant segmentation or registration
// figure with its bound and where the paper gives it.
struct TargetSpec {
  std::string what;    // leaves_found | leaves_found_fraction | leaf_precision | leaf_recall | stem_precision |
                       // stem_recall | point_rms_m |
                       // plant_point_rms_m (the plant's own points, views with labels)
  int sample = 0;      // 1-based plant in the run's order; 0: every plant (the fraction: the total)
  std::optional<double> min, max;
  std::string source;  // the paper's figure the bound derives from
};

struct ExperimentSpec {
  std::string name, description, preset;
  std::string selection;  // the paper's selection of samples and ours (empty: not stated)
  int count = 0;
  std::uint64_t seed = 1;
  std::optional<SensorKind> sensor;
  std::string methods = "*";
  std::string pipeline;  // empty: methods
  bool write_views = false;
  double pose_rotation_error_deg = 0.0, pose_translation_error = 0.0;
  std::map<std::string, std::map<std::string, std::string>> settings;  // method id -> key -> value
  int bootstrap = 2000;
  std::string plant_cloud = "scene";
  std::vector<PublishedSpec> published;
  std::vector<FitsSpec> fits;
  std::vector<RowsSpec> rows;
  std::vector<SweepSpec> sweeps;
  std::vector<TargetSpec> targets;
  // The paper's measuring protocol per trait (issue 17, point 3): where set,
  // the published tables and fits are scored against the reference truth,
  // the exact-truth figures beside them (harness/reference_truth.hpp).
  ReferenceProtocol reference_truth;
  std::string file_hash;  // FNV-1a 64 of the file's bytes (read_experiment): the fingerprint's
};

// Throws tb::Error (Input) naming the file, the key and the value.
[[nodiscard]] ExperimentSpec read_experiment(const std::filesystem::path& path);

struct ExperimentContext {
  std::filesystem::path paper_tables;  // for `published`
  std::string command_line;
  int jobs = 0;
  ExecutionPolicy execution;     // every run's units (harness/executor.hpp)
  Progress* progress = nullptr;  // the progress line of synth and each run
  bool resume = false;           // go on with the interrupted experiment in DIR (see above)
  bool force = false;            // DIR holds another experiment's outputs: remove them and run
};

// What makes an experiment this experiment, for DIR/journal.jsonl: its
// name, the hash of its file's bytes, its seed and the source commit.
[[nodiscard]] nlohmann::json experiment_fingerprint(const ExperimentSpec& spec);

// A run step stopped by SIGINT or SIGTERM: its journal holds what finished;
// `experiment --resume` goes on (the command exits 130).
struct ExperimentInterrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs everything and writes DIR as described above; returns the report
// text. Throws tb::Error (Usage) under the folder rule above, and
// ExperimentInterrupted.
std::string run_experiment(const ExperimentSpec& spec, const std::filesystem::path& out,
                           const ExperimentContext& context);

}  // namespace tb
