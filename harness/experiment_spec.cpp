// Reading and checking an experiment file (experiment.hpp describes the
// format): every key known, every value of its type, every id, trait, metric,
// unit and option value checked before anything runs, each error naming the
// file, the line and the key.
#include "harness/experiment.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fstream>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/units.hpp"
#include "core/yaml.hpp"
#include "harness/metrics.hpp"
#include "harness/pipeline.hpp"
#include "harness/run_provenance.hpp"
#include "harness/synth.hpp"
#include "methods/stage.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;
using yaml::Value;
using SettingsById = std::map<std::string, std::map<std::string, std::string>>;

void check_unit(const Value& v) {
  if (find_unit(v.as<std::string>())) return;
  std::string known;
  for (const auto& u : unit_table()) known += (known.empty() ? "" : ", ") + std::string(u.name);
  v.fail(fmt::format("unknown unit '{}' (known: {})", v.as<std::string>(), known));
}

void check_trait(const Value& v) {
  if (!find_trait(v.as<std::string>())) v.fail(fmt::format("unknown trait '{}'", v.as<std::string>()));
}

void check_method(const Value& v) {
  if (!builtin_methods().find(v.as<std::string>())) v.fail(fmt::format("unknown method '{}'", v.as<std::string>()));
}

// A mapping of texts whose values `check` accepts.
std::map<std::string, std::string> checked_map(const Value& parent, std::string_view key,
                                               void (*check)(const Value&)) {
  const auto v = parent.find(key);
  if (!v) return {};
  auto out = v->as<std::map<std::string, std::string>>();
  for (const auto& [k, value] : v->entries()) check(value);
  return out;
}

// The options an id of `settings` addresses: a method's, and with a
// pipeline a stage's too.
const std::vector<OptionSpec>& options_of(const ExperimentSpec& e, const std::string& id, const Value& at) {
  if (!e.pipeline.empty())
    if (const Stage* st = builtin_stages().find(id)) return st->options;
  const Method* m = builtin_methods().find(id);
  if (!m) at.fail(e.pipeline.empty() ? "unknown method id" : "unknown method or stage id");
  return m->options;
}

SettingsById read_settings(const ExperimentSpec& e, const Value& v) {
  auto out = v.as<SettingsById>();
  for (const auto& [id, kv] : v.entries()) {
    const auto& specs = options_of(e, id, kv);
    kv.checked([&] { validate_settings(id, specs, Settings(out[id].begin(), out[id].end())); });
  }
  return out;
}

PublishedSpec read_published(const Value& p) {
  p.expect_map("expected a mapping (or a list of them)");
  p.expect_keys({"file", "metric", "column", "trait", "group", "per_item", "method_prefix", "traits", "methods",
                 "unit", "unit_column", "n_from", "select_largest"});
  PublishedSpec ps;
  ps.file = p.get<std::string>("file", "");
  ps.metric = p.get<std::string>("metric", "r2");
  ps.method_prefix = p.get<std::string>("method_prefix", "");
  ps.column = p.get<std::string>("column", "published_" + ps.metric);
  ps.trait = p.get<std::string>("trait", "");
  ps.group = p.get<std::string>("group", "");
  ps.per_item = p.get<bool>("per_item", false);
  ps.traits = checked_map(p, "traits", check_trait);
  ps.methods = checked_map(p, "methods", check_method);
  ps.unit = p.get<std::string>("unit", "");
  ps.unit_column = p.get<std::string>("unit_column", "");
  ps.n_from = p.get<std::string>("n_from", "");
  ps.select_largest = p.get<std::string>("select_largest", "");
  if (const auto s = p.find("select_largest")) {
    check_trait(*s);
    if (ps.group.empty()) p.fail_at("select_largest", "needs published.group (the paper's n is per group)");
  }
  if (const auto u = p.find("unit")) check_unit(*u);
  if (ps.file.empty()) p.fail_at("file", "required");
  if (!find_metric(ps.metric)) p.fail_at("metric", "unknown metric '" + ps.metric + "'");
  if (const auto t = p.find("trait")) check_trait(*t);
  if (ps.per_item && ps.group.empty()) p.fail_at("per_item", "needs published.group");
  if (ps.per_item && ps.metric != "laa" && ps.metric != "mape")
    p.fail_at("per_item", "per-sample values exist for laa and mape only, not " + ps.metric);
  return ps;
}

