#include "harness/summary_files.hpp"

#include "harness/run_provenance.hpp"

#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/csv.hpp"
#include "core/format.hpp"
#include "harness/outputs.hpp"

namespace tb {
namespace {

nlohmann::json json_num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace

std::string summary_csv(const std::vector<SummaryRow>& summary) {
  std::string out = "method,trait,unit,n,n_failed,n_no_truth,n_truth,n_matched,n_unmatched,n_spurious,median_seconds";
  for (const auto& m : metric_infos())
    if (m.name != "n") out += fmt::format(",{0},{0}_low,{0}_high", m.name);
  out += '\n';
  for (const auto& s : summary) {
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{}", csv_field(s.method), trait_id(s.trait),
                       si_unit(trait_info(s.trait).quantity), s.agreement.n, s.n_failed, s.n_no_truth, s.n_truth,
                       s.n_matched(), s.n_unmatched, s.n_spurious, format_shortest(s.median_seconds));
    for (const auto& m : metric_infos()) {
      if (m.name == "n") continue;
      const auto& v = s.agreement.at(m.name);
      out += fmt::format(",{},{},{}", format_shortest(v.value), format_shortest(v.ci95.low),
                         format_shortest(v.ci95.high));
    }
    out += '\n';
  }
  return out;
}

std::string summary_json(const RunResult& run, const std::vector<SummaryRow>& summary,
                         const std::vector<SummaryRow>& by_group, const std::vector<CalibrationRow>& fits,
                         const ReportContext& ctx) {
  const auto rows = [](const std::vector<SummaryRow>& in) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& s : in) {
      nlohmann::json o;
      o["method"] = s.method;
      o["trait"] = trait_id(s.trait);
      if (!s.group.empty()) o["group"] = s.group;
      o["unit"] = si_unit(trait_info(s.trait).quantity);
      o["n"] = s.agreement.n;
      o["n_failed"] = s.n_failed;
      if (!s.failed_by_status.empty()) o["failed_by_status"] = s.failed_by_status;
      o["n_no_truth"] = s.n_no_truth;
      o["n_truth"] = s.n_truth;
      o["n_matched"] = s.n_matched();
      o["n_unmatched"] = s.n_unmatched;
      o["n_spurious"] = s.n_spurious;
      o["median_seconds"] = json_num(s.median_seconds);
      nlohmann::json metrics = nlohmann::json::object();
      for (const auto& m : metric_infos()) {
        if (m.name == "n") continue;
        const auto& v = s.agreement.at(m.name);
        metrics[std::string(m.name)] = {{"value", json_num(v.value)},
                                        {"low", json_num(v.ci95.low)},
                                        {"high", json_num(v.ci95.high)}};
      }
      o["metrics"] = std::move(metrics);
      arr.push_back(std::move(o));
    }
    return arr;
  };
  nlohmann::json j;
  j["run"] = {{"dataset", run.dataset},
              {"samples", run.samples},
              {"methods", run.methods},
              {"seed", run.seed},
              {"shard", fmt::format("{}/{}", run.shard.index, run.shard.count)},
              {"bootstrap_resamples", ctx.bootstrap.resamples},
              {"bootstrap_seed", ctx.bootstrap.seed},
              {"command", ctx.command_line},
              {"truth_hash", run_truth_hash(run)}};
  j["summary"] = rows(summary);
  j["by_group"] = rows(by_group);
  nlohmann::json fit_rows = nlohmann::json::array();
  for (const auto& c : fits)
    fit_rows.push_back({{"method", c.method}, {"trait", trait_id(c.trait)}, {"model", c.fit.model},
                    {"a", json_num(c.fit.a)}, {"b", json_num(c.fit.b)}, {"c", json_num(c.fit.c)},
                    {"r2", json_num(c.fit.r2)}, {"rmse", json_num(c.fit.rmse)}, {"n", c.fit.n},
                    {"converged", c.fit.converged}, {"formula", c.fit.formula},
                    {"x", "estimate (SI)"}, {"y", "truth (SI)"}});
  j["calibration"] = std::move(fit_rows);
  // Names come from users' files (species, groups, paths) and need not be
  // UTF-8; replace invalid bytes rather than fail after the run.
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace tb
