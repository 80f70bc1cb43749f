// `traitbench run`: methods over a dataset (design.md, contract), or with
// --pipeline NAME a paper's stages and methods on raw scans
// (harness/pipeline.hpp); writes the run folder (harness/outputs.hpp) and
// prints the summary table.
#include <filesystem>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <functional>

#include "core/error.hpp"
#include "datasets/manifest.hpp"
#include "harness/commands/commands.hpp"
#include "harness/journal.hpp"
#include "harness/outputs.hpp"
#include "harness/pipeline.hpp"
#include "harness/run.hpp"
#include "synthetic/analytic_leaf.hpp"

namespace tb {
namespace {

// An id whose options --set may reach.
struct SetTarget {
  std::string id;
  const std::vector<OptionSpec>* options;
};

// --set ID:key=value targets one id (check_id vets it); --set key=value
// every target that has the key, and must reach at least one (`none_has`
// says what was searched in the message).
std::map<std::string, Settings> parse_sets(const std::vector<std::string>& sets,
                                           const std::vector<SetTarget>& targets,
                                           const std::function<void(const std::string&)>& check_id,
                                           const std::string& none_has) {
  std::map<std::string, Settings> out;
  for (const auto& s : sets) {
    const auto colon = s.find(':');
    const auto eq = s.find('=');
    if (colon != std::string::npos && (eq == std::string::npos || colon < eq)) {
      const std::string id = s.substr(0, colon);
      check_id(id);
      add_setting(out[id], s.substr(colon + 1));
      continue;
    }
    Settings one;
    add_setting(one, s);
    const auto& [key, value] = *one.begin();
    bool used = false;
    for (const auto& target : targets)
      for (const auto& spec : *target.options)
        if (spec.key == key) {
          out[target.id][key] = value;
          used = true;
        }
    if (!used) fail_usage(fmt::format("--set {}: {} has an option '{}'", s, none_has, key));
  }
  return out;
}

Dataset read_announced(const std::string& dir) {
  Dataset ds = read_dataset(dir);
  for (const auto& c : ds.ignored_columns) fmt::print(stderr, "note: manifest column '{}' is not used\n", c);
  return ds;
}

ReportContext report_context(std::string title, const RunArgs& a, std::uint64_t seed) {
  ReportContext ctx;
  ctx.title = std::move(title);
  ctx.command_line = a.command_line;
  ctx.bootstrap.resamples = a.bootstrap;
  ctx.bootstrap.seed = seed;
  return ctx;
}

// The run's journal, after the output folder rule (harness/journal.hpp):
// fresh, or with --resume the interrupted run's.
// --resume where there is no journal starts the run (a requeued job's first
// try), under the folder rule of a run without --resume.
Journal open_journal(const RunArgs& a, const nlohmann::json& fingerprint) {
  const auto file = std::filesystem::path(a.out) / "journal.jsonl";
  std::error_code exists_ec;
  const bool resume = a.resume && std::filesystem::exists(file, exists_ec);
  if (a.resume && !resume) fmt::print(stderr, "note: --resume: no {}: starting the run\n", file.string());
  prepare_out_folder(a.out, fingerprint, resume, a.force);
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec) fail_input(fmt::format("cannot create output folder {}: {}", a.out, ec.message()));
  return resume ? Journal::resume(file, fingerprint) : Journal::start(file, fingerprint);
}

// Exit status of an interrupted run (128 + SIGINT, as a shell reports it).
constexpr int kInterrupted = 130;

// An interrupted run says so; false: write no outputs (without --partial).
bool write_after_interrupt(const RunArgs& a, const RunResult& run, const Journal& journal) {
  fmt::print(stderr,
             "traitbench: interrupted: {} work units did not finish; {} holds the ones that did "
             "(run again with --resume to go on){}\n",
             run.units_missing, journal.file().string(),
             a.partial ? "; --partial: writing the outputs of what finished" : "; no summary written (--partial writes one)");
  return a.partial;
}

// Failed rows; a true leaf a pipeline did not find (not_found) is coverage,
// counted apart.
std::size_t failed_rows(const RunResult& run) {
  std::size_t failed = 0;
  for (const auto& r : run.rows) failed += !r.ok && r.failure != Failure::NotFound;
  return failed;
}

std::size_t not_found_rows(const RunResult& run) {
  std::size_t n = 0;
  for (const auto& r : run.rows) n += !r.ok && r.failure == Failure::NotFound;
  return n;
}

// --set ID:key=value targets a stage or a method of the pipeline (the run
// refuses ids that are neither); --set key=value every stage and method
// that has the key.
int run_pipeline_command(const RunArgs& a) {
  const Pipeline& p = find_pipeline(a.pipeline);
  if (a.dataset.empty()) fail_usage(fmt::format("run --pipeline {}: --dataset is required", p.name));
  PipelineOptions opts;
  opts.seed = parse_seed(a.seed, "--seed");
  opts.jobs = a.jobs;
  opts.shard = parse_shard(a.shard);
  std::vector<SetTarget> targets;
  // Unknown ids are left to run_pipeline's check of the pipeline.
  for (const auto& st : p.steps)
    if (const Stage* stage = builtin_stages().find(st.stage)) targets.push_back({st.stage, &stage->options});
  for (const auto& m : p.measures)
    if (const Method* method = builtin_methods().find(m.method)) targets.push_back({m.method, &method->options});
  opts.settings = parse_sets(a.sets, targets, [](const std::string&) {},
                             fmt::format("no stage or method of pipeline {}", p.name));
  check_dataset_or_stop(a.dataset, a.no_check);
  const Dataset ds = read_announced(a.dataset);
  const RunProvenance provenance{.dataset_root = a.dataset, .pipeline = p.name, .settings = opts.settings, .jobs = a.jobs};
  RunResult planned;
  planned.dataset = ds.name;
  planned.seed = opts.seed;
  planned.shard = opts.shard;
  for (const auto& m : p.measures) planned.methods.push_back(m.method);
  opts.execution = execution_policy(a.execution);
  Progress progress("pipeline " + p.name, progress_mode(a.execution));
  (void)pipeline_context(p, ds, opts);  // bad settings are refused before the folder is touched
  Journal journal = open_journal(a, run_fingerprint(planned, provenance));
  opts.journal = &journal;
  opts.progress = &progress;
  const auto result = run_pipeline(p, ds, opts);
  if (result.run.units_missing > 0 && !write_after_interrupt(a, result.run, journal)) return kInterrupted;
  ReportContext ctx = report_context(fmt::format("traitbench pipeline {}: {}", p.name, ds.name), a, opts.seed);
  ctx.provenance = provenance;
  ctx.extra_report = pipeline_report_md(p, result);
  ctx.extra_files = {{"segmentation.csv", segmentation_csv(result)},
                     {"matches.csv", matches_csv(result)},
                     {"stages.csv", stages_csv(result)}};
  const auto summary = write_run_outputs(a.out, result.run, ctx);
  std::size_t stopped = 0;
  for (const auto& pl : result.plants) stopped += !pl.ok;
  fmt::print("pipeline {} on {}: {} {}s ({} stopped by a stage), {} result rows ({} failed, {} for true leaves not "
             "found), {:.2f} s\n\n",
             p.name, ds.name, result.plants.size(), level_name(p.level), stopped, result.run.rows.size(),
             failed_rows(result.run), not_found_rows(result.run), result.run.wall_seconds);
  fmt::print("{}", summary_table(summary));
  fmt::print("\nwrote {0}/results.csv, {0}/summary.csv, {0}/summary.json, {0}/report.md, {0}/run.json, "
             "{0}/segmentation.csv, {0}/matches.csv, {0}/stages.csv\n",
             a.out);
  return result.run.units_missing > 0 ? kInterrupted : 0;
}

// A method that needs a part only a pipeline's stages supply (a stem axis:
// MethodInfo::needs_parts) fails on every sample of a direct run, whose
// samples are read from files (no parts) or built in. When the user did not
// choose the methods, such a method is left out, with the reason, rather
// than reported as failing on every sample; naming it in --methods runs it.
std::vector<std::string> leave_out_unfed(const Dataset& ds, std::vector<const Method*>& methods) {
  std::vector<std::string> out;
  std::vector<const Method*> kept;
  for (const Method* m : methods) {
    bool fed = m->needs_parts.empty();
    for (const auto& s : ds.samples) {
      if (fed) break;
      if (!s.loader || s.meta.level != m->level) continue;  // files carry no parts
      const Sample full = s.load();
      for (const auto& p : m->needs_parts) fed = fed || full.parts.count(p) > 0;
    }
    if (fed) {
      kept.push_back(m);
      continue;
    }
    out.push_back(fmt::format("{}: needs the part '{}' on its samples, which only a pipeline's stages supply and no "
                              "sample of {} carries; run it through a pipeline (traitbench list pipelines) or name "
                              "it in --methods to run it anyway",
                              m->id, fmt::join(m->needs_parts, "' or '"), ds.name));
  }
  methods = std::move(kept);
  return out;
}

}  // namespace