RowsSpec read_rows(const Value& n) {
  n.expect_map("expected a list of mappings");
  n.expect_keys({"file", "title", "item", "trait", "traits", "methods", "truth", "estimate", "error", "columns", "unit",
                 "unit_column", "error_kind"});
  RowsSpec r;
  r.file = n.get<std::string>("file", "");
  if (r.file.empty()) n.fail_at("file", "required");
  r.title = n.get<std::string>("title", r.file);
  r.item = n.get<std::vector<std::string>>("item", {});
  r.trait = n.get<std::string>("trait", "");
  r.traits = checked_map(n, "traits", check_trait);
  r.methods = checked_map(n, "methods", check_method);
  r.truth = n.get<std::string>("truth", "truth");
  r.estimate = n.get<std::string>("estimate", "estimate");
  r.error = n.get<std::string>("error", "");
  if (const auto columns = n.find("columns")) {
    (void)columns->as<std::map<std::string, std::vector<std::string>>>();
    for (const auto& [method, cols] : columns->entries()) {
      const auto list = cols.as<std::vector<std::string>>();
      if (list.empty() || list.size() > 2) cols.fail("expected [estimate, error] or [estimate]");
      if (!builtin_methods().find(method)) cols.fail("unknown method");
      r.columns[method] = {list[0], list.size() > 1 ? list[1] : std::string()};
    }
  }
  r.unit = n.get<std::string>("unit", "");
  r.unit_column = n.get<std::string>("unit_column", "");
  const std::string kind = n.get<std::string>("error_kind", "relative");
  if (kind != "relative" && kind != "absolute") n.fail_at("error_kind", "'" + kind + "': expected relative or absolute");
  r.absolute = kind == "absolute";
  if (const auto u = n.find("unit")) check_unit(*u);
  if (r.unit.empty() && r.unit_column.empty()) n.fail_at("unit", "the table's unit (unit or unit_column) is required");
  if (const auto t = n.find("trait")) check_trait(*t);
  if (!r.columns.empty() && r.trait.empty()) n.fail_at("columns", "needs rows.trait (the table's one trait)");
  if (r.columns.empty() && r.methods.empty()) n.fail("needs methods (trait -> method) or columns");
  return r;
}

FitsSpec read_fits(const Value& f) {
  f.expect_keys({"file", "relation", "map"});
  FitsSpec fs_;
  fs_.file = f.get<std::string>("file", "");
  fs_.relation = f.get<std::string>("relation", "");
  if (fs_.file.empty()) f.fail_at("file", "required");
  fs_.map = f.get<std::map<std::string, std::string>>("map", {});
  if (fs_.map.empty()) f.fail_at("map", "required: the CSV's x names -> method/trait");
  for (const auto& [x, target] : f.at("map").entries()) {
    const std::string t = target.as<std::string>();
    const auto slash = t.find('/');
    if (slash == std::string::npos || !find_trait(t.substr(slash + 1)))
      target.fail("'" + t + "': expected method/trait with a known trait");
  }
  return fs_;
}

