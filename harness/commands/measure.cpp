// `traitbench measure`: one method on one file, one JSON object on stdout
// (design.md, contract): method, status, error, traits (SI), seconds, and
// ours: file, unit, points, dropped_non_finite, notes and details when the
// method gave any.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "datasets/manifest.hpp"
#include "harness/commands/commands.hpp"
#include "harness/executor.hpp"
#include "harness/json_numbers.hpp"

namespace tb {

int measure_command(const MeasureArgs& a) {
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
  Sample sample = read_sample(a.file, ro, std::filesystem::path(a.file).stem().string(), method.level, &report);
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

}  // namespace tb
