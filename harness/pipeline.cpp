#include "harness/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/error.hpp"
#include "core/random.hpp"

namespace tb {
namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string known_names() {
  std::string s;
  for (const auto& p : builtin_pipelines()) s += (s.empty() ? "" : ", ") + p.name;
  return s;
}

// One plant of the dataset: its source and the leaf rows of the same file.
struct PlantUnit {
  SampleSource source;
  std::vector<const SampleSource*> leaves;
};

std::vector<PlantUnit> units_of(const Dataset& dataset, Level level) {
  std::vector<PlantUnit> units;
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

Settings merged(const Settings& base, const std::map<std::string, Settings>& overrides, const std::string& id) {
  Settings s = base;
  if (auto it = overrides.find(id); it != overrides.end())
    for (const auto& [k, v] : it->second) s[k] = v;
  return s;
}

void add_rows(std::vector<ResultRow>& rows, const Sample& meta, const Method& m, const MethodOutcome& outcome) {
  for (Trait t : m.traits) {
    ResultRow row;
    row.sample_id = meta.id;
    row.method = m.id;
    row.trait = t;
    if (auto it = meta.truth.find(t); it != meta.truth.end()) row.truth = it->second;
    row.ok = outcome.ok;
    row.error = outcome.error;
    row.seconds = outcome.seconds;
    row.group = meta.group;
    row.species = meta.species;
    for (const auto& n : outcome.measurement.notes) row.notes += (row.notes.empty() ? "" : "; ") + n;
    row.details = outcome.measurement.details;
    if (outcome.ok) {
      if (auto v = outcome.measurement.values.find(t); v != outcome.measurement.values.end()) {
        row.estimate = v->second;
      } else {
        row.ok = false;
        row.error = fmt::format("{}: declared {} but did not produce it", m.id, trait_id(t));
      }
    }
    rows.push_back(std::move(row));
  }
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

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : ""; }

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' || c == '\r' ? ' ' : c);
  return q + "\"";
}

struct PlantOutput {
  PlantRecord plant;
  std::vector<StageRecord> stages;
  std::vector<ResultRow> rows;
};

PlantOutput run_plant(const Pipeline& p, const PlantUnit& unit, const PipelineOptions& o,
                      const std::vector<const Stage*>& stages, const std::vector<const Method*>& methods) {
  PlantOutput out;
  out.plant.plant_id = unit.source.meta.id;
  out.plant.group = unit.source.meta.group;
  out.plant.species = unit.source.meta.species;
  const std::string& pid = out.plant.plant_id;

  std::optional<Sample> sample;
  try {
    sample = unit.source.load();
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
      call.settings = merged(step.settings, o.settings, stage.id);
      call.seed = derive_seed(o.seed, pid, fmt::format("{}:{}", i, stage.id));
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
    MethodOutcome outcome;
    if (out.plant.ok) {
      MethodCall call;
      call.settings = merged(p.measures[k].settings, o.settings, m->id);
      call.seed = derive_seed(o.seed, pid, m->id);
      outcome = run_one(*m, *sample, call);
    } else {
      outcome.error = fmt::format("{}: pipeline {} stopped: {}", m->id, p.name, out.plant.error);
    }
    add_rows(out.rows, unit.source.meta, *m, outcome);
  }
  if (!out.plant.ok) return out;
  out.plant.points = sample->cloud.size();
  if (p.level == Level::Leaf) return out;

  // Segmentation score and matched leaves.
  const bool has_leaf_parts =
      std::any_of(sample->parts.begin(), sample->parts.end(), [](const auto& kv) { return is_leaf_part(kv.first); });
  if (reference && reference->has_labels() && has_leaf_parts) {
    std::set<int> true_leaves;
    for (const auto* l : unit.leaves) true_leaves.insert(*l->label);
    try {
      out.plant.segmentation = score_segmentation(*reference, *sample, true_leaves);
    } catch (const std::exception& e) {
      out.plant.error = e.what();
    }
  }
  const bool has_leaf_methods =
      std::any_of(methods.begin(), methods.end(), [](const Method* m) { return m->level == Level::Leaf; });
  if (!has_leaf_methods || !out.plant.segmentation) return out;
  for (const auto& match : out.plant.segmentation->matches) {
    if (match.true_label == 0) continue;
    Sample leaf;
    const SampleSource* row = nullptr;
    for (const auto* l : unit.leaves)
      if (*l->label == match.true_label) row = l;
    if (row) {
      leaf = row->meta;
      leaf.key_points = {};  // the operator's key points belong to the true leaf's points, not the prediction's
    } else {
      leaf.id = fmt::format("{}_{}", pid, match.part);
      leaf.group = unit.source.meta.group;
      leaf.species = unit.source.meta.species;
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
      call.settings = merged(p.measures[k].settings, o.settings, m->id);
      call.seed = derive_seed(o.seed, leaf.id, m->id);
      add_rows(out.rows, leaf, *m, run_one(*m, leaf, call));
    }
  }
  return out;
}

}  // namespace

