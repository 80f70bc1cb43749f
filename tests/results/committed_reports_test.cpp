// Every committed report under results/ names the clean commit it was made
// from (issue 17, point 5): a run.json with a commit and "dirty": false, or a
// report.md with a "commit:" line, never "+uncommitted". Regenerable bulk
// that is not committed (results/.gitignore: data/, sweeps' runs/) is
// skipped, so the test reads what a clean clone holds.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "support/paths.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Not committed (results/.gitignore): synthetic datasets and sweeps' runs.
bool regenerable(const fs::path& relative) {
  for (const auto& part : relative)
    if (part == "data" || part == "runs") return true;
  return false;
}

TEST(CommittedReports, EveryReportNamesACleanCommit) {
  const fs::path results = fs::path(tb::test::source_dir()) / "results";
  ASSERT_TRUE(fs::is_directory(results)) << results;
  const std::regex commit_line(R"(commit: ([0-9a-f]{7,40})(\+uncommitted)?)");
  std::vector<std::string> problems;
  std::size_t reports = 0;
  for (const auto& e : fs::recursive_directory_iterator(results)) {
    const fs::path rel = fs::relative(e.path(), results);
    if (!e.is_regular_file() || regenerable(rel)) continue;
    if (e.path().filename() == "run.json") {
      const auto j = nlohmann::json::parse(read_all(e.path()), nullptr, false);
      const auto* git = j.is_object() && j.contains("traitbench") ? &j["traitbench"] : nullptr;
      if (!git || !git->contains("commit") || (*git)["commit"].get<std::string>().empty())
        problems.push_back(rel.string() + ": no commit recorded");
      else if (git->value("dirty", true))
        problems.push_back(rel.string() + ": made from a tree with uncommitted changes (" +
                           (*git)["commit"].get<std::string>() + ", dirty)");
    }
    if (e.path().filename() == "report.md") {
      ++reports;
      const std::string md = read_all(e.path());
      std::smatch m;
      const bool has_line = std::regex_search(md, m, commit_line);
      if (has_line && m[2].matched)
        problems.push_back(rel.string() + ": names an uncommitted tree (" + m[0].str() + ")");
      if (!has_line && !fs::exists(e.path().parent_path() / "run.json"))
        problems.push_back(rel.string() + ": names no commit (no commit line, no run.json beside it)");
    }
  }
  EXPECT_GT(reports, 10u);
  std::string all;
  for (const auto& p : problems) all += "\n  " + p;
  EXPECT_TRUE(problems.empty()) << problems.size() << " committed report(s) do not name a clean commit (rerun them "
                                   "with scripts/reproduce_all.sh at a clean commit):"
                                << all;
}

}  // namespace
