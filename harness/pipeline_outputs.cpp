// The files and the report section of a pipeline run (harness/pipeline.hpp):
// segmentation.csv, matches.csv, stages.csv and report.md's pipeline
// section. Numbers as %.6g (format_significant), empty when undefined.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/csv.hpp"
#include "core/format.hpp"
#include "harness/metrics.hpp"
#include "harness/pipeline.hpp"

namespace tb {
namespace {

// This file's numbers: six significant digits, empty when undefined.
std::string table_number(double v) { return format_significant(v, 6, ""); }

}  // namespace

std::string segmentation_csv(const PipelineResult& r) {
  std::string s =
      "plant_id,group,status,error,points,leaves_true,leaves_predicted,leaves_found,leaves_split,leaves_merged,"
      "leaves_spurious,leaf_precision,leaf_recall,stem_precision,stem_recall\n";
  for (const auto& p : r.plants) {
    s += fmt::format("{},{},{},{},{}", csv_field(p.plant_id), csv_field(p.group), p.ok ? "ok" : "error",
                     csv_field(p.error), p.ok ? std::to_string(p.points) : "");
    if (p.segmentation) {
      const auto& g = *p.segmentation;
      s += fmt::format(",{},{},{},{},{},{},{},{},{},{}\n", g.leaves_true, g.leaves_predicted, g.leaves_found,
                       g.leaves_split, g.leaves_merged, g.leaves_spurious, table_number(g.leaf_precision), table_number(g.leaf_recall),
                       table_number(g.stem_precision), table_number(g.stem_recall));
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
      s += fmt::format("{},{},{},{},{},{},{},{}\n", csv_field(p.plant_id), m.part, m.predicted_points,
                       m.majority_label, m.majority_points, m.true_label == 0 ? "" : std::to_string(m.true_label),
                       m.true_label == 0 ? "" : std::to_string(m.true_points), m.overlap);
    for (int l : p.segmentation->missed) s += fmt::format("{},,,,,{},,0\n", csv_field(p.plant_id), l);
  }
  return s;
}

std::string stages_csv(const PipelineResult& r) {
  std::string s = "plant_id,step,stage,status,error,seconds,points_in,points_out,values,notes\n";
  for (const auto& st : r.stages) {
    std::string values, notes;
    for (const auto& [k, v] : st.report.values) values += fmt::format("{}{}={}", values.empty() ? "" : ";", k, table_number(v));
    for (const auto& n : st.report.notes) notes += (notes.empty() ? "" : "; ") + n;
    s += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", csv_field(st.plant_id), st.step + 1, st.stage,
                     st.ok ? "ok" : "error", csv_field(st.error), format_fixed(st.seconds, 6, ""), st.points_in,
                     st.points_out,
                     csv_field(values), csv_field(notes));
  }
  return s;
}

std::string pipeline_report_md(const Pipeline& p, const PipelineResult& r) {
  std::string s = fmt::format("\n## Pipeline {}\n\n{} ({}).\n\n| step | stage | settings | applied to |\n| --- | --- | --- | --- |\n",
                              p.name, p.summary, p.citation.text());
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    std::string set;
    for (const auto& [k, v] : with_overrides(p.steps[i].settings, r.overrides, p.steps[i].stage))
      set += fmt::format("{}{}={}", set.empty() ? "" : ", ", k, v);
    s += fmt::format("| {} | {} | {} | {} |\n", i + 1, p.steps[i].stage, set.empty() ? "defaults" : set,
                     p.steps[i].per_view ? "each raw view" : p.steps[i].per_leaf ? "each predicted leaf" : "the plant");
  }
  s += "\nMethods:";
  for (const auto& m : p.measures) {
    s += " `" + m.method + "`";
    std::string set;
    for (const auto& [k, v] : with_overrides(m.settings, r.overrides, m.method))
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
                     table_number(median(sec)), table_number(median(in)), table_number(median(outp)));
  }
  // Named stage values (residuals, counts): medians.
  std::map<std::pair<std::size_t, std::string>, std::vector<double>> values;
  for (const auto& st : r.stages)
    for (const auto& [k, v] : st.report.values) values[{st.step, k}].push_back(v);
  if (!values.empty()) {
    s += "\n| step | value | median | min | max |\n| --- | --- | --- | --- | --- |\n";
    for (const auto& [key, v] : values)
      s += fmt::format("| {} {} | {} | {} | {} | {} |\n", key.first + 1, p.steps[key.first].stage, key.second,
                       table_number(median(v)), table_number(*std::min_element(v.begin(), v.end())),
                       table_number(*std::max_element(v.begin(), v.end())));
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
                     found, t, pred, spurious, mergedn, split, table_number(median(lp)), table_number(median(lr)), table_number(median(sp)),
                     table_number(median(sr)));
  }
  for (const auto& pl : r.plants)
    if (!pl.ok) s += fmt::format("\n- {}: {}", pl.plant_id, pl.error);
  s += "\n\nPer plant: segmentation.csv, matches.csv, stages.csv.\n";
  return s;
}

}  // namespace tb