// The option an option sweep sets, checked at each of its values for every
// method (or the pipeline's stage or method) it addresses.
void check_option_sweep(const ExperimentSpec& e, const SweepSpec& s, const Value& n) {
  const auto check_values = [&](const std::string& owner, const std::vector<OptionSpec>& specs) {
    if (std::none_of(specs.begin(), specs.end(), [&](const OptionSpec& o) { return o.key == s.option; }))
      n.fail_at("option", e.pipeline.empty() ? fmt::format("method {} has no option '{}'", owner, s.option)
                                             : fmt::format("{} has no option '{}'", owner, s.option));
    for (double v : s.values) {
      Settings one;
      one[s.option] = fmt::format("{}", v);
      try {
        validate_settings(owner, specs, one);
      } catch (const Error& err) {
        // The exit status as before: a value of a pipeline's stage or method
        // is an input error (1), a method's own a usage error (2).
        if (!e.pipeline.empty()) n.at("values").fail(std::string_view(err.what()));
        n.at("values").fail(err);
      }
    }
  };
  if (!e.pipeline.empty()) {
    // A stage or a method of the pipeline, by exact id.
    const Pipeline& pl = find_pipeline(e.pipeline);
    const std::vector<OptionSpec>* specs = nullptr;
    for (const auto& st : pl.steps)
      if (st.stage == s.method) specs = &builtin_stages().get(st.stage).options;
    for (const auto& m : pl.measures)
      if (m.method == s.method) specs = &builtin_methods().get(m.method).options;
    if (!specs)
      n.fail_at("method", fmt::format("'{}' is neither a stage nor a method of pipeline {}", s.method, e.pipeline));
    check_values(s.method, *specs);
    return;
  }
  for (const Method* m : n.at("method").checked([&] { return builtin_methods().match(s.method); }))
    check_values(m->id, m->options);
}

// reference_truth: trait -> instrument model; lengths, areas, volumes and
// angles in `unit` (default SI, which for angles is deg), every number
// finite and >= 0 but the biases, and a source.
ReferenceProtocol read_reference_truth(const Value& v) {
  v.expect_map("expected a mapping: trait -> instrument model");
  ReferenceProtocol out;
  for (const auto& [id, m] : v.entries()) {
    const auto trait = find_trait(id);
    if (!trait) m.fail(fmt::format("unknown trait '{}'", id));
    m.expect_map("expected a mapping: instrument, unit, resolution, sd, relative_sd, bias, relative_bias, source");
    m.expect_keys({"instrument", "unit", "resolution", "sd", "relative_sd", "bias", "relative_bias", "source"});
    const Quantity q = trait_info(*trait).quantity;
    double per_unit = 1.0;  // SI per the file's unit
    if (const auto u = m.find("unit")) {
      check_unit(*u);
      const UnitInfo* info = find_unit(u->as<std::string>());
      if (info->length_power != length_power(q) || (q == Quantity::Angle && info->name != "deg"))
        u->fail(fmt::format("unit '{}' is not a unit of {} ({})", info->name, id, si_unit(q)));
      per_unit = info->si_per_unit;
    }
    InstrumentModel im;
    im.instrument = m.get<std::string>("instrument", "");
    im.source = m.get<std::string>("source", "");
    if (im.instrument.empty()) m.fail_at("instrument", "required: what measured the reference");
    if (im.source.empty()) m.fail_at("source", "required: where the model's numbers come from (the paper, a datasheet, ours)");
    const auto number = [&](const char* key, bool signed_ok) {
      const double x = m.get<double>(key, 0.0);
      if (!std::isfinite(x) || (!signed_ok && x < 0.0)) m.fail_at(key, fmt::format("{} (expected a finite number{})", x, signed_ok ? "" : " >= 0"));
      return x;
    };
    im.resolution = number("resolution", false) * per_unit;
    im.sd = number("sd", false) * per_unit;
    im.bias = number("bias", true) * per_unit;
    im.relative_sd = number("relative_sd", false);
    im.relative_bias = number("relative_bias", true);
    out[*trait] = std::move(im);
  }
  return out;
}

