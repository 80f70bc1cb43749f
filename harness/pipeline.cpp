#include "harness/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/random.hpp"
#include "harness/pipeline_file.hpp"
#include "harness/unit_json.hpp"

namespace tb {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string known_names() {
  std::string s;
  for (const auto& p : builtin_pipelines()) s += (s.empty() ? "" : ", ") + p.name;
  return s;
}

// Per-view and per-leaf steps: counts add up over the pieces, other values
// (means, thresholds, residuals) are averaged.
bool is_count(const std::string& key) {
  return key.find("points") != std::string::npos || key == "views" || key == "leaves" || key == "removed" ||
         key == "kept";
}

void accumulate(StageReport& into, const StageReport& piece, std::map<std::string, int>& n) {
  for (const auto& [k, x] : piece.values) {
    into.values[k] += x;
    ++n[k];
  }
}

void finish_means(StageReport& r, const std::map<std::string, int>& n) {
  for (auto& [k, x] : r.values)
    if (!is_count(k)) x /= std::max(1, n.at(k));
}

// The unit's plant, after checking that the unit belongs to this run (a
// journal of another run is refused).
const PlantSource& plant_of(const PlantUnit& unit, const PipelineRunContext& context) {
  if (unit.pipeline != context.pipeline->name)
    fail_usage(fmt::format("plant unit: pipeline {} is not the run's ({})", unit.pipeline, context.pipeline->name));
  if (unit.plant >= context.plants.size() || context.plants[unit.plant].source.meta.id != unit.plant_id)
    fail_usage(fmt::format("plant unit: plant {} is not at position {} of the run's plants", unit.plant_id, unit.plant));
  if (unit.step_settings.size() != context.pipeline->steps.size() ||
      unit.measure_settings.size() != context.pipeline->measures.size())
    fail_usage(fmt::format("plant unit {}: settings for {} steps and {} measures, the pipeline has {} and {}",
                           unit.plant_id, unit.step_settings.size(), unit.measure_settings.size(),
                           context.pipeline->steps.size(), context.pipeline->measures.size()));
  return context.plants[unit.plant];
}

// A plant's output before anything ran: not ok, no rows.
PlantUnitOutput stopped_plant(const Sample& meta) {
  PlantUnitOutput out;
  out.plant.plant_id = meta.id;
  out.plant.group = meta.group;
  out.plant.species = meta.species;
  return out;
}

// Coverage (issue 17): the true leaves of a plant pipeline's plant that no
// matched part measured get rows too, status not_found, every leaf method's
// traits, `why` in the error; so a leaf that was never found is counted
// (n_unmatched) instead of silently missing from the scored rows.
void add_not_found_rows(std::vector<ResultRow>& rows, const PlantSource* plant, const std::set<int>& measured,
                        const PipelineRunContext& context, const std::string& why) {
  const Pipeline& p = *context.pipeline;
  if (!plant || p.level == Level::Leaf) return;
  for (const auto* l : plant->leaves) {
    if (l->label && measured.count(*l->label)) continue;
    for (const Method* m : context.methods) {
      if (m->level != Level::Leaf) continue;
      MethodOutcome outcome;
      outcome.error = fmt::format("{}: pipeline {}: {}", m->id, p.name, why);
      outcome.failure = Failure::NotFound;
      add_method_rows(rows, l->meta, *m, outcome);
    }
  }
}

// The rows of the pipeline's own-level methods on a plant that stopped
// (out.plant.error says where), and its true leaves as not found.
void add_stopped_rows(PlantUnitOutput& out, const Sample& meta, const PipelineRunContext& context,
                      const PlantSource* plant, Failure failure = Failure::Error) {
  const Pipeline& p = *context.pipeline;
  for (const Method* m : context.methods) {
    if (m->level != p.level) continue;
    MethodOutcome outcome;
    outcome.error = fmt::format("{}: pipeline {} stopped: {}", m->id, p.name, out.plant.error);
    outcome.failure = failure;
    add_method_rows(out.rows, meta, *m, outcome);
  }
  add_not_found_rows(out.rows, plant, {}, context, "the plant's pipeline stopped before its leaves: " + out.plant.error);
  if (plant && p.level != Level::Leaf) out.plant.listed_leaves = plant->leaves.size();
}

}  // namespace

