// Running an experiment (experiment.hpp): synthesise the preset's data, run
// its methods or pipeline, set the paper's figures beside ours, and run each
// sweep; the report's sections are built in harness/experiment_report.cpp.
#include "harness/experiment.hpp"

#include <algorithm>
#include <array>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "harness/build_info.hpp"
#include "harness/experiment_report.hpp"
#include "harness/journal.hpp"
#include "harness/outputs.hpp"
#include "harness/provenance.hpp"
#include "harness/run_provenance.hpp"
#include "harness/synth.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using internal::Configured;
using internal::SweepCurves;

// What an experiment writes into its folder (the folder rule's entries).
constexpr std::array<const char*, 6> kExperimentEntries = {"journal.jsonl", "report.md", "data", "run", "sweeps",
                                                           "reference_truth.csv"};

// DIR/journal.jsonl under the folder rule (experiment.hpp, "Resume").
Journal open_experiment_journal(const fs::path& out, const json& fingerprint, bool resume, bool force) {
  const fs::path file = out / "journal.jsonl";
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec))
    fail_usage(fmt::format("experiment --out {}: exists and is not a folder", out.string()));
  std::vector<fs::path> ours;
  if (fs::is_directory(out, ec))
    for (const auto& entry : fs::directory_iterator(out, ec))
      if (std::find(kExperimentEntries.begin(), kExperimentEntries.end(), entry.path().filename().string()) !=
          kExperimentEntries.end())
        ours.push_back(entry.path());
  std::sort(ours.begin(), ours.end());
  const auto previous = journal_fingerprint(file);
  if (resume && previous && *previous == fingerprint) return Journal::resume(file, fingerprint);
  if (resume && previous && !force)
    fail_usage(fmt::format("experiment --resume: {} is the journal of a different experiment ({} differ); run "
                           "without --resume into another folder, or with --force to start this one again",
                           file.string(), fingerprint_differences(*previous, fingerprint)));
  if (resume && !previous) fmt::print(stderr, "note: --resume: no {}: starting the experiment\n", file.string());
  if (!ours.empty()) {
    const bool same = previous && *previous == fingerprint;
    if (!same && !force) {
      std::string names;
      for (const auto& p : ours) names += (names.empty() ? "" : ", ") + p.filename().string();
      fail_usage(fmt::format(
          "experiment --out {} holds the outputs of {} ({}); choose a new folder, --resume it, or --force to "
          "remove them and run again",
          out.string(),
          previous ? fmt::format("a different experiment ({} differ)", fingerprint_differences(*previous, fingerprint))
                   : std::string("an unknown experiment (no journal.jsonl)"),
          names));
    }
    // The same experiment again, or --force: none of the old files may outlive it.
    for (const auto& p : ours) {
      fs::remove_all(p, ec);
      if (ec) fail_input(fmt::format("experiment --out {}: cannot remove {}: {}", out.string(), p.string(), ec.message()));
    }
  }
  fs::create_directories(out, ec);
  if (ec) fail_input(fmt::format("experiment: cannot create output folder {}: {}", out.string(), ec.message()));
  return Journal::start(file, fingerprint);
}

// The experiment's journal and its run steps' journals.
class Steps {
 public:
  Steps(const fs::path& out, const ExperimentSpec& e, const ExperimentContext& ctx)
      : out_(out), resume_(ctx.resume), journal_(open_experiment_journal(out, experiment_fingerprint(e), ctx.resume, ctx.force)) {}

  // A dataset synthesised into `folder` in this try or an earlier one.
  [[nodiscard]] bool synthesised(const fs::path& folder) const { return journal_.find(synth_step(folder)) != nullptr; }
  void finished_synthesis(const fs::path& folder) { journal_.append(synth_step(folder), json::object()); }

