// The traitbench command line (design.md, "Contracts"):
//   traitbench list methods|traits|metrics|presets|stages|pipelines
//   traitbench measure --method ID [--set key=value ...] [--unit m|cm|mm] [--label N] FILE
//   traitbench run [--dataset DIR] [--methods GLOB[,GLOB...]] [--out OUT] [--jobs N] [--seed S]
//                  [--set [ID:]key=value ...] [--shard i/N] [--timeout S] [--memory-limit 8G]
//                  [--resume] [--force] [--partial] [--in-process] [--quiet|--progress]
//   traitbench run --pipeline NAME --dataset DIR [--out OUT] [--jobs N] [--seed S] [--set [ID:]key=value ...]
//                  [--no-check]
//   traitbench check --dataset DIR [--extents]   (exit 1 when errors were found, 2 when unreadable)
//   traitbench merge --out OUT [--dataset DIR] [--force] SHARD_OUT...
//   traitbench synth (--preset NAME | --crop FILE) [--count N] [--seed S] --out DIR [--sensor kinect_v2|sr4000|mvs|ideal]
//                    [--write-meshes] [--write-views] [--jobs N] [--plant-cloud scene|organs]
//   traitbench crop show NAME|FILE
//   traitbench render --preset NAME [--sample K] [--seed S] [--sensor ...] --out FILE.png
//   traitbench register --views DIR --out CLOUD.ply [--axis] [--icp] [--picture FILE.png] [--set STAGE.KEY=VALUE ...]
//   traitbench experiment FILE.yaml --out DIR [--jobs N] [--resume] [--force]
//   traitbench compare BASELINE CURRENT [--json] [--rope-file FILE] [--runtime] [--runtime-gate R]   (exit 1 when worse)
//   traitbench audit [DIR] [--json] [--strict]
//   traitbench history [--trait T] [--out DIR] [--repository DIR]
//   traitbench select (--dataset DIR | --crop NAME|FILE [--count N]) --trait T[,T...] [--methods GLOB | --pipeline NAME]
//                     [--rope X ...] [--out OUT] [--json] [--seed S] [--until-decided MAX] [--cluster file|group|none]
//   traitbench twin --real DIR --crop FILE --trait T[,T...] [--methods GLOB] [--count N] [--rope X ...]
//                   [--out OUT] [--json] [--seed S] [--cluster file|group|none]
// run, measure, select, twin, experiment and register take --verbose: PCL's own
// console output (hidden by default; core/pcl_console.hpp).
// Exit status: 0 done (a method that declined its data is a result, not a
// failure of the command); 1 unreadable input or a failed write; 2 usage.
// This file only declares the commands and their options and dispatches;
// each command's work is in harness/commands/<command>.cpp.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/pcl_console.hpp"
#include "harness/commands/commands.hpp"

using namespace tb;

