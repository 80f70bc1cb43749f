#include "harness/unit_json.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "harness/json_numbers.hpp"

namespace tb {
namespace {

using json = nlohmann::json;

void put_optional(json& j, const char* key, const std::optional<double>& v) {
  if (v) j[key] = json_number(*v);
}

std::optional<double> optional_from(const json& j, const char* key) {
  if (!j.contains(key)) return std::nullopt;
  return number_from_json(j.at(key));
}

}  // namespace

void to_json(json& j, const ResultRow& r) {
  j = {{"sample_id", r.sample_id}, {"method", r.method},   {"trait", trait_id(r.trait)},
       {"ok", r.ok},               {"load_failed", r.load_failed}, {"error", r.error},
       {"seconds", json_number(r.seconds)}, {"group", r.group},  {"species", r.species},
       {"notes", r.notes},         {"details", json_numbers(r.details)}};
  put_optional(j, "truth", r.truth);
  put_optional(j, "estimate", r.estimate);
  if (!r.ok) j["failure"] = failure_name(r.failure);
}

void from_json(const json& j, ResultRow& r) {
  r.sample_id = j.at("sample_id").get<std::string>();
  r.method = j.at("method").get<std::string>();
  const auto id = j.at("trait").get<std::string>();
  const auto trait = find_trait(id);
  if (!trait) fail_input(fmt::format("unit json: unknown trait '{}'", id));
  r.trait = *trait;
  r.truth = optional_from(j, "truth");
  r.estimate = optional_from(j, "estimate");
  r.ok = j.at("ok").get<bool>();
  r.load_failed = j.at("load_failed").get<bool>();
  if (j.contains("failure")) {
    const auto name = j.at("failure").get<std::string>();
    const auto failure = find_failure(name);
    if (!failure) fail_input(fmt::format("unit json: unknown failure '{}'", name));
    r.failure = *failure;
  }
  r.error = j.at("error").get<std::string>();
  r.seconds = number_from_json(j.at("seconds"));
  r.group = j.at("group").get<std::string>();
  r.species = j.at("species").get<std::string>();
  r.notes = j.at("notes").get<std::string>();
  r.details = numbers_from_json(j.at("details"));
}

void to_json(json& j, const MethodUnit& u) {
  j = {{"sample", u.sample}, {"sample_id", u.sample_id}, {"method", u.method}, {"settings", u.settings},
       {"seed", u.seed}};
}

void from_json(const json& j, MethodUnit& u) {
  u.sample = j.at("sample").get<std::size_t>();
  u.sample_id = j.at("sample_id").get<std::string>();
  u.method = j.at("method").get<std::string>();
  u.settings = j.at("settings").get<Settings>();
  u.seed = j.at("seed").get<std::uint64_t>();
}

void to_json(json& j, const MethodUnitOutput& o) { j = {{"rows", o.rows}}; }
void from_json(const json& j, MethodUnitOutput& o) { o.rows = j.at("rows").get<std::vector<ResultRow>>(); }

void to_json(json& j, const StageReport& r) { j = {{"notes", r.notes}, {"values", json_numbers(r.values)}}; }

void from_json(const json& j, StageReport& r) {
  r.notes = j.at("notes").get<std::vector<std::string>>();
  r.values = numbers_from_json(j.at("values"));
}

void to_json(json& j, const StageRecord& r) {
  j = {{"plant_id", r.plant_id}, {"step", r.step},         {"stage", r.stage},
       {"ok", r.ok},             {"error", r.error},       {"seconds", json_number(r.seconds)},
       {"points_in", r.points_in}, {"points_out", r.points_out}, {"report", r.report}};
}

void from_json(const json& j, StageRecord& r) {
  r.plant_id = j.at("plant_id").get<std::string>();
  r.step = j.at("step").get<std::size_t>();
  r.stage = j.at("stage").get<std::string>();
  r.ok = j.at("ok").get<bool>();
  r.error = j.at("error").get<std::string>();
  r.seconds = number_from_json(j.at("seconds"));
  r.points_in = j.at("points_in").get<std::size_t>();
  r.points_out = j.at("points_out").get<std::size_t>();
  r.report = j.at("report").get<StageReport>();
}

void to_json(json& j, const OrganMatch& m) {
  j = {{"part", m.part},
       {"true_label", m.true_label},
       {"predicted_points", m.predicted_points},
       {"true_points", m.true_points},
       {"overlap", m.overlap},
       {"majority_label", m.majority_label},
       {"majority_points", m.majority_points}};
}

void from_json(const json& j, OrganMatch& m) {
  m.part = j.at("part").get<std::string>();
  m.true_label = j.at("true_label").get<int>();
  m.predicted_points = j.at("predicted_points").get<std::size_t>();
  m.true_points = j.at("true_points").get<std::size_t>();
  m.overlap = j.at("overlap").get<std::size_t>();
  m.majority_label = j.at("majority_label").get<int>();
  m.majority_points = j.at("majority_points").get<std::size_t>();
}

void to_json(json& j, const SegmentationScore& g) {
  j = {{"leaves_true", g.leaves_true},
       {"leaves_predicted", g.leaves_predicted},
       {"leaves_found", g.leaves_found},
       {"leaves_split", g.leaves_split},
       {"leaves_merged", g.leaves_merged},
       {"leaves_spurious", g.leaves_spurious},
       {"leaf_precision", json_number(g.leaf_precision)},
       {"leaf_recall", json_number(g.leaf_recall)},
       {"stem_precision", json_number(g.stem_precision)},
       {"stem_recall", json_number(g.stem_recall)},
       {"matches", g.matches},
       {"missed", g.missed}};
}

void from_json(const json& j, SegmentationScore& g) {
  g.leaves_true = j.at("leaves_true").get<std::size_t>();
  g.leaves_predicted = j.at("leaves_predicted").get<std::size_t>();
  g.leaves_found = j.at("leaves_found").get<std::size_t>();
  g.leaves_split = j.at("leaves_split").get<std::size_t>();
  g.leaves_merged = j.at("leaves_merged").get<std::size_t>();
  g.leaves_spurious = j.at("leaves_spurious").get<std::size_t>();
  g.leaf_precision = number_from_json(j.at("leaf_precision"));
  g.leaf_recall = number_from_json(j.at("leaf_recall"));
  g.stem_precision = number_from_json(j.at("stem_precision"));
  g.stem_recall = number_from_json(j.at("stem_recall"));
  g.matches = j.at("matches").get<std::vector<OrganMatch>>();
  g.missed = j.at("missed").get<std::vector<int>>();
}

void to_json(json& j, const PlantRecord& r) {
  j = {{"plant_id", r.plant_id}, {"group", r.group}, {"species", r.species},
       {"ok", r.ok},             {"error", r.error}, {"points", r.points}};
  if (r.segmentation) j["segmentation"] = *r.segmentation;
  if (r.listed_leaves > 0) j["listed_leaves"] = r.listed_leaves;
}

void from_json(const json& j, PlantRecord& r) {
  r.plant_id = j.at("plant_id").get<std::string>();
  r.group = j.at("group").get<std::string>();
  r.species = j.at("species").get<std::string>();
  r.ok = j.at("ok").get<bool>();
  r.error = j.at("error").get<std::string>();
  r.points = j.at("points").get<std::size_t>();
  r.segmentation.reset();
  if (j.contains("segmentation")) r.segmentation = j.at("segmentation").get<SegmentationScore>();
  r.listed_leaves = j.value("listed_leaves", std::size_t{0});
}

void to_json(json& j, const PlantUnit& u) {
  j = {{"plant", u.plant},
       {"plant_id", u.plant_id},
       {"pipeline", u.pipeline},
       {"seed", u.seed},
       {"step_settings", u.step_settings},
       {"measure_settings", u.measure_settings}};
}

void from_json(const json& j, PlantUnit& u) {
  u.plant = j.at("plant").get<std::size_t>();
  u.plant_id = j.at("plant_id").get<std::string>();
  u.pipeline = j.at("pipeline").get<std::string>();
  u.seed = j.at("seed").get<std::uint64_t>();
  u.step_settings = j.at("step_settings").get<std::vector<Settings>>();
  u.measure_settings = j.at("measure_settings").get<std::vector<Settings>>();
}

void to_json(json& j, const PlantUnitOutput& o) { j = {{"plant", o.plant}, {"stages", o.stages}, {"rows", o.rows}}; }

void from_json(const json& j, PlantUnitOutput& o) {
  o.plant = j.at("plant").get<PlantRecord>();
  o.stages = j.at("stages").get<std::vector<StageRecord>>();
  o.rows = j.at("rows").get<std::vector<ResultRow>>();
}

}  // namespace tb