PlantUnitOutput run_plant_unit(const PlantUnit& unit, const PipelineRunContext& context) {
  const Pipeline& p = *context.pipeline;
  const PlantSource& plant = plant_of(unit, context);
  const auto& stages = context.stages;
  const auto& methods = context.methods;
  PlantUnitOutput out = stopped_plant(plant.source.meta);
  const std::string& pid = out.plant.plant_id;

  std::optional<Sample> sample;
  try {
    sample = plant.source.load();
  } catch (const std::exception& e) {
    out.plant.error = std::string("load failed: ") + e.what();
  }
  std::optional<PointCloud> reference;
  if (sample) {
    out.plant.ok = true;
    for (std::size_t i = 0; i < p.steps.size(); ++i) {
      const auto& step = p.steps[i];
      const Stage& stage = *stages[i];
      StageRecord rec;
      rec.plant_id = pid;
      rec.step = i;
      rec.stage = stage.id;
      if ((step.optional_without_views || step.per_view) && sample->views.empty()) {
        rec.ok = true;
        rec.points_in = rec.points_out = sample->cloud.size();
        rec.report.notes.push_back(fmt::format("{}: skipped, the sample has no raw views", stage.id));
        out.stages.push_back(std::move(rec));
        continue;
      }
      // The reference for organ matching: the cloud that entered the first
      // segmentation stage (scored only when leaf parts come out in the end).
      if (!reference && stage.id.rfind("seg.", 0) == 0) reference = sample->cloud;
      StageCall call;
      call.settings = unit.step_settings.at(i);
      call.seed = derive_seed(unit.seed, pid, fmt::format("{}:{}", i, stage.id));
      const auto t0 = std::chrono::steady_clock::now();
      try {
        std::map<std::string, int> pieces;
        if (step.per_view) {
          for (std::size_t v = 0; v < sample->views.size(); ++v) {
            Sample view;
            view.id = fmt::format("{} view {}", pid, v);
            view.level = Level::Plant;
            view.cloud = std::move(sample->views[v].cloud);
            view.source_path = sample->source_path;
            rec.points_in += view.cloud.size();
            StageCall vc = call;
            vc.seed = derive_seed(call.seed, std::to_string(v));
            try {
              accumulate(rec.report, apply_stage(stage, view, vc), pieces);
            } catch (...) {
              sample->views[v].cloud = std::move(view.cloud);
              throw;
            }
            rec.points_out += view.cloud.size();
            sample->views[v].cloud = std::move(view.cloud);
          }
          finish_means(rec.report, pieces);
          rec.report.notes.push_back(fmt::format("{}: applied to each of {} views (counts summed, other values "
                                                 "averaged)",
                                                 stage.id, sample->views.size()));
        } else if (step.per_leaf) {
          std::size_t leaves = 0;
          for (auto& [name, part] : sample->parts) {
            if (!is_leaf_part(name)) continue;
            Sample leaf;
            leaf.id = fmt::format("{} {}", pid, name);
            leaf.level = Level::Leaf;
            leaf.frame = sample->frame;
            leaf.cloud = part;
            leaf.source_path = sample->source_path;
            rec.points_in += leaf.cloud.size();
            StageCall lc = call;
            lc.seed = derive_seed(call.seed, name);
            accumulate(rec.report, apply_stage(stage, leaf, lc), pieces);
            rec.points_out += leaf.cloud.size();
            part = std::move(leaf.cloud);
            ++leaves;
          }
          finish_means(rec.report, pieces);
          rec.report.notes.push_back(fmt::format("{}: applied to each of {} leaves (counts summed, other values "
                                                 "averaged)",
                                                 stage.id, leaves));
        } else {
          rec.points_in = sample->cloud.size();
          if (step.optional_without_views) {  // a registration step: its input is the raw views
            rec.points_in = 0;
            for (const auto& v : sample->views) rec.points_in += v.cloud.size();
          }
          rec.report = apply_stage(stage, *sample, call);
          rec.points_out = sample->cloud.size();
        }
        rec.ok = true;
      } catch (const std::exception& e) {
        rec.error = e.what();
      }
      rec.seconds = seconds_since(t0);
      const bool ok = rec.ok;
      const std::string error = rec.error;
      out.stages.push_back(std::move(rec));
      if (!ok) {
        out.plant.ok = false;
        out.plant.error = fmt::format("stage {} ({}): {}", i + 1, stage.id, error);
        break;
      }
    }
  }

  // Methods of the pipeline's level, on the unit itself.
  for (std::size_t k = 0; k < methods.size(); ++k) {
    const Method* m = methods[k];
    if (m->level != p.level) continue;
    if (!out.plant.ok) continue;
    MethodCall call;
    call.settings = unit.measure_settings.at(k);
    call.seed = derive_seed(unit.seed, pid, m->id);
    add_method_rows(out.rows, plant.source.meta, *m, run_one(*m, *sample, call));
  }
  if (!out.plant.ok) {
    add_stopped_rows(out, plant.source.meta, context, &plant);
    return out;
  }
  out.plant.points = sample->cloud.size();
  if (p.level == Level::Leaf) return out;

  // Segmentation score and matched leaves.
  const bool has_leaf_parts =
      std::any_of(sample->parts.begin(), sample->parts.end(), [](const auto& kv) { return is_leaf_part(kv.first); });
  if (reference && reference->has_labels() && has_leaf_parts) {
    std::set<int> true_leaves;
    for (const auto* l : plant.leaves) true_leaves.insert(*l->label);
    try {
      out.plant.segmentation = score_segmentation(*reference, *sample, true_leaves);
    } catch (const std::exception& e) {
      out.plant.error = e.what();
    }
  }
  const bool has_leaf_methods =
      std::any_of(methods.begin(), methods.end(), [](const Method* m) { return m->level == Level::Leaf; });
  if (!has_leaf_methods) return out;
  if (!out.plant.segmentation) {
    add_not_found_rows(out.rows, &plant, {}, context,
                       !has_leaf_parts ? "the segmentation delivered no leaf parts"
                       : !out.plant.error.empty() ? "the segmentation could not be scored: " + out.plant.error
                                                  : "no labelled reference to match the predicted leaves against");
    return out;
  }
  std::set<int> measured;
  for (const auto& match : out.plant.segmentation->matches) {
    if (match.true_label == 0) continue;
    measured.insert(match.true_label);
    Sample leaf;
    const SampleSource* row = nullptr;
    for (const auto* l : plant.leaves)
      if (*l->label == match.true_label) row = l;
    if (row) {
      leaf = row->meta;
      leaf.key_points = {};  // the operator's key points belong to the true leaf's points, not the prediction's
    } else {
      leaf.id = fmt::format("{}_{}", pid, match.part);
      leaf.group = plant.source.meta.group;
      leaf.species = plant.source.meta.species;
    }
    leaf.level = Level::Leaf;
    leaf.frame = sample->frame;
    leaf.source_path = sample->source_path;
    leaf.cloud = sample->parts.at(match.part);
    if (auto st = sample->parts.find(kPartStem); st != sample->parts.end()) leaf.parts[kPartStem] = st->second;
    if (auto st = sample->parts.find(kPartStemAxis); st != sample->parts.end()) leaf.parts[kPartStemAxis] = st->second;
    for (std::size_t k = 0; k < methods.size(); ++k) {
      const Method* m = methods[k];
      if (m->level != Level::Leaf) continue;
      MethodCall call;
      call.settings = unit.measure_settings.at(k);
      call.seed = derive_seed(unit.seed, leaf.id, m->id);
      add_method_rows(out.rows, leaf, *m, run_one(*m, leaf, call));
    }
  }
  add_not_found_rows(out.rows, &plant, measured, context,
                     "no predicted leaf matches this true leaf (mutual majority, harness/organ_match.hpp)");
  return out;
}