  // The journal of a run step (`file`, inside the experiment's folder): the
  // earlier try's when resuming (Journal::resume refuses another run's),
  // else a new one.
  [[nodiscard]] Journal run_journal(const fs::path& file, const json& fingerprint) const {
    std::error_code ec;
    if (resume_ && fs::exists(file, ec)) return Journal::resume(file, fingerprint);
    fs::create_directories(file.parent_path(), ec);
    if (ec) fail_input(fmt::format("experiment: cannot create {}: {}", file.parent_path().string(), ec.message()));
    return Journal::start(file, fingerprint);
  }

  // A run step stopped by Ctrl-C: nothing is written from its partial rows.
  static void check_finished(const RunResult& run, const Journal& journal) {
    if (run.units_missing == 0) return;
    throw ExperimentInterrupted(fmt::format("experiment: interrupted: {} work units did not finish; {} holds the "
                                            "ones that did (experiment --resume goes on)",
                                            run.units_missing, journal.file().string()));
  }

 private:
  [[nodiscard]] json synth_step(const fs::path& folder) const {
    return json{{"step", "synth"}, {"folder", folder.lexically_relative(out_).generic_string()}};
  }
  fs::path out_;
  bool resume_;
  Journal journal_;
};

// What a run's journal fingerprints (harness/run_provenance.hpp).
json step_fingerprint(const Dataset& ds, const ExperimentSpec& e, std::vector<std::string> methods,
                      const RunProvenance& provenance) {
  RunResult planned;
  planned.dataset = ds.name;
  planned.seed = e.seed;
  planned.methods = std::move(methods);
  return run_fingerprint(planned, provenance);
}

std::vector<std::string> ids(const std::vector<const Method*>& methods) {
  std::vector<std::string> out;
  for (const Method* m : methods) out.push_back(m->id);
  return out;
}

std::vector<std::string> pipeline_methods(const Pipeline& p) {
  std::vector<std::string> out;
  for (const auto& m : p.measures) out.push_back(m.method);
  return out;
}

// The experiment's option overrides, with a sweep's over them.
std::map<std::string, Settings> settings_of(const ExperimentSpec& e, const SweepSpec* sweep = nullptr) {
  std::map<std::string, Settings> out;
  for (const auto& [id, kv] : e.settings) out[id] = Settings(kv.begin(), kv.end());
  if (sweep)
    for (const auto& [id, kv] : sweep->settings)
      for (const auto& [k, v] : kv) out[id][k] = v;
  return out;
}

// Options of a run or a pipeline run: the experiment's seed, the context's jobs.
template <class Options>
Options options_for(const ExperimentSpec& e, const ExperimentContext& ctx) {
  Options o;
  o.seed = e.seed;
  o.jobs = ctx.jobs;
  o.execution = ctx.execution;
  o.progress = ctx.progress;
  return o;
}

Configured synth_and_run(const ExperimentSpec& e, const fs::path& dir, SynthOptions so, const ExperimentContext& ctx,
                         const std::string& title, Steps& steps) {
  so.out = dir / "data";
  so.jobs = ctx.jobs;
  so.progress = ctx.progress;
  if (!steps.synthesised(so.out)) {
    (void)synthesize(so);
    steps.finished_synthesis(so.out);
  }
  const Dataset ds = read_dataset(so.out);
  const fs::path journal_file = dir / "run" / "journal.jsonl";
  Configured c;
  ReportContext rc;
  rc.title = title;
  rc.command_line = ctx.command_line;
  rc.bootstrap.resamples = e.bootstrap;
  rc.bootstrap.seed = e.seed;
  if (!e.pipeline.empty()) {
    auto po = options_for<PipelineOptions>(e, ctx);
    po.settings = settings_of(e);
    const Pipeline& p = find_pipeline(e.pipeline);
    rc.provenance = {.dataset_root = so.out, .pipeline = p.name, .settings = po.settings, .jobs = ctx.jobs};
    Journal journal = steps.run_journal(journal_file, step_fingerprint(ds, e, pipeline_methods(p), rc.provenance));
    po.journal = &journal;
    const PipelineResult pr = run_pipeline(p, ds, po);
    Steps::check_finished(pr.run, journal);
    rc.extra_report = pipeline_report_md(p, pr);
    rc.extra_files = {{"segmentation.csv", segmentation_csv(pr)},
                      {"matches.csv", matches_csv(pr)},
                      {"stages.csv", stages_csv(pr)}};
    c.run = pr.run;
    c.segmentation_md = internal::segmentation_table(pr);
    c.registration_md = internal::registration_table(pr);
    c.targets_md = internal::targets_section(e, pr);
  } else {
    auto ro = options_for<RunOptions>(e, ctx);
    ro.settings = settings_of(e);
    const auto methods = builtin_methods().match(e.methods);
    rc.provenance = {.dataset_root = so.out, .pipeline = "", .settings = ro.settings, .jobs = ctx.jobs};
    Journal journal = steps.run_journal(journal_file, step_fingerprint(ds, e, ids(methods), rc.provenance));
    ro.journal = &journal;
    rc.without_preprocessing = preprocessing_notes(ids(methods));
    c.run = run_methods(ds, methods, ro);
    Steps::check_finished(c.run, journal);
  }
  c.summary = write_run_outputs(dir / "run", c.run, rc);
  return c;
}

