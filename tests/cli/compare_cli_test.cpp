// `traitbench compare` and `traitbench history` as a user or CI script runs
// them (issue 13): exit 0 when nothing got worse beyond noise, 1 when
// something did, 2 on unreadable input; a rerun with other bootstrap
// resamples is unchanged; runs on other samples are reported as a changed
// truth, not as regressions; a method moved 3 % further from the truth on
// every sample is caught.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using tb::test::run_cli;

namespace {

// The main job (built-in leaves) run once per (seed, bootstrap), cached.
fs::path main_job(int seed, int bootstrap) {
  const fs::path out = tb::test::process_scratch().path() / fmt::format("compare_main_{}_{}", seed, bootstrap);
  if (!fs::exists(out / "results.csv")) {
    const auto r = run_cli(fmt::format("run --seed {} --bootstrap {} --out '{}'", seed, bootstrap, out.string()));
    EXPECT_EQ(r.code, 0) << r.err;
  }
  return out;
}

// A copy of `run` in which every ok estimate of `method` is moved `fraction`
// of its truth further from the truth.
fs::path degraded_copy(const fs::path& run, const std::string& method, double fraction, const std::string& name) {
  const fs::path out = tb::test::process_scratch().path() / name;
  fs::remove_all(out);
  fs::create_directories(out);
  for (const auto& e : fs::directory_iterator(run))
    if (e.is_regular_file()) fs::copy_file(e.path(), out / e.path().filename());
  std::istringstream in(tb::test::read_file(run / "results.csv"));
  std::ostringstream csv;
  csv.precision(17);
  std::string line;
  int moved = 0;
  while (std::getline(in, line)) {
    // sample_id,method,trait,truth,estimate,status,...: the built-in leaves'
    // first six fields hold no quotes; the rest of the line is kept as it is.
    std::vector<std::string> f;
    std::size_t start = 0;
    for (int k = 0; k < 6 && start <= line.size(); ++k) {
      const std::size_t end = std::min(line.find(',', start), line.size());
      f.push_back(line.substr(start, end - start));
      start = end + 1;
    }
    const std::string rest = start <= line.size() ? line.substr(start - 1) : "";
    if (f.size() == 6 && f[1] == method && f[5] == "ok" && !f[3].empty()) {
      const double truth = std::stod(f[3]), est = std::stod(f[4]);
      std::ostringstream v;
      v.precision(17);
      v << est + (est >= truth ? 1.0 : -1.0) * fraction * std::abs(truth);
      f[4] = v.str();
      line.clear();
      for (std::size_t i = 0; i < f.size(); ++i) line += (i ? "," : "") + f[i];
      line += rest;
      ++moved;
    }
    csv << line << "\n";
  }
  EXPECT_GT(moved, 20) << method;
  std::ofstream(out / "results.csv", std::ios::binary) << csv.str();
  return out;
}

}  // namespace

TEST(CompareCli, AnotherBootstrapIsUnchangedAndExitsZero) {
  const auto a = main_job(1, 2000), b = main_job(1, 300);
  const auto r = run_cli(fmt::format("compare '{}' '{}'", a.string(), b.string()));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.rfind("worse", 0), 0u) << r.out;
  EXPECT_EQ(r.out.find("\nworse"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("22 unchanged, 0 worse"), std::string::npos) << r.out;
}

TEST(CompareCli, OtherSamplesAreAChangedTruthNotARegression) {
  const auto a = main_job(1, 300), b = main_job(2, 300);
  auto r = run_cli(fmt::format("compare '{}' '{}'", a.string(), b.string()));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("truth_changed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("nothing is judged"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 worse"), std::string::npos) << r.out;
  // One line for the one changed dataset, not one per method and trait.
  std::size_t lines = 0;
  for (std::size_t p = r.out.find("truth_changed "); p != std::string::npos; p = r.out.find("\ntruth_changed ", p + 1)) ++lines;
  EXPECT_EQ(lines, 1u) << r.out;
  r = run_cli(fmt::format("compare --fail-on-truth-change '{}' '{}'", a.string(), b.string()));
  EXPECT_EQ(r.code, 1) << r.out << r.err;
}