TargetSpec read_target(const ExperimentSpec& e, const Value& t) {
  t.expect_keys({"what", "sample", "min", "max", "source"});
  if (e.pipeline.empty()) t.fail("targets need a pipeline (they check its segmentation or registration)");
  TargetSpec s;
  s.what = t.get<std::string>("what", "");
  static const std::set<std::string> known = {"leaves_found",  "leaves_found_fraction", "leaf_precision", "leaf_recall",
                                              "stem_precision", "stem_recall",          "point_rms_m",
                                              "plant_point_rms_m"};
  if (!known.contains(s.what))
    t.fail_at("what", fmt::format("'{}' (known: {})", s.what, fmt::join(known, ", ")));
  s.sample = t.get<int>("sample", 0);
  if (s.sample < 0 || (e.count > 0 && s.sample > e.count))
    t.fail_at("sample", fmt::format("{} (expected 0 or a plant 1..{})", s.sample, e.count));
  if (s.what == "leaves_found" && s.sample == 0) t.fail_at("sample", "leaves_found needs a plant (1-based)");
  if (s.what == "leaves_found_fraction" && s.sample != 0) t.fail_at("sample", "the fraction is over all plants");
  if (t.has("min")) s.min = t.get<double>("min", 0.0);
  if (t.has("max")) s.max = t.get<double>("max", 0.0);
  if (!s.min && !s.max) t.fail("a target needs min or max");
  s.source = t.get<std::string>("source", "");
  if (s.source.empty()) t.fail_at("source", "required: the paper's figure the bound comes from");
  return s;
}

SweepSpec read_sweep(const ExperimentSpec& e, const Value& item) {
  item.expect_keys({"name", "parameter", "values", "sensor", "noise_mm", "density_per_mm2", "keep_fraction", "count",
                    "metric", "method", "option", "settings"});
  SweepSpec s;
  s.name = item.get<std::string>("name", "");
  if (s.name.empty()) item.fail_at("name", "required");
  const Value n = item.renamed("sweeps." + s.name);
  s.parameter = n.get<std::string>("parameter", "");
  s.values = n.get<std::vector<double>>("values", {});
  if (const auto sensor = n.find("sensor")) s.sensor = sensor->checked([&] { return parse_sensor(sensor->as<std::string>()); });
  s.noise_mm = n.get<double>("noise_mm", 0.0);
  s.density_per_mm2 = n.get<double>("density_per_mm2", 1.0);
  s.keep_fraction = n.get<double>("keep_fraction", 1.0);
  s.count = n.get<int>("count", 0);
  s.metric = n.get<std::string>("metric", "mape");
  s.method = n.get<std::string>("method", "");
  s.option = n.get<std::string>("option", "");
  if (const auto settings = n.find("settings")) s.settings = read_settings(e, *settings);
  if (s.parameter != "noise_mm" && s.parameter != "density_per_mm2" && s.parameter != "keep_fraction" &&
      s.parameter != "option" && s.parameter != "reference_scale")
    n.fail_at("parameter",
              "'" + s.parameter + "' (known: noise_mm, density_per_mm2, keep_fraction, option, reference_scale)");
  if (s.values.empty()) n.fail_at("values", "required, a list of numbers");
  if (!find_metric(s.metric)) n.fail_at("metric", "unknown metric '" + s.metric + "'");
  if (s.parameter == "option") {
    if (s.method.empty() || s.option.empty()) n.fail("an option sweep needs method and option");
    if (s.sensor || n.has("noise_mm") || n.has("density_per_mm2") || n.has("keep_fraction") || n.has("count"))
      n.fail("an option sweep runs on the main data: no sensor, noise_mm, density_per_mm2, keep_fraction or count");
    check_option_sweep(e, s, n);
  } else if (s.parameter == "reference_scale") {
    // The main run's estimates again, scored at each multiple of the error model.
    if (e.reference_truth.empty()) n.fail_at("parameter", "reference_scale needs the experiment's reference_truth");
    if (s.sensor || n.has("noise_mm") || n.has("density_per_mm2") || n.has("keep_fraction") || n.has("count") ||
        n.has("method") || n.has("option") || n.has("settings"))
      n.fail("a reference_scale sweep scores the main run's estimates: no sensor, noise_mm, density_per_mm2, "
             "keep_fraction, count, method, option or settings");
    for (double v : s.values)
      if (!(v >= 0.0) || !std::isfinite(v)) n.fail_at("values", fmt::format("{} (expected finite scales >= 0)", v));
  } else if (!s.method.empty() || !s.option.empty()) {
    n.fail("method and option belong to parameter: option");
  }
  return s;
}

}  // namespace