// One value of a sweep: its rows of sweep.csv and its points on the curves.
void add_points(const SweepSpec& sw, double value, const std::vector<SummaryRow>& summary, std::string& csv,
                SweepCurves& measured) {
  for (const auto& s : summary) {
    const double m = s.agreement.at(sw.metric).value;
    const double signed_error = s.agreement.at("mpe").value;
    csv += fmt::format("{},{},{},{},{},{}\n", value, s.method, trait_id(s.trait), s.agreement.n, m, signed_error);
    auto& curve = measured.curves[{s.method, s.trait}];
    curve.name = s.method;
    curve.x.push_back(value);
    curve.y.push_back(m);
    auto& sc = measured.signed_curves[{s.method, s.trait}];
    sc.name = s.method;
    sc.x.push_back(value);
    sc.y.push_back(signed_error);
  }
}

// A sweep's runs are summarised without intervals: the curves plot the metric only.
std::vector<SummaryRow> point_summary(const ExperimentSpec& e, const RunResult& run) {
  BootstrapOptions bo;
  bo.resamples = 0;
  bo.seed = e.seed;
  return summarize(run, bo);
}

// The median over plants of the registration's point RMS against the true
// poses after each plant's last registration step, mm; "–" without one.
std::string median_point_rms(const PipelineResult& pr) {
  std::map<std::string, double> last_rms;
  for (const auto& st : pr.stages)
    if (st.ok)
      if (const auto it = st.report.values.find("point_rms"); it != st.report.values.end())
        last_rms[st.plant_id] = it->second;  // stages are in step order per plant
  std::vector<double> rms;
  for (const auto& [id, v] : last_rms) rms.push_back(v);
  std::sort(rms.begin(), rms.end());
  if (rms.empty()) return "–";
  const std::size_t h = rms.size() / 2;
  return format_fixed(1e3 * (rms.size() % 2 ? rms[h] : 0.5 * (rms[h - 1] + rms[h])), 2);
}

// An option sweep's value runs on the main data and writes no run folder
// (runs/ holds the data sweeps' new data); its journal goes beside sweep.csv.
fs::path option_journal(const fs::path& out, const SweepSpec& sw, double value) {
  return out / "sweeps" / sw.name / "journals" / fmt::format("{}_{}.jsonl", sw.option, value);
}