const Pipeline& find_pipeline(const std::string& name) {
  for (const auto& p : builtin_pipelines())
    if (p.name == name) return p;
  fail_usage(fmt::format("unknown pipeline '{}' (known: {})", name, known_names()));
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

PipelineResult run_pipeline(const Pipeline& p, const Dataset& dataset, const PipelineOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const StageCatalogue& stage_registry = builtin_stages();
  const MethodCatalogue& method_registry = builtin_methods();
  validate_pipeline(p, stage_registry, method_registry);
  std::vector<const Stage*> stages;
  for (const auto& s : p.steps) stages.push_back(&stage_registry.get(s.stage));
  std::vector<const Method*> methods;
  for (const auto& m : p.measures) methods.push_back(&method_registry.get(m.method));
  // Overrides must name a stage or a method of this pipeline, with valid keys.
  for (const auto& [id, settings] : o.settings) {
    bool used = false;
    for (std::size_t i = 0; i < stages.size(); ++i)
      if (stages[i]->id == id) {
        validate_settings(id, stages[i]->options, merged(p.steps[i].settings, o.settings, id));
        used = true;
      }
    for (std::size_t i = 0; i < methods.size(); ++i)
      if (methods[i]->id == id) {
        validate_settings(id, methods[i]->options, merged(p.measures[i].settings, o.settings, id));
        used = true;
      }
    if (!used) fail_usage(fmt::format("--set for {}, which is neither a stage nor a method of pipeline {}", id, p.name));
  }

  const auto all_units = units_of(dataset, p.level);
  std::vector<const PlantUnit*> units;
  for (std::size_t i = 0; i < all_units.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(o.shard.count)) == o.shard.index) units.push_back(&all_units[i]);
  std::vector<PlantOutput> outputs(units.size());
  const int cores = tbb::this_task_arena::max_concurrency();
  const int jobs = std::clamp(o.jobs > 0 ? o.jobs : cores, 1,
                              std::max(1, std::min<int>(4 * cores, static_cast<int>(units.size()))));
  tbb::task_arena arena(jobs);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, units.size(),
                      [&](std::size_t k) { outputs[k] = run_plant(p, *units[k], o, stages, methods); });
  });

  PipelineResult result;
  result.pipeline = p.name;
  result.overrides = o.settings;
  result.run.dataset = dataset.name;
  result.run.seed = o.seed;
  result.run.shard = o.shard;
  result.run.samples = units.size();
  for (const auto* m : methods) result.run.methods.push_back(m->id);
  for (auto& out : outputs) {
    result.plants.push_back(std::move(out.plant));
    for (auto& s : out.stages) result.stages.push_back(std::move(s));
    for (auto& r : out.rows) result.run.rows.push_back(std::move(r));
  }
  result.run.wall_seconds = seconds_since(t0);
  return result;
}

std::string segmentation_csv(const PipelineResult& r) {
  std::string s =
      "plant_id,group,status,error,points,leaves_true,leaves_predicted,leaves_found,leaves_split,leaves_merged,"
      "leaves_spurious,leaf_precision,leaf_recall,stem_precision,stem_recall\n";
  for (const auto& p : r.plants) {
    s += fmt::format("{},{},{},{},{}", csv_text(p.plant_id), csv_text(p.group), p.ok ? "ok" : "error",
                     csv_text(p.error), p.ok ? std::to_string(p.points) : "");
    if (p.segmentation) {
      const auto& g = *p.segmentation;
      s += fmt::format(",{},{},{},{},{},{},{},{},{},{}\n", g.leaves_true, g.leaves_predicted, g.leaves_found,
                       g.leaves_split, g.leaves_merged, g.leaves_spurious, num(g.leaf_precision), num(g.leaf_recall),
                       num(g.stem_precision), num(g.stem_recall));
    } else {
      s += ",,,,,,,,,,\n";
    }
  }
  return s;
}

std::string matches_csv(const PipelineResult& r) {
  std::string s = "plant_id,part,predicted_points,majority_label,majority_points,true_label,true_points,overlap\n";
  for (const auto& p : r.plants) {
    if (!p.segmentation) continue;
    for (const auto& m : p.segmentation->matches)
      s += fmt::format("{},{},{},{},{},{},{},{}\n", csv_text(p.plant_id), m.part, m.predicted_points,
                       m.majority_label, m.majority_points, m.true_label == 0 ? "" : std::to_string(m.true_label),
                       m.true_label == 0 ? "" : std::to_string(m.true_points), m.overlap);
    for (int l : p.segmentation->missed) s += fmt::format("{},,,,,{},,0\n", csv_text(p.plant_id), l);
  }
  return s;
}

std::string stages_csv(const PipelineResult& r) {
  std::string s = "plant_id,step,stage,status,error,seconds,points_in,points_out,values,notes\n";
  for (const auto& st : r.stages) {
    std::string values, notes;
    for (const auto& [k, v] : st.report.values) values += fmt::format("{}{}={:.6g}", values.empty() ? "" : ";", k, v);
    for (const auto& n : st.report.notes) notes += (notes.empty() ? "" : "; ") + n;
    s += fmt::format("{},{},{},{},{},{:.6f},{},{},{},{}\n", csv_text(st.plant_id), st.step + 1, st.stage,
                     st.ok ? "ok" : "error", csv_text(st.error), st.seconds, st.points_in, st.points_out,
                     csv_text(values), csv_text(notes));
  }
  return s;
}

