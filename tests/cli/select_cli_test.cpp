// `traitbench select` as a user runs it (issue 14, point 2): on a synthesised
// crop the two geodesic length methods (the same path) come out equivalent
// and in one group; OUT holds select.md with its definitions, the diagram
// and the usual run files; --until-decided adds seeded batches; usage errors
// and unreadable input exit 2; the real maize leaves are resampled by plant.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli.hpp"
#include "support/shared_data.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using tb::test::run_cli;

namespace {

const nlohmann::json* pair_of(const nlohmann::json& trait, const std::string& x, const std::string& y) {
  for (const auto& p : trait["pairs"])
    if ((p["a"] == x && p["b"] == y) || (p["a"] == y && p["b"] == x)) return &p;
  return nullptr;
}

const nlohmann::json* ranked(const nlohmann::json& trait, const std::string& method) {
  for (const auto& r : trait["ranking"])
    if (r["method"] == method) return &r;
  return nullptr;
}

TEST(SelectCli, OnACropTheGeodesicTwinsAreEquivalentAndTheRunFilesAreWritten) {
  const fs::path out = tb::test::process_scratch().path() / "select_crop";
  fs::remove_all(out);
  const auto r = run_cli(fmt::format("select --crop eggplant-kinect --count 6 --trait leaf_length --methods "
                                     "'lw.geodesic_*,lw.pca_box' --bootstrap 300 --json --out '{}'",
                                     out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 1u);
  const auto& t = j[0];
  EXPECT_EQ(t["trait"], "leaf_length");
  EXPECT_EQ(t["unit"], "m");
  EXPECT_DOUBLE_EQ(t["rope"].get<double>(), 1e-3);
  ASSERT_EQ(t["ranking"].size(), 4u);  // the two geodesics, the smoothed one, pca_box
  const auto* p = pair_of(t, "lw.geodesic_dijkstra", "lw.geodesic_astar");
  ASSERT_NE(p, nullptr) << t.dump(1);
  EXPECT_EQ((*p)["verdict"], "equivalent");
  EXPECT_EQ((*p)["delta"].get<double>(), 0.0);
  const auto* d = ranked(t, "lw.geodesic_dijkstra");
  const auto* s = ranked(t, "lw.geodesic_astar");
  ASSERT_TRUE(d && s);
  EXPECT_EQ((*d)["group"], (*s)["group"]);
  EXPECT_EQ((*d)["mae"], (*s)["mae"]);
  EXPECT_EQ((*d)["n"], 6);
  for (const char* f : {"select.md", "select.json", "plots/select_leaf_length.png", "results.csv", "run.json",
                        "report.md", "data/manifest.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto md = tb::test::read_file(out / "select.md");
  for (const char* needle : {"## Definitions", "**Loss**", "**Interval**", "Holm", "McNemar", "**ROPE**",
                             "graduation of a ruler", "**Groups**", "**Failures in the verdict**",
                             "![leaf_length](plots/select_leaf_length.png)", "6 scored samples in 6 clusters"})
    EXPECT_NE(md.find(needle), std::string::npos) << needle;
  // The same command again gives the same decision, bit for bit.
  const auto again = run_cli(fmt::format("select --crop eggplant-kinect --count 6 --trait leaf_length --methods "
                                         "'lw.geodesic_*,lw.pca_box' --bootstrap 300 --json --out '{}'",
                                         out.string()));
  ASSERT_EQ(again.code, 0) << again.err;
  auto a = nlohmann::json::parse(again.out), b = j;
  for (auto* x : {&a, &b})
    for (auto& r : (*x)[0]["ranking"]) r.erase("seconds_median");  // wall time differs between runs
  EXPECT_EQ(a, b);
}

TEST(SelectCli, APipelinesMethodsAreComparedWithTheRopeAsTyped) {
  const fs::path out = tb::test::process_scratch().path() / "select_pipeline";
  fs::remove_all(out);
  const auto r = run_cli(fmt::format("select --crop eggplant-kinect --count 4 --pipeline eggplant-lw --trait leaf_width "
                                     "--rope 2mm --bootstrap 200 --json --out '{}'",
                                     out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto t = nlohmann::json::parse(r.out)[0];
  EXPECT_EQ(t["trait"], "leaf_width");
  EXPECT_DOUBLE_EQ(t["rope"].get<double>(), 2e-3);
  ASSERT_GE(t["ranking"].size(), 2u);
  for (const auto& m : t["ranking"]) EXPECT_EQ(m["method"].get<std::string>().rfind("lw.", 0), 0u) << m.dump();
  EXPECT_TRUE(fs::exists(out / "results.csv"));
  EXPECT_NE(tb::test::read_file(out / "select.md").find("the measures of pipeline eggplant-lw"), std::string::npos);
}

TEST(SelectCli, UntilDecidedSynthesisesSeededBatchesUntilTheTopPairIsDecided) {
  // pca_box against cutting_plane: far apart, but three leaves cannot show it
  // (an exact Wilcoxon test on 3 samples never goes below p = 0.25).
  const fs::path out = tb::test::process_scratch().path() / "select_until";
  fs::remove_all(out);
  const auto r = run_cli(fmt::format("select --crop eggplant-kinect --count 3 --until-decided 12 --trait leaf_length "
                                     "--methods 'lw.pca_box,lw.cutting_plane' --bootstrap 300 --json --out '{}'",
                                     out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto t = nlohmann::json::parse(r.out)[0];
  EXPECT_TRUE(t["decided"].get<bool>()) << t.dump(1);
  const int n = t["ranking"][0]["n"].get<int>() + t["ranking"][0]["n_failed"].get<int>();
  EXPECT_GT(n, 3);
  EXPECT_LE(n, 12);
  EXPECT_TRUE(fs::exists(out / "data_02" / "manifest.csv"));
  EXPECT_NE(tb::test::read_file(out / "results.csv").find("b02_eggplant-kinect_0001"), std::string::npos);
  const auto md = tb::test::read_file(out / "select.md");
  EXPECT_NE(md.find("batch 2"), std::string::npos) << md;
  EXPECT_NE(md.find("every trait decided"), std::string::npos) << md;
}

TEST(SelectCli, UsageErrorsAndUnreadableInputExitTwoNamingTheProblem) {
  const fs::path out = tb::test::process_scratch().path() / "select_bad";
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases{
      {"--trait leaf_length", "either --dataset DIR or --crop NAME"},
      {"--dataset /nonexistent/ds --trait leaf_length", "/nonexistent/ds"},
      {"--crop eggplant-kinect --dataset /tmp --trait leaf_length", "excludes"},
      {"--crop no-such-crop --trait leaf_length", "no-such-crop"},
      {"--crop eggplant-kinect --trait leaf_lenght", "leaf_lenght"},
      {"--crop eggplant-kinect --trait leaf_length --rope 1cm2", "fits none of the selected traits"},
      {"--crop eggplant-kinect --trait leaf_length --rope 1", "the unit is missing"},
      {"--dataset /tmp --trait leaf_length --until-decided 10", "--until-decided needs --crop"},
      {"--crop eggplant-kinect --trait leaf_length --methods 'area.*'", "measures leaf_length"},
      {"--crop eggplant-kinect --trait leaf_length --cluster plants", "--cluster plants"},
  };
  for (const auto& c : cases) {
    const auto r = run_cli(fmt::format("select {} --out '{}'", c.args, out.string()));
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(out / "select.md"));
}

TEST(SelectCli, RealMaizeLeavesAreResampledByPlant) {
  const fs::path real = tb::test::data_root() / "real" / "maize-polycam-leafarea";
  if (!fs::is_directory(real)) GTEST_SKIP() << "real scans not found at " << real << " (set TRAITBENCH_DATA)";
  const fs::path ds = tb::test::process_scratch().path() / "select_maize_ds", out = ds.parent_path() / "select_maize";
  const std::string script = (tb::test::repository_root() / "scripts" / "maize_polycam_dataset.sh").string();
  ASSERT_EQ(std::system(fmt::format("'{}' '{}' '{}' >/dev/null", script, tb::test::data_root().string(), ds.string()).c_str()), 0);
  const auto r = run_cli(fmt::format("select --dataset '{}' --trait leaf_area --bootstrap 300 --json --out '{}'",
                                     ds.string(), out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto t = nlohmann::json::parse(r.out)[0];
  EXPECT_EQ(t["unit"], "m2");
  EXPECT_GE(t["ranking"].size(), 4u);
  for (const auto& m : t["ranking"]) EXPECT_EQ(m["n"].get<int>() + m["n_failed"].get<int>(), 24) << m.dump();
  // 24 leaves of 4 plants: no pair can pass a Wilcoxon test on 4 plant means.
  for (const auto& p : t["pairs"]) {
    EXPECT_GE(p["p"].get<double>(), 0.125) << p.dump();
    EXPECT_TRUE(p["verdict"] == "equivalent" || p["verdict"] == "undecided") << p.dump();
  }
  EXPECT_FALSE(t["decided"].get<bool>());
  EXPECT_NE(t["advice"].get<std::string>().find("more cluster"), std::string::npos);
  EXPECT_NE(tb::test::read_file(out / "select.md").find("24 scored samples in 4 clusters"), std::string::npos);
}

}  // namespace
