// `traitbench select`: runs every applicable method (or a pipeline's) on the
// same samples, writes the usual run files, and decides per trait which
// method to trust (harness/select.hpp): select.md, plots/select_<trait>.png,
// and the ranking on the terminal or as JSON. With --crop the samples are
// synthesised into OUT/data (seeded); --until-decided adds seeded batches
// (OUT/data_02, ...) until the top pair of every trait is decided.
// Exit 0 on success, 2 on usage errors and unreadable input.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <optional>

#include "core/error.hpp"
#include "core/random.hpp"
#include "datasets/manifest.hpp"
#include "harness/commands/commands.hpp"
#include "harness/outputs.hpp"
#include "harness/pipeline.hpp"
#include "harness/run.hpp"
#include "harness/select.hpp"
#include "synthetic/crop_file.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;

// What --crop names: a built-in preset's name or a crop file's path
// (synthetic/crop_file.hpp).
Preset crop_preset(const std::string& name_or_file) { return resolve_crop(name_or_file); }

// The run of one batch: methods, or the pipeline's stages and methods.
RunResult run_batch(const Dataset& ds, const SelectArgs& a, const std::vector<const Method*>& methods,
                    std::uint64_t seed) {
  if (!a.pipeline.empty()) {
    PipelineOptions po;
    po.seed = seed;
    po.jobs = a.jobs;
    return run_pipeline(find_pipeline(a.pipeline), ds, po).run;
  }
  RunOptions ro;
  ro.seed = seed;
  ro.jobs = a.jobs;
  return run_methods(ds, methods, ro);
}

// Sample id -> cluster label by the --cluster rule.
void add_clusters(std::map<std::string, std::string>& out, const Dataset& ds, const std::string& rule) {
  for (const auto& s : ds.samples) {
    if (rule == "file" && !s.path.empty())
      out[s.meta.id] = "file:" + fs::absolute(s.path).lexically_normal().string();
    else if (rule == "group" && !s.meta.group.empty())
      out[s.meta.id] = "group:" + s.meta.group;
  }
}

// Batch k >= 2 of a crop: its sample ids (and so its seeds and clusters)
// must not collide with the earlier batches'.
void rename_batch(Dataset& ds, int batch) {
  if (batch < 2) return;
  for (auto& s : ds.samples) s.meta.id = fmt::format("b{:02d}_{}", batch, s.meta.id);
}

bool all_decided(const std::vector<TraitSelection>& s) {
  return std::all_of(s.begin(), s.end(), [](const TraitSelection& t) { return t.decided; });
}

}  // namespace