namespace {

// --timeout, --memory-limit, --in-process, --quiet, --progress (all but the
// last two only where units run: `processes`).
void add_execution_options(CLI::App* cmd, ExecutionArgs& e, bool processes) {
  if (processes) {
    cmd->add_option("--timeout", e.timeout, "seconds per work unit; past it the unit's worker is killed (status timeout)")
        ->check(CLI::Range(0.001, 1e7));
    cmd->add_option("--memory-limit", e.memory_limit,
                    "address space per worker process, e.g. 8G (allocations past it: status memory)");
    cmd->add_flag("--in-process", e.in_process, "run units on threads of this process (no isolation; for debuggers)");
  }
  cmd->add_flag("--quiet", e.quiet, "no progress line, even on a terminal");
  cmd->add_flag("--progress", e.progress, "a progress line on stderr even when it is not a terminal");
}

// --verbose, on the commands that run methods or stages: PCL's own warnings
// and errors on stderr (core/pcl_console.hpp), hidden by default.
void add_verbose_flag(CLI::App* cmd, bool& verbose) {
  cmd->add_flag("--verbose", verbose, "show PCL's own warnings and errors on stderr (hidden by default)");
}

std::string join_args(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  return s;
}

// Levenshtein distance, for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// CLI11 answers an unknown first word with "A subcommand is required":
// name the known commands and the nearest one instead (exit 2).
int unknown_command(const CLI::App& app, const std::string& word) {
  std::vector<std::string> names;
  for (const auto* c : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(c->get_name());
  std::string nearest;
  std::size_t best = std::string::npos;
  for (const auto& n : names)
    if (const std::size_t d = edit_distance(word, n); d < best) best = d, nearest = n;
  fmt::print(stderr, "traitbench: unknown command '{}'", word);
  if (best <= std::max<std::size_t>(2, word.size() / 3)) fmt::print(stderr, "; did you mean '{}'?", nearest);
  fmt::print(stderr, "\ncommands: {}\n(traitbench COMMAND --help for one)\n", fmt::join(names, ", "));
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"traitbench: how well does each 3D phenotyping method measure leaves and plants"};
  bool verbose = false;  // --verbose of run, measure, select, twin, experiment, register
  app.require_subcommand(1);
  app.set_version_flag("--version", "traitbench 0.1.0");

  auto* list_cmd = app.add_subcommand("list", "list methods, traits or metrics");
  ListArgs la;
  list_cmd->add_option("topic", la.topic, "methods | traits | metrics | presets | stages | pipelines | docs")->required();
  list_cmd->add_flag("--options", la.with_options, "methods, stages: each option's type, default, range, unit, meaning, source");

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
  add_verbose_flag(measure_cmd, verbose);

  auto* run_cmd = app.add_subcommand("run", "run methods over a dataset and score them against truth");
  RunArgs ra;
  run_cmd->add_option("--dataset", ra.dataset, "dataset folder with manifest.csv (default: built-in analytic leaves)");
  auto* methods_opt = run_cmd->add_option("--methods", ra.methods, "comma-separated method id globs")->default_val("*");
  run_cmd->add_option("--pipeline", ra.pipeline,
                     "run a named pipeline (traitbench list pipelines) on raw scans, or a pipeline file (FILE.yaml: "
                     "an edited copy of harness/pipelines/NAME.yaml under its own name)")
      ->excludes(methods_opt);
  run_cmd->add_option("--out", ra.out, "output folder")->default_val("traitbench-out");
  run_cmd->add_option("--jobs", ra.jobs, "parallel samples (0: all cores)")->default_val(0)->check(CLI::Range(0, 1024));
  run_cmd->add_option("--seed", ra.seed, "run seed (method seeds and bootstrap derive from it)")->default_val(1);
  run_cmd->add_option("--set", ra.sets, "[ID:]key=value option override (repeatable)");
  run_cmd->add_option("--shard", ra.shard, "run only shard i of N (i/N), for job arrays")->default_val("0/1");
  run_cmd->add_option("--bootstrap", ra.bootstrap, "bootstrap resamples for the intervals")
      ->default_val(2000)
      ->check(CLI::Range(0, 1000000));
  add_execution_options(run_cmd, ra.execution, true);
  run_cmd->add_flag("--resume", ra.resume, "go on with the interrupted run in --out (its journal.jsonl)");
  run_cmd->add_flag("--force", ra.force, "--out holds another run: remove traitbench's files there and run");
  run_cmd->add_flag("--partial", ra.partial, "when interrupted, still write summaries and report of what finished");
  run_cmd->add_flag("--no-check", ra.no_check, "skip the dataset checks of `traitbench check` (run even on errors)");
  add_verbose_flag(run_cmd, verbose);

  auto* check_cmd = app.add_subcommand("check", "find what would silently give wrong answers in a dataset, before a run");
  CheckArgs cka;
  check_cmd->add_option("--dataset", cka.dataset, "dataset folder with manifest.csv")->required();
  check_cmd->add_flag("--extents", cka.extents, "also print each sample's points and bounding box");

  auto* merge_cmd = app.add_subcommand("merge", "join the outputs of sharded runs and summarise them as one run");
  MergeArgs mga;
  merge_cmd->add_option("shards", mga.shards, "output folders of the shards")->required();
  merge_cmd->add_option("--dataset", mga.dataset, "the dataset the shards ran on (restores groups and order)");
  merge_cmd->add_option("--out", mga.out, "output folder")->default_val("traitbench-out");
  merge_cmd->add_option("--bootstrap", mga.bootstrap, "bootstrap resamples")->default_val(2000)->check(CLI::Range(0, 1000000));
  merge_cmd->add_flag("--force", mga.force, "--out holds another run's outputs: remove traitbench's files there and merge");

  auto* synth_cmd = app.add_subcommand("synth", "write a synthetic dataset with exact truth from a paper's preset or a crop file");
  SynthArgs sa;
  SynthOptions& so = sa.options;
  synth_cmd->add_option("--preset", so.preset, "preset name (traitbench list presets)");
  synth_cmd->add_option("--crop", sa.crop, "crop file (traitbench crop show NAME > FILE, then edit it)");
  synth_cmd->add_option("--count", so.count, "samples (default: the paper's count)")->check(CLI::Range(1, 100000));
  synth_cmd->add_option("--seed", sa.seed, "seed: the same seed gives byte-identical files")->default_val("1");
  synth_cmd->add_option("--out", sa.out, "output dataset folder")->required();
  synth_cmd->add_option("--sensor", sa.sensor, "kinect_v2 | sr4000 | mvs | ideal (default: the paper's)");
  synth_cmd->add_flag("--write-meshes", so.write_meshes, "also write each sample's true mesh (column true_mesh)");
  synth_cmd->add_flag("--write-views", so.write_views, "also write each depth view, its 16-bit depth PNG and poses");
  synth_cmd->add_option("--plant-cloud", sa.plant_cloud,
                        "plant rows' file: scene (the whole scan) | organs (leaves, petioles, stem only)")
      ->default_val("scene");
  synth_cmd->add_option("--jobs", so.jobs, "parallel samples (0: all cores)")->default_val(0)->check(CLI::Range(0, 1024));
  synth_cmd->add_option("--pose-error-deg", so.pose_rotation_error_deg, "rotation error of the reported view poses")
      ->default_val(0.0)->check(CLI::Range(0.0, 45.0));
  synth_cmd->add_option("--pose-error-m", so.pose_translation_error, "translation error of the reported view poses")
      ->default_val(0.0)->check(CLI::Range(0.0, 1.0));
  synth_cmd->add_option("--noise-mm", sa.noise_mm, "Gaussian noise added to every point, sd per axis, mm")
      ->default_val(0.0)->check(CLI::Range(0.0, 100.0));
  synth_cmd->add_option("--density", sa.density_per_mm2, "ideal sensor: points per mm2")
      ->default_val(1.0)->check(CLI::Range(1e-3, 1e3));
  synth_cmd->add_option("--keep", so.keep_fraction, "random fraction of the points kept")
      ->default_val(1.0)->check(CLI::Range(1e-6, 1.0));
  add_execution_options(synth_cmd, sa.execution, false);

  auto* crop_cmd = app.add_subcommand("crop", "crop files: a preset's crop, leaves, sensor and rig as YAML");
  crop_cmd->require_subcommand(1);
  CropArgs cra;
  auto* crop_show_cmd = crop_cmd->add_subcommand("show", "print a preset's crop file with a comment on every key");
  crop_show_cmd->add_option("name", cra.name, "preset name (traitbench list presets) or crop file")->required();

  auto* render_cmd = app.add_subcommand("render", "picture of a preset's sample: true model beside its simulated scan");
  RenderArgs rna;
  render_cmd->add_option("--preset", rna.preset, "preset name or crop file")->required();
  render_cmd->add_option("--sample", rna.sample, "sample number, from 1")->default_val(1)->check(CLI::Range(1, 100000));
  render_cmd->add_option("--seed", rna.seed, "seed, as for synth")->default_val("1");
  render_cmd->add_option("--sensor", rna.sensor, "kinect_v2 | sr4000 | mvs | ideal (default: the paper's)");
  render_cmd->add_option("--out", rna.out, "PNG file to write")->required();

  auto* register_cmd = app.add_subcommand("register", "merge a views directory into one registered cloud (reg.* stages)");
  RegisterArgs rga;
  RegisterOptions& rego = rga.options;
  register_cmd->add_option("--views", rego.views, "views directory (poses.csv or views.csv)")->required();
  register_cmd->add_option("--out", rego.out, "registered cloud, PLY")->required();
  register_cmd->add_option("--picture", rego.picture, "also a PNG picture of it");
  register_cmd->add_flag("--axis", rego.estimate_axis, "estimate the turntable axis from the views (reg.turntable_axis)");
  register_cmd->add_flag("--icp", rego.icp, "refine the poses by ICP (reg.icp)");
  register_cmd->add_option("--set", rga.sets, "STAGE.KEY=VALUE, e.g. reg.icp.max_correspondence=0.03");
  add_verbose_flag(register_cmd, verbose);

  auto* experiment_cmd = app.add_subcommand("experiment", "run an experiment file: synthesise, run, compare with the paper, sweep");
  ExperimentArgs ea;
  experiment_cmd->add_option("file", ea.file, "experiment YAML (results/experiments/*.yaml)")->required();
  experiment_cmd->add_option("--out", ea.out, "output folder")->required();
  experiment_cmd->add_option("--jobs", ea.jobs, "parallel samples (0: all cores)")->default_val(0)->check(CLI::Range(0, 1024));
  add_execution_options(experiment_cmd, ea.execution, true);
  experiment_cmd->add_flag("--resume", ea.resume, "go on with the interrupted experiment in --out (its journals)");
  experiment_cmd->add_flag("--force", ea.force, "--out holds another experiment's outputs: remove them and run");
  add_verbose_flag(experiment_cmd, verbose);

  auto* compare_cmd = app.add_subcommand(
      "compare", "judge a run against a baseline run per sample: exit 1 when a method got worse beyond noise");
  CompareArgs ca;
  compare_cmd->add_option("baseline", ca.baseline, "baseline run folder (results.csv, run.json)")->required();
  compare_cmd->add_option("current", ca.current, "current run folder")->required();
  compare_cmd->add_flag("--json", ca.json, "print one JSON array, one object per method x trait x metric");
  compare_cmd->add_option("--rope-file", ca.rope_file,
                          "YAML {trait_id: tolerance in SI} overriding the per-trait defaults (traitbench list traits)");
  compare_cmd->add_flag("--runtime", ca.options.runtime, "also compare seconds per sample (reported, not gating)");
  compare_cmd->add_option("--runtime-gate", ca.runtime_gate, "with --runtime: worse when current/baseline median seconds exceed this ratio")
      ->check(CLI::Range(1.0, 1e6));
  compare_cmd->add_option("--bootstrap", ca.options.resamples, "bootstrap resamples of the paired intervals")
      ->default_val(2000)->check(CLI::Range(0, 1000000));
  compare_cmd->add_option("--seed", ca.seed, "seed of the bootstrap")->default_val("1");
  compare_cmd->add_flag("--fail-on-truth-change", ca.fail_on_truth_change,
                        "exit 1 when the runs scored different truth (a gate that must not pass silently)");

  auto* history_cmd = app.add_subcommand(
      "history", "the standard suite's baselines over the commits that changed them: table and plots per trait");
  HistoryArgs ha;
  history_cmd->add_option("--trait", ha.trait, "only this trait (traitbench list traits)");
  history_cmd->add_option("--out", ha.out, "output folder")->default_val("traitbench-history");
  history_cmd->add_option("--repository", ha.repository, "git checkout to read (default: the source folder of this binary)");

  auto* select_cmd = app.add_subcommand(
      "select", "which method to trust for a trait: every method on the same samples, paired, with what the data cannot decide");
  SelectArgs sla;
  auto* sel_dataset = select_cmd->add_option("--dataset", sla.dataset, "dataset folder with manifest.csv");
  auto* sel_crop = select_cmd->add_option("--crop", sla.crop, "synthesise this crop (a preset name, traitbench list presets, or a crop file) into OUT/data");
  sel_dataset->excludes(sel_crop);
  select_cmd->add_option("--count", sla.count, "--crop: samples of the first batch (default: the preset's)")
      ->check(CLI::Range(1, 100000));
  select_cmd->add_option("--trait", sla.traits, "trait id(s), comma-separated (traitbench list traits)")->required();
  auto* sel_methods = select_cmd->add_option("--methods", sla.methods, "comma-separated method id globs")->default_val("*");
  select_cmd->add_option("--pipeline", sla.pipeline, "compare the methods of a pipeline, run on raw scans")->excludes(sel_methods);
  select_cmd->add_option("--rope", sla.ropes,
                         "region of practical equivalence with its unit, e.g. 1mm, 0.5cm2, 1deg, or leaf_area=0.5cm2 "
                         "(repeatable; default per trait: traitbench list traits)");
  select_cmd->add_option("--out", sla.out, "output folder")->default_val("traitbench-select");
  select_cmd->add_flag("--json", sla.json, "print one JSON array, one object per trait");
  select_cmd->add_flag("--no-check", sla.no_check, "skip the dataset checks of `traitbench check` (run even on errors)");
  select_cmd->add_option("--seed", sla.seed, "seed of the methods, the synthetic data and the bootstrap")->default_val("1");
  select_cmd->add_option("--until-decided", sla.until_decided,
                         "--crop: add seeded batches until the top pair of every trait is decided or this many samples")
      ->check(CLI::Range(1, 100000));
  select_cmd->add_option("--cluster", sla.cluster,
                         "which samples are not independent: file (same scan file, default) | group (manifest group) | none")
      ->default_val("file");
  select_cmd->add_option("--jobs", sla.jobs, "parallel samples (0: all cores)")->default_val(0)->check(CLI::Range(0, 1024));
  select_cmd->add_option("--bootstrap", sla.bootstrap, "bootstrap resamples of the paired intervals")
      ->default_val(2000)->check(CLI::Range(0, 1000000));
  add_verbose_flag(select_cmd, verbose);

  auto* twin_cmd = app.add_subcommand(
      "twin", "does a crop file's synthetic twin predict the real data's ranking? select on both, Kendall tau, error gaps");
  TwinArgs ta;
  twin_cmd->add_option("--real", ta.real, "the real dataset folder (manifest.csv with truth)")->required();
  twin_cmd->add_option("--crop", ta.select.crop, "the twin: a crop file (or a preset name) imitating the real data")
      ->required();
  twin_cmd->add_option("--count", ta.select.count, "synthetic samples (default: the crop's count)")
      ->check(CLI::Range(1, 100000));
  twin_cmd->add_option("--trait", ta.select.traits, "trait id(s), comma-separated (traitbench list traits)")->required();
  twin_cmd->add_option("--methods", ta.select.methods, "comma-separated method id globs")->default_val("*");
  twin_cmd->add_option("--rope", ta.select.ropes, "region of practical equivalence, as for select (repeatable)");
  twin_cmd->add_option("--cluster", ta.select.cluster, "file (default) | group | none, on both sides, as for select")
      ->default_val("file");
  twin_cmd->add_option("--out", ta.out, "output folder: twin.md, twin.json, real/, synthetic/")
      ->default_val("traitbench-twin");
  twin_cmd->add_flag("--json", ta.json, "print twin.json's array");
  twin_cmd->add_flag("--no-check", ta.select.no_check, "skip the real dataset's checks (`traitbench check`)");
  twin_cmd->add_option("--seed", ta.select.seed, "seed of the methods, the twin's samples and the bootstrap")
      ->default_val("1");
  twin_cmd->add_option("--jobs", ta.select.jobs, "parallel samples (0: all cores)")->default_val(0)
      ->check(CLI::Range(0, 1024));
  twin_cmd->add_option("--bootstrap", ta.select.bootstrap, "bootstrap resamples of the paired intervals")
      ->default_val(2000)->check(CLI::Range(0, 1000000));
  add_verbose_flag(twin_cmd, verbose);

  auto* audit_cmd = app.add_subcommand("audit", "recompute the papers' printed figures from their rows");
  AuditArgs aa;
  audit_cmd->add_option("dir", aa.dir, "folder of paper-table CSVs (default: ../shared/paper-tables)");
  audit_cmd->add_flag("--json", aa.json, "print one JSON array instead of a table");
  audit_cmd->add_flag("--strict", aa.strict, "exit 1 when a printed figure contradicts its rows or a table is unreadable");
  audit_cmd->add_option("--seed", aa.seed, "seed of the Monte Carlo over rounding")->default_val(20261213);

  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    bool known = false;
    for (const auto* c : app.get_subcommands([](const CLI::App*) { return true; })) known = known || c->check_name(word);
    if (!known) return unknown_command(app, word);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  // Before any command calls PCL; forked workers inherit it.
  set_pcl_console_verbose(verbose);
  try {
    const std::string command_line = join_args(argc, argv);
    if (list_cmd->parsed()) return list_command(la);
    if (measure_cmd->parsed()) return measure_command(ma);
    if (run_cmd->parsed()) {
      ra.command_line = command_line;
      return run_command(ra);
    }
    if (check_cmd->parsed()) return check_command(cka);
    if (merge_cmd->parsed()) {
      mga.command_line = command_line;
      return merge_command(mga);
    }
    if (synth_cmd->parsed()) return synth_command(sa);
    if (crop_show_cmd->parsed()) return crop_show_command(cra);
    if (render_cmd->parsed()) return render_command(rna);
    if (register_cmd->parsed()) return register_command(rga);
    if (experiment_cmd->parsed()) {
      ea.command_line = command_line;
      return experiment_command(ea);
    }
    if (compare_cmd->parsed()) return compare_command(ca);
    if (audit_cmd->parsed()) return audit_command(aa);
    if (select_cmd->parsed()) {
      sla.command_line = command_line;
      return select_command(sla);
    }
    if (twin_cmd->parsed()) {
      ta.select.command_line = command_line;
      return twin_command(ta);
    }
    if (history_cmd->parsed()) return history_command(ha);
  } catch (const Error& e) {
    fmt::print(stderr, "traitbench: {}\n", e.what());
    return e.kind() == Error::Kind::Usage ? 2 : 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "traitbench: {}\n", e.what());
    return 1;
  }
  return 2;
}