std::string pipeline_report_md(const Pipeline& p, const PipelineResult& r) {
  std::string s = fmt::format("\n## Pipeline {}\n\n{} ({}).\n\n| step | stage | settings | applied to |\n| --- | --- | --- | --- |\n",
                              p.name, p.summary, p.citation.text());
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    std::string set;
    for (const auto& [k, v] : merged(p.steps[i].settings, r.overrides, p.steps[i].stage))
      set += fmt::format("{}{}={}", set.empty() ? "" : ", ", k, v);
    s += fmt::format("| {} | {} | {} | {} |\n", i + 1, p.steps[i].stage, set.empty() ? "defaults" : set,
                     p.steps[i].per_view ? "each raw view" : p.steps[i].per_leaf ? "each predicted leaf" : "the plant");
  }
  s += "\nMethods:";
  for (const auto& m : p.measures) {
    s += " `" + m.method + "`";
    std::string set;
    for (const auto& [k, v] : merged(m.settings, r.overrides, m.method))
      set += fmt::format("{}{}={}", set.empty() ? "" : ", ", k, v);
    if (!set.empty()) s += " (" + set + ")";
  }
  s += "\n";
  if (!p.choices.empty()) {
    s += "\nWhere the sequence is ours:\n\n";
    for (const auto& c : p.choices) s += "- " + c + "\n";
  }
  // Stage costs: median seconds and points in/out over plants.
  s += "\n### Stages (medians over plants)\n\n| step | stage | plants ok | failed | seconds | points in | points out |\n"
       "| --- | --- | --- | --- | --- | --- | --- |\n";
  const auto median = [](std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  };
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    std::vector<double> sec, in, outp;
    std::size_t ok = 0, failed = 0;
    for (const auto& st : r.stages)
      if (st.step == i) {
        if (st.ok) {
          ++ok;
          sec.push_back(st.seconds);
          in.push_back(static_cast<double>(st.points_in));
          outp.push_back(static_cast<double>(st.points_out));
        } else {
          ++failed;
        }
      }
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", i + 1, p.steps[i].stage, ok, failed,
                     num(median(sec)), num(median(in)), num(median(outp)));
  }
  // Named stage values (residuals, counts): medians.
  std::map<std::pair<std::size_t, std::string>, std::vector<double>> values;
  for (const auto& st : r.stages)
    for (const auto& [k, v] : st.report.values) values[{st.step, k}].push_back(v);
  if (!values.empty()) {
    s += "\n| step | value | median | min | max |\n| --- | --- | --- | --- | --- |\n";
    for (const auto& [key, v] : values)
      s += fmt::format("| {} {} | {} | {} | {} | {} |\n", key.first + 1, p.steps[key.first].stage, key.second,
                       num(median(v)), num(*std::min_element(v.begin(), v.end())),
                       num(*std::max_element(v.begin(), v.end())));
  }
  // Segmentation.
  std::size_t scored = 0, t = 0, pred = 0, found = 0, split = 0, mergedn = 0, spurious = 0;
  std::vector<double> lp, lr, sp, sr;
  for (const auto& pl : r.plants)
    if (pl.segmentation) {
      const auto& g = *pl.segmentation;
      ++scored;
      t += g.leaves_true;
      pred += g.leaves_predicted;
      found += g.leaves_found;
      split += g.leaves_split;
      mergedn += g.leaves_merged;
      spurious += g.leaves_spurious;
      for (auto [vec, x] : {std::pair{&lp, g.leaf_precision}, {&lr, g.leaf_recall}, {&sp, g.stem_precision},
                            {&sr, g.stem_recall}})
        if (std::isfinite(x)) vec->push_back(x);
    }
  std::size_t failed_plants = 0;
  for (const auto& pl : r.plants) failed_plants += !pl.ok;
  s += fmt::format("\n### Segmentation (harness/organ_match.hpp rules)\n\n{} plants, {} stopped by a stage error, "
                   "{} scored against labels.\n\n",
                   r.plants.size(), failed_plants, scored);
  if (scored > 0) {
    s += fmt::format("Leaves found {} of {} true ({} predicted: {} spurious, {} merging two or more true leaves; "
                     "{} true leaves split). Point precision / recall, medians over plants: leaf {} / {}, "
                     "stem {} / {}. Leaf traits below are scored on matched leaves only.\n",
                     found, t, pred, spurious, mergedn, split, num(median(lp)), num(median(lr)), num(median(sp)),
                     num(median(sr)));
  }
  for (const auto& pl : r.plants)
    if (!pl.ok) s += fmt::format("\n- {}: {}", pl.plant_id, pl.error);
  s += "\n\nPer plant: segmentation.csv, matches.csv, stages.csv.\n";
  return s;
}

}  // namespace tb