const Pipeline& find_pipeline(const std::string& name) {
  for (const auto& p : builtin_pipelines())
    if (p.name == name) return p;
  if (name.ends_with(".yaml") || name.find('/') != std::string::npos) return load_pipeline_file(name);
  fail_usage(fmt::format("unknown pipeline '{}' (known: {}; or a pipeline file's path, NAME.yaml)", name,
                         known_names()));
}

void validate_pipeline(const Pipeline& p, const StageCatalogue& stages, const MethodCatalogue& methods) {
  if (p.steps.empty()) fail_usage(fmt::format("pipeline {}: no stages", p.name));
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    const auto& step = p.steps[i];
    const Stage* s = stages.find(step.stage);
    if (!s) fail_usage(fmt::format("pipeline {}: step {}: unknown stage '{}'", p.name, i + 1, step.stage));
    try {
      validate_settings(s->id, s->options, step.settings);
    } catch (const Error& e) {
      fail_usage(fmt::format("pipeline {}: step {}: {}", p.name, i + 1, e.what()));
    }
  }
  for (const auto& m : p.measures) {
    const Method* method = methods.find(m.method);
    if (!method) fail_usage(fmt::format("pipeline {}: unknown method '{}'", p.name, m.method));
    if (p.level == Level::Leaf && method->level != Level::Leaf)
      fail_usage(fmt::format("pipeline {}: a leaf pipeline cannot run the plant method {}", p.name, m.method));
    try {
      validate_settings(method->id, method->options, m.settings);
    } catch (const Error& e) {
      fail_usage(fmt::format("pipeline {}: {}", p.name, e.what()));
    }
  }
}

