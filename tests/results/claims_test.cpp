// Findings that cannot drift from their files (issue 17, point 1): a number
// in a findings or README text under results/ may carry, right after it (a
// unit word between is allowed), a reference to the file and cell it comes
// from, as an HTML comment that Markdown does not show:
//
//   3.24 %<!-- ref: maranta-area/run/summary.csv | method=area.gpt_mesh,trait=leaf_area | mape -->
//   0.6<!-- ref: maize-sim-to-real/same-design/twin.json | /0/kendall_tau_b -->
//   7.45<!-- ref: maize-sim-to-real/calibrate.txt | re:real: .* median ([0-9.]+) \( -->
//   140 cm²<!-- ref: maize-polycam/summary.csv | method=area.gpt_mesh,trait=leaf_area | mae | x10000 -->
//
// CSV: the one row whose cells match every key=value, its column; JSON: a
// JSON pointer; `re:REGEX` (any file, a CSV's details cell too): the first
// capture group of the first match of the regular expression in the file. An optional last field `xF` multiplies the
// file's value (unit conversion). Paths are relative to results/. The test
// reads every reference and fails when a file, row or cell is missing, or
// when the number as printed differs from the file's value rounded to the
// printed digits.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "core/csv.hpp"
#include "support/paths.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

// The referenced value, or a message saying why there is none.
struct Lookup {
  double value = 0.0;
  std::string error;
};

Lookup lookup(const fs::path& results, const std::string& ref) {
  auto fields = split(ref, '|');
  double scale = 1.0;
  if (fields.size() >= 2 && fields.back().size() > 1 && fields.back()[0] == 'x') {
    try {
      scale = std::stod(fields.back().substr(1));
      fields.pop_back();
    } catch (const std::exception&) {
    }
  }
  if (fields.size() < 2) return {0.0, "expected 'FILE | selector'"};
  const fs::path file = results / fields[0];
  if (!fs::exists(file)) return {0.0, "no file " + fields[0]};
  const auto ext = file.extension().string();
  const bool regex = fields[1].rfind("re:", 0) == 0;  // any file, CSV and JSON included
  try {
    if (ext == ".csv" && !regex) {
      if (fields.size() != 3) return {0.0, "a CSV reference is 'FILE | key=value,... | column'"};
      const tb::CsvTable t = tb::read_csv(file);
      const int col = t.column(fields[2]);
      if (col < 0) return {0.0, "no column '" + fields[2] + "' in " + fields[0]};
      std::vector<std::pair<int, std::string>> keys;
      for (const auto& kv : split(fields[1], ',')) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos) return {0.0, "expected key=value, got '" + kv + "'"};
        const int k = t.column(kv.substr(0, eq));
        if (k < 0) return {0.0, "no column '" + kv.substr(0, eq) + "' in " + fields[0]};
        keys.emplace_back(k, kv.substr(eq + 1));
      }
      const std::vector<std::string>* hit = nullptr;
      for (const auto& row : t.rows) {
        bool all = true;
        for (const auto& [k, v] : keys) all = all && row[static_cast<std::size_t>(k)] == v;
        if (!all) continue;
        if (hit) return {0.0, "more than one row of " + fields[0] + " matches '" + fields[1] + "'"};
        hit = &row;
      }
      if (!hit) return {0.0, "no row of " + fields[0] + " matches '" + fields[1] + "'"};
      return {std::stod((*hit)[static_cast<std::size_t>(col)]) * scale, ""};
    }
    if (ext == ".json" && !regex) {
      const auto j = nlohmann::json::parse(read_all(file));
      const auto ptr = nlohmann::json::json_pointer(fields[1]);
      if (!j.contains(ptr)) return {0.0, "no " + fields[1] + " in " + fields[0]};
      if (!j.at(ptr).is_number()) return {0.0, fields[1] + " in " + fields[0] + " is not a number"};
      return {j.at(ptr).get<double>() * scale, ""};
    }
    if (!regex) return {0.0, "a text reference is 'FILE | re:REGEX' with one group"};
    const std::string text = read_all(file);
    std::smatch m;
    if (!std::regex_search(text, m, std::regex(fields[1].substr(3))) || m.size() < 2)
      return {0.0, "the expression matches nothing in " + fields[0]};
    return {std::stod(m[1].str()) * scale, ""};
  } catch (const std::exception& e) {
    return {0.0, std::string("cannot read: ") + e.what()};
  }
}

std::vector<fs::path> findings_texts(const fs::path& results) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(results)) {
    if (!e.is_regular_file() || e.path().extension() != ".md") continue;
    const auto name = e.path().filename().string();
    // Texts people write; reports are generated from the run and need no references.
    if (name != "report.md" && name != "select.md" && name != "twin.md") out.push_back(e.path());
  }
  return out;
}

TEST(Claims, EveryReferencedNumberMatchesItsFile) {
  const fs::path results = fs::path(tb::test::source_dir()) / "results";
  // A number (− or - sign, thousands separated by commas or not, decimals), up
  // to 16 characters of unit, the reference.
  const std::regex claim(
      R"(((?:−|-)?)((?:[0-9]{1,3}(?:,[0-9]{3})+|[0-9]+)(?:\.[0-9]+)?)([^<0-9\n]{0,16})<!-- ref: ([^>]*?) -->)");
  std::vector<std::string> problems;
  std::size_t checked = 0;
  for (const auto& path : findings_texts(results)) {
    const std::string text = read_all(path);
    const std::string rel = fs::relative(path, results).string();
    for (auto it = std::sregex_iterator(text.begin(), text.end(), claim); it != std::sregex_iterator(); ++it) {
      const auto& m = *it;
      ++checked;
      std::string shown = m[2].str();
      std::erase(shown, ',');
      const double printed = (m[1].length() ? -1.0 : 1.0) * std::stod(shown);
      const auto dot = shown.find('.');
      const int decimals = dot == std::string::npos ? 0 : static_cast<int>(shown.size() - dot - 1);
      const Lookup l = lookup(results, m[4].str());
      const std::string where = rel + ": \"" + m[0].str().substr(0, m[1].length() + m[2].length() + m[3].length()) + "\"";
      if (!l.error.empty()) {
        problems.push_back(where + ": " + l.error);
        continue;
      }
      const double half = 0.5 * std::pow(10.0, -decimals);
      if (!(std::abs(l.value - printed) <= half * (1 + 1e-9)))
        problems.push_back(where + ": the file says " + std::to_string(l.value));
    }
  }
  EXPECT_GT(checked, 0u) << "no referenced number under results/";
  std::string all;
  for (const auto& p : problems) all += "\n  " + p;
  EXPECT_TRUE(problems.empty()) << problems.size() << " of " << checked
                                << " referenced numbers disagree with their files:" << all;
}

}  // namespace