SelectOutcome select_and_write(const SelectArgs& a) {
  SelectOutcome outcome;
  SelectOptions so;
  std::vector<const Method*> methods;
  Dataset first;
  std::uint64_t seed = 0;
  std::optional<Preset> crop;  // --crop: what each batch synthesises
  std::string preset;          // its name, for messages and titles
  try {
    seed = parse_seed(a.seed, "--seed");
    if (a.dataset.empty() == a.crop.empty()) fail_usage("select: give either --dataset DIR or --crop NAME");
    if (a.until_decided > 0 && a.crop.empty()) fail_usage("select: --until-decided needs --crop (it synthesises more samples)");
    if (a.count > 0 && a.crop.empty()) fail_usage("select: --count needs --crop");
    if (a.cluster != "file" && a.cluster != "group" && a.cluster != "none")
      fail_usage(fmt::format("select: --cluster {}: expected file, group or none", a.cluster));
    for (const auto& id : split_globs(a.traits)) so.traits.push_back(parse_trait(id));
    if (so.traits.empty()) fail_usage("select: --trait needs at least one trait id (traitbench list traits)");
    for (const auto& r : a.ropes)
      for (const auto& [t, v] : parse_rope(r, so.traits)) so.rope[t] = v;
    so.resamples = a.bootstrap;
    so.seed = seed;
    const auto measures = [&](const Method& m) {
      return std::any_of(so.traits.begin(), so.traits.end(), [&](Trait t) {
        return std::find(m.traits.begin(), m.traits.end(), t) != m.traits.end();
      });
    };
    if (!a.pipeline.empty()) {
      const Pipeline& p = find_pipeline(a.pipeline);
      for (const auto& pm : p.measures)
        if (const Method* m = builtin_methods().find(pm.method); m && measures(*m)) methods.push_back(m);
    } else {
      for (const Method* m : builtin_methods().match(a.methods))
        if (measures(*m)) methods.push_back(m);
    }
    if (methods.empty())
      fail_usage(fmt::format("select: no method of {} measures {} (traitbench list methods)",
                             a.pipeline.empty() ? "--methods " + a.methods : "pipeline " + a.pipeline, a.traits));
    if (!a.crop.empty()) {
      crop = crop_preset(a.crop);
      preset = crop->name;
    }
  } catch (const Error& e) {
    fmt::print(stderr, "traitbench: {}\n", e.what());
    outcome.status = 2;
    return outcome;
  }
  try {
    if (!crop) first = read_dataset(a.dataset);
  } catch (const Error& e) {
    fmt::print(stderr, "traitbench: {}\n", e.what());
    outcome.status = 2;
    return outcome;
  }
  // A readable dataset is checked before any work, as `run` does: an error
  // that would silently give wrong answers stops it (exit 1).
  if (!crop) check_dataset_or_stop(a.dataset, a.no_check);

  // The samples: the dataset, or the crop's first batch (the seed as typed,
  // so that `synth --preset P --seed S` writes the same data).
  std::vector<std::string> data_lines;
  int total_samples = 0;
  const auto synth_batch = [&](int batch, int count) {
    SynthOptions sy;
    sy.preset = preset;
    sy.crop = crop;
    sy.count = count;
    sy.seed = batch == 1 ? seed : derive_seed(seed, "select-batch", std::to_string(batch));
    sy.out = fs::path(a.out) / (batch == 1 ? std::string("data") : fmt::format("data_{:02d}", batch));
    sy.jobs = a.jobs;
    const auto r = synthesize(sy);
    total_samples += r.samples;
    data_lines.push_back(fmt::format("crop {} batch {}: {} samples synthesised with seed {} into {}", preset, batch,
                                     r.samples, sy.seed, sy.out.string()));
    Dataset ds = read_dataset(sy.out);
    rename_batch(ds, batch);
    return ds;
  };
  if (!preset.empty()) {
    const int count = a.count > 0 ? a.count : crop->count;
    first = synth_batch(1, a.until_decided > 0 ? std::min(count, a.until_decided) : count);
  } else {
    for (const auto& c : first.ignored_columns) fmt::print(stderr, "note: manifest column '{}' is not used\n", c);
    data_lines.push_back(fmt::format("dataset {} ({} manifest rows)", fs::absolute(a.dataset).lexically_normal().string(),
                                     first.samples.size()));
  }

  std::map<std::string, std::string> clusters;
  add_clusters(clusters, first, a.cluster);
  RunResult run = run_batch(first, a, methods, seed);
  std::vector<TraitSelection> selections = select_methods(run.rows, clusters, so);
  for (int batch = 2; !preset.empty() && a.until_decided > total_samples && !all_decided(selections); ++batch) {
    // The next batch: what the estimate asks for (at least the first
    // batch's size), never past the maximum.
    double wanted = 0.0;
    for (const auto& s : selections)
      if (!s.decided) wanted = std::max(wanted, std::isfinite(s.more_clusters) ? s.more_clusters : 1e9);
    const int room = a.until_decided - total_samples;
    const int step = a.count > 0 ? a.count : crop->count;
    const int next = std::min(room, std::max(step, static_cast<int>(std::min(wanted, 1e9))));
    const Dataset more = synth_batch(batch, next);
    add_clusters(clusters, more, a.cluster);
    RunResult r = run_batch(more, a, methods, seed);
    run.rows.insert(run.rows.end(), std::make_move_iterator(r.rows.begin()), std::make_move_iterator(r.rows.end()));
    run.samples += r.samples;
    run.wall_seconds += r.wall_seconds;
    selections = select_methods(run.rows, clusters, so);
  }
  if (!preset.empty() && a.until_decided > 0)
    data_lines.push_back(fmt::format("--until-decided {}: {} samples in all; {}", a.until_decided, total_samples,
                                     all_decided(selections) ? "every trait decided" : "not every trait decided"));

  std::vector<std::string> context{fmt::format("command: `{}`", a.command_line)};
  for (const auto& l : data_lines) context.push_back(l);
  std::vector<std::string> ids;
  for (const auto* m : methods) ids.push_back(m->id);
  context.push_back(fmt::format("methods compared: {}{}", fmt::join(ids, ", "),
                                a.pipeline.empty() ? "" : fmt::format(" (the measures of pipeline {})", a.pipeline)));
  const std::string cluster_line = a.cluster == "file" ? "clusters (--cluster file): samples read from the same scan file are one "
                                            "cluster (the leaves of one plant's labelled scan); every other sample "
                                            "stands alone"
                    : a.cluster == "group" ? "clusters (--cluster group): samples with the same manifest `group` are one "
                                             "cluster; a sample without a group stands alone"
                                           : "clusters (--cluster none): every sample stands alone";
  context.push_back(cluster_line);
  context.push_back(fmt::format("seed {}, {} bootstrap resamples", seed, so.resamples));

  ReportContext ctx;
  ctx.title = fmt::format("traitbench select: {}", preset.empty() ? first.name : preset);
  ctx.command_line = a.command_line;
  ctx.bootstrap.resamples = a.bootstrap;
  ctx.bootstrap.seed = seed;
  ctx.provenance = {.dataset_root = preset.empty() ? fs::path(a.dataset) : fs::path(a.out) / "data",
                    .pipeline = a.pipeline,
                    .settings = {},
                    .jobs = a.jobs};
  std::vector<std::string> plot_files;
  for (const auto& s : selections) {
    const std::string file = fmt::format("plots/select_{}.png", trait_id(s.trait));
    ctx.extra_files.emplace_back(file, selection_png(s));
    plot_files.push_back(file);
  }
  ctx.extra_files.emplace_back("select.md", selection_markdown(selections, context, plot_files, so));
  ctx.extra_files.emplace_back("select.json", selection_json(selections) + "\n");
  (void)write_run_outputs(a.out, run, ctx);

  std::size_t failed = 0;
  for (const auto& r : run.rows) failed += !r.ok;
  std::string& text = outcome.text;
  text += fmt::format("{}: {} samples x {} methods, {} result rows ({} failed), {:.2f} s\n\n",
                      preset.empty() ? first.name : preset, run.samples, methods.size(), run.rows.size(), failed,
                      run.wall_seconds);
  if (!preset.empty())
    for (const auto& l : data_lines) text += l + "\n";
  text += cluster_line + "\n\n";  // what "clusters" below means
  text += selection_text(selections);
  text += fmt::format("wrote {0}/select.md, {0}/select.json, {0}/plots/select_*.png and the run files "
                      "({0}/results.csv, report.md, run.json)\n",
                      a.out);
  outcome.selections = std::move(selections);
  outcome.rows = std::move(run.rows);
  outcome.context = std::move(context);
  return outcome;
}

int select_command(const SelectArgs& a) {
  const SelectOutcome o = select_and_write(a);
  if (o.status != 0) return o.status;
  if (a.json)
    fmt::print("{}\n", selection_json(o.selections));
  else
    fmt::print("{}", o.text);
  return 0;
}

}  // namespace tb
