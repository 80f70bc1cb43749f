// results.csv both ways (design.md, contract): one row per sample x method x
// trait,
//   sample_id,method,trait,truth,estimate,status,error,seconds,details
// values in SI, numbers as the shortest text that reads back as the same
// double (so a merge of shards reproduces the unsharded run exactly), empty
// when unknown. `details` is the method's typed diagnostics
// (Measurement::details) as one compact JSON object with its keys sorted,
// e.g. {"facets":3,"triangles":1234}, empty when there are none; values as
// harness/json_numbers.hpp writes them. `status` is ok, error, crashed,
// timeout or memory (harness/result_rows.hpp, Failure).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "harness/result_rows.hpp"

namespace tb {

[[nodiscard]] std::string results_csv(const RunResult& run);

// Rows of one run's results.csv; the `details` column is optional (files
// written before it existed). Throws tb::Error (Input) naming the file and
// line on a malformed row (unknown trait, bad number, bad status, bad
// details).
[[nodiscard]] std::vector<ResultRow> read_results_csv(const std::filesystem::path& path);
// The same from the file's text (a baseline read from git history); `what`
// names it in messages.
[[nodiscard]] std::vector<ResultRow> parse_results_csv(std::string_view text, const std::string& what);

// The details cell: "" for none, else the compact JSON object.
[[nodiscard]] std::string details_text(const std::map<std::string, double>& details);
// The inverse of details_text; throws tb::Error (Input) starting with `where`.
[[nodiscard]] std::map<std::string, double> parse_details(const std::string& text, const std::string& where);

}  // namespace tb