std::vector<PlantSource> plants_of(const Dataset& dataset, Level level) {
  std::vector<PlantSource> units;
  if (level == Level::Leaf) {
    for (const auto& s : dataset.samples)
      if (s.meta.level == Level::Leaf) units.push_back({s, {}});
    return units;
  }
  std::map<std::string, std::size_t> by_path;
  // A row is keyed by its file; a row of raw views only (no file) by its
  // views folder, and an in-memory sample by its id.
  const auto key = [](const SampleSource& s) {
    if (!s.path.empty()) return "file:" + s.path.lexically_normal().string();
    if (!s.views.empty()) return "views:" + s.views.lexically_normal().string();
    return "id:" + s.meta.id;
  };
  // Plant rows first claim their files.
  for (const auto& s : dataset.samples)
    if (s.meta.level == Level::Plant && !s.label) {
      if (by_path.count(key(s)))
        fail_input(fmt::format("pipeline: two plant rows read the same file {} ({} and {})", s.path.string(),
                               units[by_path[key(s)]].source.meta.id, s.meta.id));
      by_path[key(s)] = units.size();
      units.push_back({s, {}});
    }
  for (const auto& s : dataset.samples) {
    if (s.meta.level != Level::Leaf || !s.label || s.loader) continue;
    auto it = by_path.find(key(s));
    if (it == by_path.end()) {
      // A labelled file listed only by its leaf rows (real maize): the file is the plant.
      SampleSource plant = s;
      plant.label.reset();
      plant.meta.level = Level::Plant;
      plant.meta.id = s.path.stem().string();
      plant.meta.truth.clear();
      plant.meta.key_points = {};
      plant.true_mesh.clear();
      it = by_path.emplace(key(s), units.size()).first;
      units.push_back({std::move(plant), {}});
    }
    units[it->second].leaves.push_back(&s);
  }
  return units;
}

Settings with_overrides(const Settings& base, const std::map<std::string, Settings>& overrides,
                        const std::string& id) {
  Settings s = base;
  if (auto it = overrides.find(id); it != overrides.end())
    for (const auto& [k, v] : it->second) s[k] = v;
  return s;
}

PipelineRunContext pipeline_context(const Pipeline& p, const Dataset& dataset, const PipelineOptions& o) {
  const StageCatalogue& stage_registry = builtin_stages();
  const MethodCatalogue& method_registry = builtin_methods();
  validate_pipeline(p, stage_registry, method_registry);
  PipelineRunContext context;
  context.pipeline = &p;
  for (const auto& s : p.steps) context.stages.push_back(&stage_registry.get(s.stage));
  for (const auto& m : p.measures) context.methods.push_back(&method_registry.get(m.method));
  // Overrides must name a stage or a method of this pipeline, with valid keys.
  for (const auto& [id, settings] : o.settings) {
    bool used = false;
    for (std::size_t i = 0; i < context.stages.size(); ++i)
      if (context.stages[i]->id == id) {
        validate_settings(id, context.stages[i]->options, with_overrides(p.steps[i].settings, o.settings, id));
        used = true;
      }
    for (std::size_t i = 0; i < context.methods.size(); ++i)
      if (context.methods[i]->id == id) {
        validate_settings(id, context.methods[i]->options, with_overrides(p.measures[i].settings, o.settings, id));
        used = true;
      }
    if (!used) fail_usage(fmt::format("--set for {}, which is neither a stage nor a method of pipeline {}", id, p.name));
  }
  context.plants = plants_of(dataset, p.level);
  return context;
}