// The whole pipeline again on the main data, one stage's or method's option
// at `value`.
void sweep_pipeline_option(const ExperimentSpec& e, const SweepSpec& sw, double value, const fs::path& out,
                           const ExperimentContext& ctx, Steps& steps, std::string& csv, SweepCurves& measured) {
  const Dataset ds = read_dataset(out / "data");
  auto po = options_for<PipelineOptions>(e, ctx);
  po.settings = settings_of(e, &sw);
  po.settings[sw.method][sw.option] = fmt::format("{}", value);
  const Pipeline& p = find_pipeline(e.pipeline);
  const RunProvenance provenance{.dataset_root = out / "data", .pipeline = p.name, .settings = po.settings, .jobs = ctx.jobs};
  Journal journal = steps.run_journal(option_journal(out, sw, value), step_fingerprint(ds, e, pipeline_methods(p), provenance));
  po.journal = &journal;
  const PipelineResult pr = run_pipeline(p, ds, po);
  Steps::check_finished(pr.run, journal);
  std::size_t found = 0, truth = 0, predicted = 0, stopped = 0;
  for (const auto& pl : pr.plants) {
    stopped += !pl.ok;
    if (pl.segmentation) {
      found += pl.segmentation->leaves_found;
      truth += pl.segmentation->leaves_true;
      predicted += pl.segmentation->leaves_predicted;
    }
  }
  measured.pipeline_rows +=
      fmt::format("| {} | {}/{} | {} | {} | {} |\n", value, found, truth, predicted, stopped, median_point_rms(pr));
  add_points(sw, value, point_summary(e, pr.run), csv, measured);
}

// The main data again, the swept method(s) with the option at `value`.
void sweep_method_option(const ExperimentSpec& e, const SweepSpec& sw, double value, const fs::path& out,
                         const ExperimentContext& ctx, Steps& steps, std::string& csv, SweepCurves& measured) {
  const Dataset ds = read_dataset(out / "data");
  auto ro = options_for<RunOptions>(e, ctx);
  const auto methods = builtin_methods().match(sw.method);
  // The settings of the swept methods only (a run refuses settings for
  // methods it does not run).
  const auto swept = [&](const std::string& id) {
    return std::any_of(methods.begin(), methods.end(), [&](const Method* m) { return m->id == id; });
  };
  for (auto& [id, kv] : settings_of(e, &sw))
    if (swept(id)) ro.settings[id] = std::move(kv);
  for (const Method* m : methods) ro.settings[m->id][sw.option] = fmt::format("{}", value);
  const RunProvenance provenance{.dataset_root = out / "data", .pipeline = "", .settings = ro.settings, .jobs = ctx.jobs};
  Journal journal = steps.run_journal(option_journal(out, sw, value), step_fingerprint(ds, e, ids(methods), provenance));
  ro.journal = &journal;
  const RunResult run = run_methods(ds, methods, ro);
  Steps::check_finished(run, journal);
  add_points(sw, value, point_summary(e, run), csv, measured);
}

}  // namespace

json experiment_fingerprint(const ExperimentSpec& e) {
  return json{{"experiment", e.name}, {"file_hash", e.file_hash}, {"seed", e.seed}, {"commit", commit_of(build_source_dir()).commit}};
}