TEST(CompareCli, AThreePercentDegradedMethodIsWorseAndExitsOne) {
  const auto a = main_job(1, 300);
  const auto b = degraded_copy(a, "lw.pca_box", 0.03, "compare_degraded");
  auto r = run_cli(fmt::format("compare '{}' '{}'", a.string(), b.string()));
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("worse         lw.pca_box leaf_length"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("worse         lw.pca_box leaf_width"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mm"), std::string::npos) << "display units: " << r.out;
  // The other way round it is an improvement, shown but not failing.
  r = run_cli(fmt::format("compare '{}' '{}'", b.string(), a.string()));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("better        lw.pca_box leaf_length"), std::string::npos) << r.out;
  // --json: one array, the contract's fields on every row.
  r = run_cli(fmt::format("compare --json '{}' '{}'", a.string(), b.string()));
  EXPECT_EQ(r.code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  ASSERT_FALSE(j.empty());
  bool found = false;
  for (const auto& row : j) {
    for (const char* k : {"method", "trait", "metric", "baseline", "current", "delta", "ci_low", "ci_high", "verdict"})
      EXPECT_TRUE(row.contains(k)) << k << " in " << row.dump();
    if (row["method"] == "lw.pca_box" && row["trait"] == "leaf_length" && row["verdict"] == "worse") found = true;
  }
  EXPECT_TRUE(found);
}

TEST(CompareCli, UnreadableInputExitsTwoNamingTheFolder) {
  const auto a = main_job(1, 300);
  const auto missing = tb::test::process_scratch().path() / "no_such_run";
  const auto r = run_cli(fmt::format("compare '{}' '{}'", a.string(), missing.string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(missing.string()), std::string::npos) << r.err;
}

TEST(HistoryCli, DrawsTheBaselineOverTheCommitsThatChangedIt) {
  const auto a = main_job(1, 300);
  const auto b = degraded_copy(a, "lw.pca_box", 0.03, "history_degraded");
  const fs::path repo = tb::test::process_scratch().path() / "history_repo";
  fs::remove_all(repo);
  const fs::path base = repo / "results" / "baselines" / "builtin";
  fs::create_directories(base);
  const auto git = [&](const std::string& args) {
    const std::string cmd = fmt::format(
        "cd '{}' && git -c user.name=t -c user.email=t@t -c commit.gpgsign=false {} > /dev/null 2>&1", repo.string(), args);
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  };
  git("init -q");
  for (const auto& [run, message] : {std::pair{a, "first baseline"}, std::pair{b, "pca_box moved 3 %"}}) {
    for (const char* f : {"results.csv", "run.json", "summary.csv"}) fs::copy_file(run / f, base / f, fs::copy_options::overwrite_existing);
    git("add -A");
    git(fmt::format("commit -q -m '{}'", message));
  }
  fs::create_directories(repo / "unrelated");
  std::ofstream(repo / "unrelated" / "file.txt") << "not a baseline\n";
  git("add -A");
  git("commit -q -m 'unrelated'");

  const fs::path out = tb::test::process_scratch().path() / "history_out";
  const auto r = run_cli(fmt::format("history --repository '{}' --trait leaf_length --out '{}'", repo.string(), out.string()));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::string csv = tb::test::read_file(out / "history.csv");
  // Two commits changed the baseline (the third did not): a first point and
  // a judged one per method; lw.pca_box's second is worse, lw.chord's unchanged.
  EXPECT_NE(csv.find("first baseline"), std::string::npos) << csv;
  EXPECT_NE(csv.find("pca_box moved 3 %"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("unrelated"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("leaf_width"), std::string::npos) << "--trait: " << csv;
  std::istringstream lines(csv);
  std::string line, pca_second, chord_second;
  while (std::getline(lines, line)) {
    if (line.find("pca_box moved") == std::string::npos) continue;
    if (line.find(",lw.pca_box,") != std::string::npos) pca_second = line;
    if (line.find(",lw.chord,") != std::string::npos) chord_second = line;
  }
  EXPECT_EQ(pca_second.substr(pca_second.rfind(',') + 1), "worse") << pca_second;
  EXPECT_EQ(chord_second.substr(chord_second.rfind(',') + 1), "unchanged") << chord_second;
  EXPECT_TRUE(fs::exists(out / "history.md"));
  EXPECT_TRUE(fs::exists(out / "plots" / "history_builtin_leaf_length.png"));
  // Not a git checkout: exit 2, naming it.
  const auto bad = run_cli(fmt::format("history --repository '{}' --out '{}'", out.string(), (out / "x").string()));
  EXPECT_EQ(bad.code, 2) << bad.out << bad.err;
  EXPECT_NE(bad.err.find(out.string()), std::string::npos) << bad.err;
}