std::vector<PlantUnit> plan_plant_units(const PipelineRunContext& context, const PipelineOptions& o) {
  const Pipeline& p = *context.pipeline;
  std::vector<PlantUnit> units;
  for (std::size_t i = 0; i < context.plants.size(); ++i) {
    if (!o.shard.takes(i)) continue;
    PlantUnit unit;
    unit.plant = i;
    unit.plant_id = context.plants[i].source.meta.id;
    unit.pipeline = p.name;
    unit.seed = o.seed;
    for (const auto& step : p.steps) unit.step_settings.push_back(with_overrides(step.settings, o.settings, step.stage));
    for (const auto& m : p.measures) unit.measure_settings.push_back(with_overrides(m.settings, o.settings, m.method));
    units.push_back(std::move(unit));
  }
  return units;
}

PlantUnitOutput failed_plant_unit(const PlantUnit& unit, const PipelineRunContext& context,
                                  const std::string& message, Failure failure) {
  Sample meta;
  meta.id = unit.plant_id;
  const PlantSource* plant = nullptr;
  if (unit.plant < context.plants.size() && context.plants[unit.plant].source.meta.id == unit.plant_id) {
    plant = &context.plants[unit.plant];
    meta = plant->source.meta;
  }
  PlantUnitOutput out = stopped_plant(meta);
  out.plant.error = message;
  add_stopped_rows(out, meta, context, plant, failure);
  return out;
}

PipelineResult run_pipeline(const Pipeline& p, const Dataset& dataset, const PipelineOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const PipelineRunContext context = pipeline_context(p, dataset, o);
  const auto units = plan_plant_units(context, o);
  // Plants are loaded once each: a worker needs no memory between them.
  struct NoMemory {};
  std::size_t result_missing = 0;
  UnitHooks<PlantUnitOutput> hooks;
  if (o.journal)
    for (std::size_t k = 0; k < units.size(); ++k)
      if (const auto* done = o.journal->find(nlohmann::json(units[k]))) hooks.done[k] = done->get<PlantUnitOutput>();
  if (o.progress) o.progress->start(units.size(), hooks.done.size());
  hooks.finished = [&](std::size_t k, const PlantUnitOutput& out) {
    if (o.journal) o.journal->append(nlohmann::json(units[k]), nlohmann::json(out));
    if (o.progress) {
      double seconds = 0.0;
      for (const auto& s : out.stages) seconds += s.seconds;
      for (const auto& r : out.rows) seconds += r.seconds;
      o.progress->unit_done(!out.plant.ok, units[k].plant_id, seconds);
    }
  };
  auto ex = execute_units<NoMemory>(
      units, o.jobs, o.execution, [&](const PlantUnit& unit, NoMemory&) { return run_plant_unit(unit, context); },
      [&](const PlantUnit& unit, const std::string& message, Failure failure) {
        return failed_plant_unit(unit, context, message, failure);
      },
      std::move(hooks));
  if (o.progress) o.progress->finish();
  std::vector<PlantUnitOutput> outputs;
  for (std::size_t k = 0; k < units.size(); ++k) {
    if (ex.ended[k]) outputs.push_back(std::move(ex.outputs[k]));
    else ++result_missing;
  }

  PipelineResult result;
  result.pipeline = p.name;
  result.overrides = o.settings;
  result.run.dataset = dataset.name;
  result.run.seed = o.seed;
  result.run.shard = o.shard;
  result.run.samples = units.size();
  for (const auto* m : context.methods) result.run.methods.push_back(m->id);
  for (auto& out : outputs) {
    if (out.plant.segmentation) result.run.spurious_leaves[out.plant.group] += out.plant.segmentation->leaves_spurious;
    result.plants.push_back(std::move(out.plant));
    for (auto& s : out.stages) result.stages.push_back(std::move(s));
    for (auto& r : out.rows) result.run.rows.push_back(std::move(r));
  }
  result.run.units_missing = result_missing;
  result.run.wall_seconds = seconds_since(t0);
  return result;
}

}  // namespace tb