ExperimentSpec read_experiment(const fs::path& path) {
  const Value root(yaml::parse_file(path, "experiment"));
  root.expect_keys({"name", "description", "preset", "count", "seed", "sensor", "methods", "bootstrap", "published",
                    "fits", "sweeps", "plant_cloud", "settings", "pipeline", "write_views", "pose_rotation_error_deg",
                    "pose_translation_error", "rows", "targets", "reference_truth", "selection"});
  ExperimentSpec e;
  e.name = root.get<std::string>("name", "");
  e.preset = root.get<std::string>("preset", "");
  if (e.name.empty()) root.fail_at("name", "required");
  if (e.preset.empty()) root.fail_at("preset", "required");
  (void)root.at("preset").checked([&] { return &find_preset(e.preset); });
  e.description = root.get<std::string>("description", "");
  e.selection = root.get<std::string>("selection", "");
  e.count = root.get<int>("count", 0);
  if (e.count < 0) root.fail_at("count", "must be >= 0");
  e.seed = root.get<std::uint64_t>("seed", 1);
  if (const auto sensor = root.find("sensor"))
    e.sensor = sensor->checked([&] { return parse_sensor(sensor->as<std::string>()); });
  e.plant_cloud = root.get<std::string>("plant_cloud", "scene");
  if (e.plant_cloud != "scene" && e.plant_cloud != "organs")
    root.fail_at("plant_cloud", "'" + e.plant_cloud + "' (known: scene, organs)");
  e.methods = root.get<std::string>("methods", "*");
  if (const auto methods = root.find("methods")) (void)methods->checked([&] { return builtin_methods().match(e.methods); });
  e.pipeline = root.get<std::string>("pipeline", "");
  if (!e.pipeline.empty()) {
    if (root.has("methods")) root.fail_at("pipeline", "given with methods: a pipeline names its own methods");
    try {
      (void)find_pipeline(e.pipeline);
    } catch (const Error& err) {
      root.fail_at("pipeline", err.what());
    }
  }
  e.write_views = root.get<bool>("write_views", false);
  e.pose_rotation_error_deg = root.get<double>("pose_rotation_error_deg", 0.0);
  e.pose_translation_error = root.get<double>("pose_translation_error", 0.0);
  if (!(e.pose_rotation_error_deg >= 0 && e.pose_rotation_error_deg <= 10))
    root.fail_at("pose_rotation_error_deg", fmt::format("{} (expected 0-10)", e.pose_rotation_error_deg));
  if (!(e.pose_translation_error >= 0 && e.pose_translation_error <= 0.1))
    root.fail_at("pose_translation_error", fmt::format("{} (expected 0-0.1 m)", e.pose_translation_error));
  e.bootstrap = root.get<int>("bootstrap", 2000);
  if (const auto settings = root.find("settings")) e.settings = read_settings(e, *settings);
  if (const auto published = root.find("published"))
    for (const auto& p : published->one_or_list()) e.published.push_back(read_published(p));
  if (const auto rows = root.find("rows"))
    for (const auto& r : rows->items()) e.rows.push_back(read_rows(r));
  if (const auto fits = root.find("fits"))
    for (const auto& f : fits->one_or_list()) e.fits.push_back(read_fits(f));
  // Before the sweeps: a reference_scale sweep needs it.
  if (const auto reference = root.find("reference_truth")) e.reference_truth = read_reference_truth(*reference);
  if (const auto sweeps = root.find("sweeps"))
    for (const auto& s : sweeps->items()) e.sweeps.push_back(read_sweep(e, s));
  if (const auto targets = root.find("targets"))
    for (const auto& t : targets->items()) e.targets.push_back(read_target(e, t));
  // The file as it is, for the experiment's fingerprint (--resume); parse_file
  // has read it, so it opens.
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  e.file_hash = bytes_hash(bytes.str());
  return e;
}

}  // namespace tb