// --set ID:key=value targets one method (which must exist); --set key=value
// every selected method that has the key.
int run_command(const RunArgs& a) {
  if (!a.pipeline.empty()) return run_pipeline_command(a);
  const MethodCatalogue& reg = builtin_methods();
  auto methods = reg.match(a.methods);
  RunOptions opts;
  opts.seed = parse_seed(a.seed, "--seed");
  opts.jobs = a.jobs;
  opts.shard = parse_shard(a.shard);
  std::vector<SetTarget> targets;
  for (const auto* m : methods) targets.push_back({m->id, &m->options});
  opts.settings = parse_sets(a.sets, targets, [&](const std::string& id) { (void)reg.get(id); }, "no selected method");
  if (!a.dataset.empty()) check_dataset_or_stop(a.dataset, a.no_check);
  const Dataset ds = a.dataset.empty()
                         ? dataset_from_samples("builtin-analytic-leaves", builtin_leaf_set(opts.seed))
                         : read_announced(a.dataset);
  const auto left_out = a.methods == "*" ? leave_out_unfed(ds, methods) : std::vector<std::string>{};
  const RunProvenance provenance{.dataset_root = a.dataset, .pipeline = "", .settings = opts.settings, .jobs = a.jobs};
  RunResult planned;
  planned.dataset = ds.name;
  planned.seed = opts.seed;
  planned.shard = opts.shard;
  for (const auto* m : methods) planned.methods.push_back(m->id);
  opts.execution = execution_policy(a.execution);
  Progress progress("run", progress_mode(a.execution));
  // Bad settings are refused before the folder is touched (run_methods
  // checks them again for its other callers).
  for (const auto* m : methods)
    if (auto it = opts.settings.find(m->id); it != opts.settings.end()) validate_settings(m->id, m->options, it->second);
  Journal journal = open_journal(a, run_fingerprint(planned, provenance));
  opts.journal = &journal;
  opts.progress = &progress;
  const auto result = run_methods(ds, methods, opts);
  if (result.units_missing > 0 && !write_after_interrupt(a, result, journal)) return kInterrupted;
  ReportContext ctx = report_context(fmt::format("traitbench run: {}", ds.name), a, opts.seed);
  ctx.provenance = provenance;
  ctx.left_out = left_out;
  ctx.without_preprocessing = preprocessing_notes(planned.methods);
  const auto summary = write_run_outputs(a.out, result, ctx);
  fmt::print("{}: {} samples x {} methods, {} result rows ({} failed), {:.2f} s\n\n", ds.name, result.samples,
             result.methods.size(), result.rows.size(), failed_rows(result), result.wall_seconds);
  fmt::print("{}", summary_table(summary));
  if (const auto f = failure_summary(result); !f.empty()) fmt::print("\n{}", f);
  for (const auto& l : left_out) fmt::print("\nleft out: {}\n", l);
  for (const auto& l : ctx.without_preprocessing) fmt::print("\nwithout the paper's pre-processing: {}\n", l);
  fmt::print("\nwrote {0}/results.csv, {0}/summary.csv, {0}/summary.json, {0}/report.md, {0}/run.json\n", a.out);
  return result.units_missing > 0 ? kInterrupted : 0;
}

}  // namespace tb
