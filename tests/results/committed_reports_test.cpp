// Every committed report under results/ names the clean commit it was made
// from (issue 17, point 5): a run.json with a commit and "dirty": false, or a
// report.md with a "commit:" line, never "+uncommitted". Regenerable bulk
// that is not committed (results/.gitignore: data/, sweeps' runs/) is
// skipped, so the test reads what a clean clone holds.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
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
// "\n  COMMIT: N files (FIRST, ...)" for a test message.
std::string fmt_files(const std::string& commit, const std::vector<std::string>& files) {
  std::string s = "\n  " + commit + ": " + std::to_string(files.size()) + " file(s) (";
  for (std::size_t i = 0; i < files.size() && i < 3; ++i) s += (i ? ", " : "") + files[i];
  return s + (files.size() > 3 ? ", ...)" : ")");
}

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

// Issue 17, "done when": every committed report comes from one clean commit,
// the one results/README.md names (the full scripts/reproduce_all.sh run).
// The commits are read from each run.json, each report.md's commit line and
// each CSV whose first column is `commit` (the ablation tables).
TEST(CommittedReports, AllComeFromTheOneCommitTheReadmeNames) {
  const fs::path results = fs::path(tb::test::source_dir()) / "results";
  const std::regex commit_line(R"(commit: ([0-9a-f]{7,40}))");
  std::map<std::string, std::vector<std::string>> by_commit;  // 7-digit prefix -> files
  const auto add = [&](const std::string& commit, const fs::path& rel) {
    auto& files = by_commit[commit.substr(0, 7)];
    if (files.empty() || files.back() != rel.string()) files.push_back(rel.string());
  };
  for (const auto& e : fs::recursive_directory_iterator(results)) {
    const fs::path rel = fs::relative(e.path(), results);
    if (!e.is_regular_file() || regenerable(rel)) continue;
    const std::string name = e.path().filename().string();
    if (name == "run.json") {
      const auto j = nlohmann::json::parse(read_all(e.path()), nullptr, false);
      if (j.is_object() && j.contains("traitbench") && j["traitbench"].contains("commit"))
        add(j["traitbench"]["commit"].get<std::string>(), rel);
    } else if (name == "report.md") {
      std::smatch m;
      const std::string md = read_all(e.path());
      if (std::regex_search(md, m, commit_line)) add(m[1].str(), rel);
    } else if (e.path().extension() == ".csv") {
      std::ifstream in(e.path());
      std::string line;
      if (!std::getline(in, line) || line.rfind("commit,", 0) != 0) continue;
      while (std::getline(in, line))
        if (!line.empty()) add(line.substr(0, line.find(',')), rel);
    }
  }
  ASSERT_FALSE(by_commit.empty());
  std::string all;
  for (const auto& [commit, files] : by_commit)
    all += fmt_files(commit, files);
  EXPECT_EQ(by_commit.size(), 1u) << "the committed reports come from " << by_commit.size()
                                  << " commits (rerun all of them with scripts/reproduce_all.sh, no --only):" << all;
  const std::string readme = read_all(results / "README.md");
  std::smatch m;
  const std::regex named(R"(made by `scripts/reproduce_all\.sh` at commit `([0-9a-f]{7,40})`)");
  ASSERT_TRUE(std::regex_search(readme, m, named)) << "results/README.md names no commit for the whole of results/";
  EXPECT_TRUE(by_commit.contains(m[1].str().substr(0, 7)))
      << "results/README.md names " << m[1].str() << "; the reports come from:" << all;
}

}  // namespace
