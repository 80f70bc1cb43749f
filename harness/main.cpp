// The traitbench command line (design.md, "Contracts"):
//   traitbench list methods|traits|metrics|presets|stages|pipelines
//   traitbench measure --method ID [--set key=value ...] [--unit m|cm|mm] [--label N] FILE
//   traitbench run [--dataset DIR] [--methods GLOB[,GLOB...]] [--out OUT] [--jobs N] [--seed S]
//                  [--set [ID:]key=value ...] [--shard i/N]
//   traitbench run --pipeline NAME --dataset DIR [--out OUT] [--jobs N] [--seed S] [--set [ID:]key=value ...]
//   traitbench merge --out OUT [--dataset DIR] SHARD_OUT...
//   traitbench synth --preset NAME [--count N] [--seed S] --out DIR [--sensor kinect_v2|sr4000|mvs|ideal]
//                    [--write-meshes] [--write-views] [--jobs N] [--plant-cloud scene|organs]
//   traitbench render --preset NAME [--sample K] [--seed S] [--sensor ...] --out FILE.png
//   traitbench register --views DIR --out CLOUD.ply [--axis] [--icp] [--picture FILE.png] [--set STAGE.KEY=VALUE ...]
//   traitbench experiment FILE.yaml --out DIR [--jobs N]
//   traitbench compare BASELINE CURRENT [--relative R] [--absolute A]   (exit 1 on a regression)
//   traitbench audit [DIR] [--json] [--strict]
// Exit status: 0 done (a method that declined its data is a result, not a
// failure of the command); 1 unreadable input or a failed write; 2 usage.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/parse.hpp"
#include "datasets/manifest.hpp"
#include "datasets/read.hpp"
#include "harness/audit.hpp"
#include "harness/catalogue_docs.hpp"
#include "harness/compare.hpp"
#include "harness/experiment.hpp"
#include "harness/json_numbers.hpp"
#include "harness/merge.hpp"
#include "harness/register_cli.hpp"
#include "harness/metrics.hpp"
#include "harness/outputs.hpp"
#include "harness/pipeline.hpp"
#include "harness/render.hpp"
#include "harness/run.hpp"
#include "harness/synth.hpp"
#include "methods/method.hpp"
#include "methods/stage.hpp"
#include "synthetic/analytic_leaf.hpp"

namespace fs = std::filesystem;
using namespace tb;