std::string run_experiment(const ExperimentSpec& e, const fs::path& out, const ExperimentContext& ctx) {
  const Preset& preset = find_preset(e.preset);
  SynthOptions base;
  base.preset = e.preset;
  base.count = e.count;
  base.seed = e.seed;
  base.sensor = e.sensor;
  base.plant_cloud = parse_plant_cloud(e.plant_cloud);
  base.write_views = e.write_views;
  base.pose_rotation_error_deg = e.pose_rotation_error_deg;
  base.pose_translation_error = e.pose_translation_error;
  Steps steps(out, e, ctx);
  const auto main = synth_and_run(e, out, base, ctx, fmt::format("{}: {}", e.name, e.preset), steps);

  std::string md = fmt::format("# Experiment {}\n\n{}\n", e.name, e.description);
  md += main.targets_md;  // at the top: whether the pipeline did what the paper's did
  md += "\n";
  md += fmt::format("- data: preset `{}` ({}), {} samples, sensor {}, seed {}\n", e.preset, preset.description,
                    main.run.samples, sensor_name(e.sensor.value_or(preset.sensor)), e.seed);
  md += e.selection.empty()
            ? std::string("- selection: not stated (every sample the preset draws is scored; the experiment file "
                          "names no selection of the paper's)\n")
            : fmt::format("- selection: {}\n", e.selection);
  if (!e.pipeline.empty()) md += fmt::format("- pipeline: `{}` (its stages and their costs: [run/report.md](run/report.md))\n", e.pipeline);
  if (e.write_views)
    md += fmt::format("- raw views synthesised; the rig's reported view poses err by {} ° and {} mm per view (random "
                      "directions, seeded)\n",
                      e.pose_rotation_error_deg, e.pose_translation_error * 1e3);
  md += fmt::format("- methods: {}\n- commit: {}\n", fmt::join(main.run.methods, ", "), source_commit());
  for (const auto& [id, kv] : e.settings)
    for (const auto& [k, v] : kv) md += fmt::format("- setting: `{}` {} = {}\n", id, k, v);
  if (e.plant_cloud == "organs")
    md += "- plant rows: the plant's own points only (leaves, petioles, stem; segmentation assumed perfect)\n";
  if (!ctx.command_line.empty()) md += fmt::format("- command: `{}`\n", ctx.command_line);
  md += "- the main run's full report: [run/report.md](run/report.md)\n";
  if (e.pipeline.empty())
    for (const auto& l : preprocessing_notes(main.run.methods)) md += fmt::format("- without the paper's pre-processing: {}\n", l);
  md += main.segmentation_md;
  md += main.registration_md;
  if (!e.reference_truth.empty()) {
    write_file_atomic(out / "reference_truth.csv", reference_truth_csv(main.run, e.reference_truth, e.seed));
    md += internal::reference_truth_section(e, main);
  }

  for (const auto& p : e.published) md += internal::published_section(e, p, main, ctx);
  for (const auto& f : e.fits) md += internal::fits_section(e, f, main, ctx);
  for (const auto& r : e.rows) md += internal::rows_section(e, r, main, ctx);

  for (const auto& sw : e.sweeps) {
    const fs::path dir = out / "sweeps" / sw.name;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) fail_input(fmt::format("experiment: cannot create {}: {}", dir.string(), ec.message()));
    const std::string xname = sw.parameter == "option" ? sw.option : sw.parameter;
    std::string csv = fmt::format("{},method,trait,n,{},mpe\n", xname, sw.metric);
    SweepCurves measured;
    for (double value : sw.values) {
      if (sw.parameter == "reference_scale") {
        // The main run's estimates against the reference truth at this
        // multiple of the error model: nothing runs again. Only the traits
        // the protocol lists (the others do not move).
        RunResult scored = with_reference_truth(main.run, e.reference_truth, e.seed, value);
        std::erase_if(scored.rows, [&](const ResultRow& r) { return !e.reference_truth.contains(r.trait); });
        add_points(sw, value, point_summary(e, scored), csv, measured);
        continue;
      }
      if (sw.parameter == "option" && !e.pipeline.empty()) {
        sweep_pipeline_option(e, sw, value, out, ctx, steps, csv, measured);
        continue;
      }
      if (sw.parameter == "option") {
        sweep_method_option(e, sw, value, out, ctx, steps, csv, measured);
        continue;
      }
      // New data at this value.
      SynthOptions so = base;
      so.count = sw.count > 0 ? sw.count : e.count;
      if (sw.sensor) so.sensor = sw.sensor;
      so.extra_noise_sd = (sw.parameter == "noise_mm" ? value : sw.noise_mm) * 1e-3;
      so.ideal_density = (sw.parameter == "density_per_mm2" ? value : sw.density_per_mm2) * 1e6;
      so.keep_fraction = sw.parameter == "keep_fraction" ? value : sw.keep_fraction;
      ExperimentSpec with = e;
      for (const auto& [id, kv] : sw.settings)
        for (const auto& [k, v] : kv) with.settings[id][k] = v;
      const auto c = synth_and_run(with, dir / "runs" / fmt::format("{}_{}", sw.parameter, value), so, ctx,
                                   fmt::format("{}: sweep {} = {}", e.name, sw.parameter, value), steps);
      add_points(sw, value, c.summary, csv, measured);
    }
    write_file_atomic(dir / "sweep.csv", csv);
    md += internal::sweep_section(e, sw, measured, out);
  }
  write_file_atomic(out / "report.md", md);
  return md;
}

}  // namespace tb
