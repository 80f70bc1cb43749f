// What each traitbench command does, apart from its command line:
// harness/main.cpp declares the commands and their options (CLI11) into
// these plain structs and calls the command's function, which lives in
// harness/commands/<command>.cpp, prints what the command prints and returns
// its exit status. Errors are thrown as tb::Error; main prints them and
// exits 1 (input) or 2 (usage). The contracts are design.md's.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "harness/executor.hpp"
#include "harness/progress.hpp"
#include "harness/run_comparison.hpp"
#include "harness/register_cli.hpp"
#include "harness/select.hpp"
#include "harness/synth.hpp"

namespace tb {

// `list methods|traits|metrics|presets|stages|pipelines|docs [--options]`.
struct ListArgs {
  std::string topic;
  bool with_options = false;
};
int list_command(const ListArgs& args);

// `measure --method ID [--set key=value ...] [--unit U] [--label N] FILE`:
// one JSON object on stdout.
struct MeasureArgs {
  std::string method, unit = "m", file, up, seed = "1";
  std::vector<std::string> sets;  // key=value
  std::optional<int> label, label_column;
};
int measure_command(const MeasureArgs& args);

// How a long command runs its units and shows itself: worker processes
// (harness/executor.hpp) with --timeout and --memory-limit, or --in-process;
// the progress line (harness/progress.hpp).
struct ExecutionArgs {
  double timeout = 0.0;      // seconds per unit; 0: none
  std::string memory_limit;  // per worker, e.g. 8G; empty: none
  bool in_process = false;
  bool quiet = false, progress = false;
};
[[nodiscard]] ExecutionPolicy execution_policy(const ExecutionArgs& args);
[[nodiscard]] ProgressMode progress_mode(const ExecutionArgs& args);

// `run` (methods over a dataset) and `run --pipeline NAME`.
struct RunArgs {
  std::string dataset;  // empty: the built-in analytic leaves (not for pipelines)
  std::string methods = "*", out = "traitbench-out", pipeline;
  std::vector<std::string> sets;  // [ID:]key=value
  int jobs = 0;
  std::string seed = "1";
  std::string shard = "0/1";
  int bootstrap = 2000;
  bool no_check = false;     // skip check_dataset_or_stop
  std::string command_line;  // as typed, for the report
  ExecutionArgs execution;
  bool resume = false;   // go on from OUT/journal.jsonl (harness/journal.hpp)
  bool force = false;    // replace another run's outputs in OUT
  bool partial = false;  // interrupted: still write the outputs of the units that finished
};
int run_command(const RunArgs& args);

// `check --dataset DIR [--extents]` (datasets/check.hpp): prints each
// finding; exit 0 clean or warnings only, 1 errors, 2 no dataset to check.
struct CheckArgs {
  std::string dataset;
  bool extents = false;  // also each sample's points and bounding box
};
int check_command(const CheckArgs& args);

// What `run` and `select` do before any work: the checks of `check`,
// warnings printed on stderr, and on an error a tb::Error (Input) listing
// every error (the command exits 1). Nothing when `no_check`.
void check_dataset_or_stop(const std::filesystem::path& dir, bool no_check);

// `merge --out OUT [--dataset DIR] SHARD_OUT...`.
struct MergeArgs {
  std::vector<std::string> shards;
  std::string dataset, out = "traitbench-out";
  int bootstrap = 2000;
  bool force = false;  // OUT holds another run's outputs: remove traitbench's files there (harness/journal.hpp)
  std::string command_line;
};
int merge_command(const MergeArgs& args);

// `synth (--preset NAME | --crop FILE) ... --out DIR`: the options as typed,
// turned into SynthOptions by the command.
struct SynthArgs {
  ExecutionArgs execution;  // only quiet and progress apply
  SynthOptions options;  // all but seed, out, sensor, plant_cloud, noise, density and the crop file
  std::string seed = "1", sensor, out, plant_cloud = "scene", crop;
  double noise_mm = 0.0, density_per_mm2 = 1.0;
};
int synth_command(const SynthArgs& args);

// `crop show NAME|FILE`: the crop file with a comment on every key.
struct CropArgs {
  std::string name;  // a preset's name or a crop file's path
};
int crop_show_command(const CropArgs& args);

// `render --preset NAME [--sample K] ... --out FILE.png`.
struct RenderArgs {
  std::string preset, out, seed = "1", sensor;
  int sample = 1;  // from 1
};
int render_command(const RenderArgs& args);

// `register --views DIR --out CLOUD.ply ...`.
struct RegisterArgs {
  RegisterOptions options;
  std::vector<std::string> sets;  // STAGE.KEY=VALUE
};
int register_command(const RegisterArgs& args);

// `experiment FILE.yaml --out DIR [--jobs N] [--resume] [--force]`: exit
// 130 when interrupted (--resume goes on).
struct ExperimentArgs {
  std::string file, out;
  int jobs = 0;
  bool resume = false;  // go on with the interrupted experiment in DIR (harness/experiment.hpp)
  bool force = false;   // DIR holds another experiment's outputs: remove them and run
  ExecutionArgs execution;
  std::string command_line;
};
int experiment_command(const ExperimentArgs& args);

// `compare BASELINE CURRENT [--json] [--rope-file FILE] [--runtime]
// [--runtime-gate RATIO]`: exit 1 when anything is worse, 2 for usage errors
// and unreadable runs (harness/run_comparison.hpp).
struct CompareArgs {
  std::string baseline, current;
  bool json = false;
  std::string rope_file;  // per-trait tolerances, SI
  RunComparisonOptions options;
  std::string seed = "1";
  double runtime_gate = 0.0;  // 0: none
  bool fail_on_truth_change = false;
};
int compare_command(const CompareArgs& args);

// `select (--dataset DIR | --crop NAME [--count N]) --trait T[,T...]
// [--methods GLOB | --pipeline NAME] [--rope X ...] [--out OUT] [--json]
// [--seed S] [--until-decided MAX]` (harness/select.hpp): exit 0 done, 2
// usage or unreadable input.
struct SelectArgs {
  std::string dataset, crop, traits, methods = "*", pipeline, out = "traitbench-select", seed = "1";
  std::string cluster = "file";   // file | group | none
  std::vector<std::string> ropes;  // "1mm", "leaf_area=0.5cm2"
  int count = 0;                   // 0: the preset's
  int until_decided = 0;           // 0: one batch
  int jobs = 0, bootstrap = 2000;
  bool no_check = false;  // skip check_dataset_or_stop on --dataset
  bool json = false;
  std::string command_line;
};
int select_command(const SelectArgs& args);
// What select_command does before it prints: runs, decides, writes OUT's
// files. `status` 2 on a usage error or an unreadable input (printed on
// stderr; nothing else filled); `text` what the terminal shows without --json.
struct SelectOutcome {
  int status = 0;
  std::vector<TraitSelection> selections;
  std::vector<ResultRow> rows;
  std::vector<std::string> context;  // select.md's first lines
  std::string text;
};
[[nodiscard]] SelectOutcome select_and_write(const SelectArgs& args);

// `twin --real DIR --crop FILE --trait T [...]` (harness/twin.hpp): select on
// the real dataset (OUT/real) and on the crop's synthetic twin (OUT/synthetic)
// with the same methods, seed and ROPE, then twin.md and twin.json: Kendall
// tau of the rankings, each method's real-minus-synthetic error, the pair
// verdicts side by side.
struct TwinArgs {
  SelectArgs select;  // --crop, --count, --trait, --methods, --rope, --cluster, --seed, --bootstrap, --jobs
  std::string real;   // the real dataset
  std::string out = "traitbench-twin";
  bool json = false;
};
int twin_command(const TwinArgs& args);

// `history [--trait T] [--out DIR] [--repository DIR]`.
struct HistoryArgs {
  std::string trait, out = "traitbench-history", repository;  // repository empty: the source folder
};
int history_command(const HistoryArgs& args);

// `audit [DIR] [--json] [--strict]`.
struct AuditArgs {
  std::string dir;  // empty: default_paper_tables()
  bool json = false, strict = false;
  std::string seed = "20261213";
};
int audit_command(const AuditArgs& args);

// Seeds are unsigned 64-bit, taken as text: CLI11 would wrap "-1" to
// 2^64 - 1 silently. Throws tb::Error (Usage) naming the option.
[[nodiscard]] std::uint64_t parse_seed(const std::string& text, const char* option);
// $TRAITBENCH_PAPER_TABLES, else $TRAITBENCH_SHARED/paper-tables, else
// ../shared/paper-tables.
[[nodiscard]] std::filesystem::path default_paper_tables();

}  // namespace tb
