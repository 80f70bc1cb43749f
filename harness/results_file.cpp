#include "harness/results_file.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/parse.hpp"
#include "harness/json_numbers.hpp"

namespace tb {
namespace {

std::string number_text(const std::optional<double>& v) { return v ? format_shortest(*v) : std::string(); }

std::optional<double> parse_cell(const std::filesystem::path& path, std::size_t line, const std::string& col,
                                 const std::string& text) {
  if (text.empty()) return std::nullopt;
  double v = 0.0;
  if (!parse_double(text, v))
    fail_input(fmt::format("merge: {}: line {}: column {} = '{}': not a number", path.string(), line, col, text));
  return v;
}

}  // namespace

std::string details_text(const std::map<std::string, double>& details) {
  if (details.empty()) return {};
  return json_numbers(details).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::map<std::string, double> parse_details(const std::string& text, const std::string& where) {
  if (text.empty()) return {};
  try {
    return numbers_from_json(nlohmann::json::parse(text));
  } catch (const nlohmann::json::exception& e) {
    fail_input(fmt::format("{}: details '{}': {}", where, text, e.what()));
  } catch (const Error& e) {
    fail_input(fmt::format("{}: details '{}': {}", where, text, e.what()));
  }
}

std::string results_csv(const RunResult& run) {
  std::string out = "sample_id,method,trait,truth,estimate,status,error,seconds,details\n";
  for (const auto& r : run.rows)
    out += fmt::format("{},{},{},{},{},{},{},{},{}\n", csv_field(r.sample_id), csv_field(r.method), trait_id(r.trait),
                       number_text(r.truth), number_text(r.estimate), row_status(r), csv_field(r.error),
                       format_shortest(r.seconds), csv_field(details_text(r.details)));
  return out;
}

namespace {

// `path` names the file (or "commit:path") in messages.
std::vector<ResultRow> results_of(const CsvTable& t, const std::filesystem::path& path) {
  const std::vector<std::string> expected{"sample_id", "method", "trait", "truth", "estimate", "status", "error", "seconds"};
  for (const auto& c : expected)
    if (t.column(c) < 0) fail_input(fmt::format("merge: {}: not a results.csv: no column '{}'", path.string(), c));
  const int details_column = t.column("details");
  std::vector<ResultRow> rows;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    const auto line = t.line_numbers[i];
    const auto get = [&](const char* c) { return r[static_cast<std::size_t>(t.column(c))]; };
    ResultRow row;
    row.sample_id = get("sample_id");
    row.method = get("method");
    const auto trait = find_trait(get("trait"));
    if (!trait) fail_input(fmt::format("merge: {}: line {}: unknown trait '{}'", path.string(), line, get("trait")));
    row.trait = *trait;
    row.truth = parse_cell(path, line, "truth", get("truth"));
    row.estimate = parse_cell(path, line, "estimate", get("estimate"));
    const auto status = get("status");
    const auto failure = find_failure(status);
    if (status != "ok" && !failure)
      fail_input(fmt::format("merge: {}: line {}: status '{}' is not one of ok, error, crashed, timeout, memory",
                             path.string(), line, status));
    row.ok = status == "ok";
    if (failure) row.failure = *failure;
    if (row.ok && !row.estimate)
      fail_input(fmt::format("merge: {}: line {}: status ok without an estimate", path.string(), line));
    row.error = get("error");
    // results.csv has no column for it: run_one's load failures say so first.
    row.load_failed = !row.ok && row.error.rfind("load failed: ", 0) == 0;
    row.seconds = parse_cell(path, line, "seconds", get("seconds")).value_or(0.0);
    if (details_column >= 0)
      row.details = parse_details(r[static_cast<std::size_t>(details_column)],
                                  fmt::format("merge: {}: line {}", path.string(), line));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

std::vector<ResultRow> read_results_csv(const std::filesystem::path& path) { return results_of(read_csv(path), path); }

std::vector<ResultRow> parse_results_csv(std::string_view text, const std::string& what) {
  return results_of(parse_csv(text, what), what);
}

}  // namespace tb