namespace {

std::string join_args(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  return s;
}

int list(const std::string& what, bool with_options) {
  if (what == "methods") {
    fmt::print("{}", methods_listing(with_options));
  } else if (what == "docs") {
    fmt::print("{}", catalogue_markdown());
  } else if (what == "traits") {
    for (const auto& t : all_traits())
      fmt::print("{}\t{}\t{}\t{}\n", t.id, si_unit(t.quantity), level_name(t.level), t.definition);
  } else if (what == "metrics") {
    for (const auto& m : metric_infos())
      fmt::print("{}\t{}\t{}\n", m.name, m.higher_is_better ? "higher is better" : "lower is better", m.definition);
  } else if (what == "presets") {
    for (const auto& p : all_presets()) fmt::print("{}\t{}\n", p.name, p.description);
  } else if (what == "stages") {
    fmt::print("{}", stages_listing(with_options));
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

struct MeasureArgs {
  std::string method, unit = "m", file, up, seed = "1";
  std::vector<std::string> sets;
  std::optional<int> label, label_column;
};

// Seeds are unsigned 64-bit; CLI11 would wrap "-1" to 2^64 - 1 silently.
std::uint64_t parse_seed(const std::string& text, const char* option) {
  std::uint64_t v = 0;
  if (!parse_uint64(text, v)) fail_usage(fmt::format("{} expects an integer in [0, 2^64), got '{}'", option, text));
  return v;
}

int measure(const MeasureArgs& a) {
  const Method& method = builtin_methods().get(a.method);
  MethodCall call;
  for (const auto& s : a.sets) add_setting(call.settings, s);
  validate_settings(method.id, method.options, call.settings);
  call.seed = parse_seed(a.seed, "--seed");

  ReadOptions ro;
  ro.unit = parse_length_unit(a.unit);
  ro.label_column = a.label_column;
  std::optional<Vec3> up;
  if (!a.up.empty()) {
    try {
      up = parse_direction(a.up, "--up");
    } catch (const Error& e) {
      fail_usage(e.what());
    }
  }
  ReadReport report;
  Sample sample = read_sample(a.file, ro, fs::path(a.file).stem().string(), method.level, &report);
  if (up) sample.frame.up = *up;
  if (a.label) keep_label(sample, *a.label);
  const auto outcome = run_one(method, sample, call);
  nlohmann::json j;
  j["method"] = method.id;
  j["status"] = outcome.ok ? "ok" : "error";
  j["error"] = outcome.error;
  nlohmann::json traits = nlohmann::json::object();
  if (outcome.ok)
    for (const auto& [t, v] : outcome.measurement.values) traits[std::string(trait_id(t))] = v;
  j["traits"] = traits;
  j["seconds"] = outcome.seconds;
  j["file"] = a.file;
  j["unit"] = unit_name(ro.unit);
  j["points"] = sample.cloud.size();
  j["dropped_non_finite"] = report.dropped_non_finite;
  if (!outcome.measurement.notes.empty()) j["notes"] = outcome.measurement.notes;
  if (!outcome.measurement.details.empty()) j["details"] = json_numbers(outcome.measurement.details);
  fmt::print("{}\n", j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  return 0;
}

struct RunArgs {
  std::string dataset, methods = "*", out = "traitbench-out", pipeline;
  std::vector<std::string> sets;
  int jobs = 0;
  std::string seed = "1";
  std::string shard = "0/1";
  int bootstrap = 2000;
};

// `run --pipeline NAME`: the paper's stages and methods on raw scans
// (harness/pipeline.hpp). --set ID:key=value targets a stage or a method of
// the pipeline; --set key=value every stage and method that has the key.
int run_pipeline_command(const RunArgs& a, const std::string& command_line) {
  const Pipeline& p = find_pipeline(a.pipeline);
  if (a.dataset.empty()) fail_usage(fmt::format("run --pipeline {}: --dataset is required", p.name));
  PipelineOptions opts;
  opts.seed = parse_seed(a.seed, "--seed");
  opts.jobs = a.jobs;
  opts.shard = parse_shard(a.shard);
  for (const auto& s : a.sets) {
    const auto colon = s.find(':');
    const auto eq = s.find('=');
    if (colon != std::string::npos && (eq == std::string::npos || colon < eq)) {
      add_setting(opts.settings[s.substr(0, colon)], s.substr(colon + 1));
      continue;
    }
    Settings one;
    add_setting(one, s);
    const auto& key = one.begin()->first;
    bool used = false;
    const auto offer = [&](const std::string& id, const std::vector<OptionSpec>& specs) {
      for (const auto& spec : specs)
        if (spec.key == key) {
          opts.settings[id][key] = one.begin()->second;
          used = true;
        }
    };
    for (const auto& st : p.steps) offer(st.stage, builtin_stages().get(st.stage).options);
    for (const auto& m : p.measures) offer(m.method, builtin_methods().get(m.method).options);
    if (!used) fail_usage(fmt::format("--set {}: no stage or method of pipeline {} has an option '{}'", s, p.name, key));
  }
  Dataset ds = read_dataset(a.dataset);
  for (const auto& c : ds.ignored_columns) fmt::print(stderr, "note: manifest column '{}' is not used\n", c);
  const auto result = run_pipeline(p, ds, opts);
  ReportContext ctx;
  ctx.title = fmt::format("traitbench pipeline {}: {}", p.name, ds.name);
  ctx.command_line = command_line;
  ctx.bootstrap.resamples = a.bootstrap;
  ctx.bootstrap.seed = opts.seed;
  ctx.extra_report = pipeline_report_md(p, result);
  ctx.extra_files = {{"segmentation.csv", segmentation_csv(result)},
                     {"matches.csv", matches_csv(result)},
                     {"stages.csv", stages_csv(result)}};
  const auto summary = write_run_outputs(a.out, result.run, ctx);
  std::size_t failed = 0, stopped = 0;
  for (const auto& r : result.run.rows) failed += !r.ok;
  for (const auto& pl : result.plants) stopped += !pl.ok;
  fmt::print("pipeline {} on {}: {} {}s ({} stopped by a stage), {} result rows ({} failed), {:.2f} s\n\n", p.name,
             ds.name, result.plants.size(), level_name(p.level), stopped, result.run.rows.size(), failed,
             result.run.wall_seconds);
  fmt::print("{}", summary_table(summary));
  fmt::print("\nwrote {0}/results.csv, {0}/summary.csv, {0}/summary.json, {0}/report.md, {0}/segmentation.csv, "
             "{0}/matches.csv, {0}/stages.csv\n",
             a.out);
  return 0;
}

int run(const RunArgs& a, const std::string& command_line) {
  if (!a.pipeline.empty()) return run_pipeline_command(a, command_line);
  const MethodCatalogue& reg = builtin_methods();
  const auto methods = reg.match(a.methods);
  RunOptions opts;
  opts.seed = parse_seed(a.seed, "--seed");
  opts.jobs = a.jobs;
  opts.shard = parse_shard(a.shard);
  // --set ID:key=value targets one method; --set key=value every selected
  // method that has the key (and must match at least one).
  for (const auto& s : a.sets) {
    const auto colon = s.find(':');
    const auto eq = s.find('=');
    if (colon != std::string::npos && (eq == std::string::npos || colon < eq)) {
      const std::string id = s.substr(0, colon);
      (void)reg.get(id);
      add_setting(opts.settings[id], s.substr(colon + 1));
    } else {
      Settings one;
      add_setting(one, s);
      const auto& key = one.begin()->first;
      bool used = false;
      for (const auto* m : methods)
        for (const auto& spec : m->options)
          if (spec.key == key) {
            opts.settings[m->id][key] = one.begin()->second;
            used = true;
          }
      if (!used) fail_usage(fmt::format("--set {}: no selected method has an option '{}'", s, key));
    }
  }
  Dataset ds = a.dataset.empty() ? dataset_from_samples("builtin-analytic-leaves", builtin_leaf_set(opts.seed))
                                 : read_dataset(a.dataset);
  for (const auto& c : ds.ignored_columns) fmt::print(stderr, "note: manifest column '{}' is not used\n", c);
  const auto result = run_methods(ds, methods, opts);
  ReportContext ctx;
  ctx.title = fmt::format("traitbench run: {}", ds.name);
  ctx.command_line = command_line;
  ctx.bootstrap.resamples = a.bootstrap;
  ctx.bootstrap.seed = opts.seed;
  const auto summary = write_run_outputs(a.out, result, ctx);
  std::size_t failed = 0;
  for (const auto& r : result.rows) failed += !r.ok;
  fmt::print("{}: {} samples x {} methods, {} result rows ({} failed), {:.2f} s\n\n", ds.name, result.samples,
             result.methods.size(), result.rows.size(), failed, result.wall_seconds);
  fmt::print("{}", summary_table(summary));
  fmt::print("\nwrote {0}/results.csv, {0}/summary.csv, {0}/summary.json, {0}/report.md\n", a.out);
  return 0;
}

int merge(const std::vector<std::string>& shards, const std::string& dataset, const std::string& out,
          int bootstrap, const std::string& command_line) {
  std::vector<fs::path> dirs(shards.begin(), shards.end());
  std::optional<Dataset> ds;
  if (!dataset.empty()) ds = read_dataset(dataset);
  const auto result = merge_runs(dirs, ds ? &*ds : nullptr);
  ReportContext ctx;
  ctx.title = fmt::format("traitbench run: {} (merged from {} shards)", result.dataset, dirs.size());
  ctx.command_line = command_line;
  ctx.bootstrap.resamples = bootstrap;
  ctx.bootstrap.seed = result.seed;  // the shards' run seed: the intervals of an unsharded run
  fmt::print("{}", summary_table(write_run_outputs(out, result, ctx)));
  fmt::print("\nwrote {0}/results.csv, {0}/summary.csv, {0}/summary.json, {0}/report.md\n", out);
  return 0;
}

fs::path default_paper_tables() {
  if (const char* env = std::getenv("TRAITBENCH_PAPER_TABLES")) return env;
  if (const char* env = std::getenv("TRAITBENCH_SHARED")) return fs::path(env) / "paper-tables";
  return "../shared/paper-tables";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"traitbench: how well does each 3D phenotyping method measure leaves and plants"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "traitbench 0.1.0");

  auto* list_cmd = app.add_subcommand("list", "list methods, traits or metrics");
  std::string topic;
  list_cmd->add_option("topic", topic, "methods | traits | metrics | presets | stages | pipelines | docs")->required();
  bool list_options = false;
  list_cmd->add_flag("--options", list_options, "methods, stages: each option's type, default, range, unit, meaning, source");

  auto* measure_cmd = app.add_subcommand("measure", "run one method on one file, print one JSON object");
  MeasureArgs ma;
  measure_cmd->add_option("--method", ma.method, "method id (traitbench list methods)")->required();
  measure_cmd->add_option("--set", ma.sets, "option override key=value (repeatable)");
  measure_cmd->add_option("--unit", ma.unit, "length unit of the file: m, cm or mm")->default_val("m");
  measure_cmd->add_option("--label", ma.label, "measure only the points with this label");
  measure_cmd->add_option("--label-column", ma.label_column, "text files: 0-based column holding the labels")
      ->check(CLI::NonNegativeNumber);
  measure_cmd->add_option("--up", ma.up, "the zenith in file coordinates, \"x y z\" (default \"0 0 1\")");
  measure_cmd->add_option("--seed", ma.seed, "seed for methods that draw random numbers")->default_val("1");
  measure_cmd->add_option("file", ma.file, "point cloud or mesh (.ply .pcd .xyz .txt .csv .obj .off)")->required();

  auto* run_cmd = app.add_subcommand("run", "run methods over a dataset and score them against truth");
  RunArgs ra;
  run_cmd->add_option("--dataset", ra.dataset, "dataset folder with manifest.csv (default: built-in analytic leaves)");
  auto* methods_opt = run_cmd->add_option("--methods", ra.methods, "comma-separated method id globs")->default_val("*");
  run_cmd->add_option("--pipeline", ra.pipeline, "run a named pipeline (traitbench list pipelines) on raw scans")
      ->excludes(methods_opt);
  run_cmd->add_option("--out", ra.out, "output folder")->default_val("traitbench-out");
  run_cmd->add_option("--jobs", ra.jobs, "parallel samples (0: all cores)")->default_val(0)->check(CLI::Range(0, 1024));
  run_cmd->add_option("--seed", ra.seed, "run seed (method seeds and bootstrap derive from it)")->default_val(1);
  run_cmd->add_option("--set", ra.sets, "[ID:]key=value option override (repeatable)");
  run_cmd->add_option("--shard", ra.shard, "run only shard i of N (i/N), for job arrays")->default_val("0/1");
  run_cmd->add_option("--bootstrap", ra.bootstrap, "bootstrap resamples for the intervals")
      ->default_val(2000)
      ->check(CLI::Range(0, 1000000));

  auto* merge_cmd = app.add_subcommand("merge", "join the outputs of sharded runs and summarise them as one run");
  std::vector<std::string> merge_shards;
  std::string merge_dataset, merge_out = "traitbench-out";
  int merge_bootstrap = 2000;
  merge_cmd->add_option("shards", merge_shards, "output folders of the shards")->required();
  merge_cmd->add_option("--dataset", merge_dataset, "the dataset the shards ran on (restores groups and order)");
  merge_cmd->add_option("--out", merge_out, "output folder")->default_val("traitbench-out");
  merge_cmd->add_option("--bootstrap", merge_bootstrap, "bootstrap resamples")->default_val(2000)->check(CLI::Range(0, 1000000));

  auto* synth_cmd = app.add_subcommand("synth", "write a synthetic dataset with exact truth from a paper's preset");
  SynthOptions so;
  std::string synth_seed = "1", synth_sensor;
  std::string synth_out;
  synth_cmd->add_option("--preset", so.preset, "preset name (traitbench list presets)")->required();
  synth_cmd->add_option("--count", so.count, "samples (default: the paper's count)")->check(CLI::Range(1, 100000));
  synth_cmd->add_option("--seed", synth_seed, "seed: the same seed gives byte-identical files")->default_val("1");
  synth_cmd->add_option("--out", synth_out, "output dataset folder")->required();
  synth_cmd->add_option("--sensor", synth_sensor, "kinect_v2 | sr4000 | mvs | ideal (default: the paper's)");
  synth_cmd->add_flag("--write-meshes", so.write_meshes, "also write each sample's true mesh (column true_mesh)");
  synth_cmd->add_flag("--write-views", so.write_views, "also write each depth view, its 16-bit depth PNG and poses");
  std::string synth_plant_cloud = "scene";
  synth_cmd->add_option("--plant-cloud", synth_plant_cloud,
                        "plant rows' file: scene (the whole scan) | organs (leaves, petioles, stem only)")
      ->default_val("scene");
  synth_cmd->add_option("--jobs", so.jobs, "parallel samples (0: all cores)")->default_val(0)->check(CLI::Range(0, 1024));
  synth_cmd->add_option("--pose-error-deg", so.pose_rotation_error_deg, "rotation error of the reported view poses")
      ->default_val(0.0)->check(CLI::Range(0.0, 45.0));
  synth_cmd->add_option("--pose-error-m", so.pose_translation_error, "translation error of the reported view poses")
      ->default_val(0.0)->check(CLI::Range(0.0, 1.0));
  double synth_noise_mm = 0.0, synth_density = 1.0;
  synth_cmd->add_option("--noise-mm", synth_noise_mm, "Gaussian noise added to every point, sd per axis, mm")
      ->default_val(0.0)->check(CLI::Range(0.0, 100.0));
  synth_cmd->add_option("--density", synth_density, "ideal sensor: points per mm2")
      ->default_val(1.0)->check(CLI::Range(1e-3, 1e3));
  synth_cmd->add_option("--keep", so.keep_fraction, "random fraction of the points kept")
      ->default_val(1.0)->check(CLI::Range(1e-6, 1.0));

  auto* render_cmd = app.add_subcommand("render", "picture of a preset's sample: true model beside its simulated scan");
  std::string render_preset, render_out, render_seed = "1", render_sensor;
  int render_index = 1;
  render_cmd->add_option("--preset", render_preset, "preset name")->required();
  render_cmd->add_option("--sample", render_index, "sample number, from 1")->default_val(1)->check(CLI::Range(1, 100000));
  render_cmd->add_option("--seed", render_seed, "seed, as for synth")->default_val("1");
  render_cmd->add_option("--sensor", render_sensor, "kinect_v2 | sr4000 | mvs | ideal (default: the paper's)");
  render_cmd->add_option("--out", render_out, "PNG file to write")->required();

  auto* register_cmd = app.add_subcommand("register", "merge a views directory into one registered cloud (reg.* stages)");
  RegisterOptions rego;
  std::vector<std::string> register_sets;
  register_cmd->add_option("--views", rego.views, "views directory (poses.csv or views.csv)")->required();
  register_cmd->add_option("--out", rego.out, "registered cloud, PLY")->required();
  register_cmd->add_option("--picture", rego.picture, "also a PNG picture of it");
  register_cmd->add_flag("--axis", rego.estimate_axis, "estimate the turntable axis from the views (reg.turntable_axis)");
  register_cmd->add_flag("--icp", rego.icp, "refine the poses by ICP (reg.icp)");
  register_cmd->add_option("--set", register_sets, "STAGE.KEY=VALUE, e.g. reg.icp.max_correspondence=0.03");

  auto* experiment_cmd = app.add_subcommand("experiment", "run an experiment file: synthesise, run, compare with the paper, sweep");
  std::string experiment_file, experiment_out;
  int experiment_jobs = 0;
  experiment_cmd->add_option("file", experiment_file, "experiment YAML (results/experiments/*.yaml)")->required();
  experiment_cmd->add_option("--out", experiment_out, "output folder")->required();
  experiment_cmd->add_option("--jobs", experiment_jobs, "parallel samples (0: all cores)")->default_val(0)->check(CLI::Range(0, 1024));

  auto* compare_cmd = app.add_subcommand("compare", "exit 1 when a metric got worse than the baseline beyond its tolerance");
  std::string compare_base, compare_current;
  CompareOptions compare_options;
  compare_cmd->add_option("baseline", compare_base, "baseline run folder or summary.csv")->required();
  compare_cmd->add_option("current", compare_current, "current run folder or summary.csv")->required();
  compare_cmd->add_option("--relative", compare_options.relative, "tolerance relative to the baseline value")
      ->default_val(0.05)->check(CLI::Range(0.0, 10.0));
  compare_cmd->add_option("--absolute", compare_options.absolute, "tolerance floor, in the metric's unit")
      ->default_val(1e-9)->check(CLI::Range(0.0, 1e9));

  auto* audit_cmd = app.add_subcommand("audit", "recompute the papers' printed figures from their rows");
  std::string audit_dir;
  bool audit_as_json = false, audit_strict = false;
  std::string audit_seed = "20261213";
  audit_cmd->add_option("dir", audit_dir, "folder of paper-table CSVs (default: ../shared/paper-tables)");
  audit_cmd->add_flag("--json", audit_as_json, "print one JSON array instead of a table");
  audit_cmd->add_flag("--strict", audit_strict, "exit 1 when a printed figure contradicts its rows or a table is unreadable");
  audit_cmd->add_option("--seed", audit_seed, "seed of the Monte Carlo over rounding")->default_val(20261213);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (list_cmd->parsed()) return list(topic, list_options);
    if (measure_cmd->parsed()) return measure(ma);
    if (run_cmd->parsed()) return run(ra, join_args(argc, argv));
    if (synth_cmd->parsed()) {
      so.seed = parse_seed(synth_seed, "--seed");
      so.out = synth_out;
      so.extra_noise_sd = synth_noise_mm * 1e-3;
      so.ideal_density = synth_density * 1e6;
      if (!synth_sensor.empty()) so.sensor = parse_sensor(synth_sensor);
      so.plant_cloud = parse_plant_cloud(synth_plant_cloud);
      const auto r = synthesize(so);
      fmt::print("{}: {} samples, {} plant rows, {} leaf rows ({} leaves seen by fewer than {} points left out), "
                 "{} points, {:.1f} s\nwrote {}/manifest.csv\n",
                 so.preset, r.samples, r.plant_rows, r.leaf_rows, r.leaves_unseen, so.min_leaf_points, r.points,
                 r.seconds, synth_out);
      return 0;
    }
    if (render_cmd->parsed()) {
      SampleOptions opts;
      if (!render_sensor.empty()) opts.sensor = parse_sensor(render_sensor);
      const auto sample = make_sample(find_preset(render_preset), render_index - 1, parse_seed(render_seed, "--seed"), opts);
      write_file_atomic(render_out, render_sample_png(sample));
      fmt::print("wrote {} ({}, {} points)\n", render_out, sample.id, sample.scan.size());
      return 0;
    }
    if (register_cmd->parsed()) {
      for (const auto& s : register_sets) add_register_setting(rego, s);
      fmt::print("{}", register_views(rego).text);
      return 0;
    }
    if (experiment_cmd->parsed()) {
      ExperimentContext ctx;
      ctx.paper_tables = default_paper_tables();
      ctx.command_line = join_args(argc, argv);
      ctx.jobs = experiment_jobs;
      (void)run_experiment(read_experiment(experiment_file), experiment_out, ctx);
      fmt::print("wrote {}/report.md\n", experiment_out);
      return 0;
    }
    if (compare_cmd->parsed()) {
      const auto regressions = compare_summaries(compare_base, compare_current, compare_options);
      for (const auto& r : regressions)
        fmt::print("REGRESSION {} {} {}: {} -> {}: {}\n", r.method, r.trait, r.metric, r.baseline, r.current, r.why);
      if (regressions.empty()) fmt::print("no regressions against {}\n", compare_base);
      return regressions.empty() ? 0 : 1;
    }
    if (merge_cmd->parsed())
      return merge(merge_shards, merge_dataset, merge_out, merge_bootstrap, join_args(argc, argv));
    if (audit_cmd->parsed()) {
      const fs::path dir = audit_dir.empty() ? default_paper_tables() : fs::path(audit_dir);
      if (!fs::is_directory(dir))
        fail_input(fmt::format("audit: {}: not a folder of paper tables (give DIR or set TRAITBENCH_PAPER_TABLES)",
                               dir.string()));
      const auto rows = audit_paper_tables(dir, parse_seed(audit_seed, "--seed"));
      if (audit_as_json) fmt::print("{}\n", audit_json(rows).dump(2, ' ', false, nlohmann::json::error_handler_t::replace));
      else fmt::print("{}", audit_text(rows));
      // A contradiction in a paper is a finding, not a failure of the
      // command; --strict turns it into an exit status for scripts.
      return audit_strict && audit_failures(rows) > 0 ? 1 : 0;
    }
  } catch (const Error& e) {
    fmt::print(stderr, "traitbench: {}\n", e.what());
    return e.kind() == Error::Kind::Usage ? 2 : 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "traitbench: {}\n", e.what());
    return 1;
  }
  return 2;
}
