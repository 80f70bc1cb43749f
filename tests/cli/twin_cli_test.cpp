// `traitbench twin` as a user runs it (issue 14, point 4): a twin that is the
// real data itself (the same crop, count and seed) must agree exactly
// (tau 1, every gap 0); another seed's twin still writes both sides' select
// files; missing arguments exit 2.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using tb::test::run_cli;

namespace {

TEST(TwinCli, ATwinOfTheSameSamplesAgreesExactly) {
  const fs::path root = tb::test::process_scratch().path() / "twin_same";
  fs::remove_all(root);
  const auto synth = run_cli(fmt::format("synth --preset eggplant-kinect --count 6 --seed 3 --out '{}'",
                                         (root / "real").string()));
  ASSERT_EQ(synth.code, 0) << synth.err;
  const std::string methods = "'lw.pca_box,lw.boundary_polygon,lw.geodesic_dijkstra'";
  const auto r = run_cli(fmt::format("twin --real '{}' --crop eggplant-kinect --count 6 --seed 3 --trait leaf_length "
                                     "--methods {} --bootstrap 200 --json --out '{}'",
                                     (root / "real").string(), methods, (root / "out").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 1u);
  const auto& t = j[0];
  EXPECT_EQ(t["trait"], "leaf_length");
  EXPECT_EQ(t["common_methods"], 3);
  EXPECT_DOUBLE_EQ(t["kendall_tau_b"].get<double>(), 1.0);
  EXPECT_TRUE(t["same_best"].get<bool>());
  EXPECT_EQ(t["pairs_contradict"], 0);
  EXPECT_EQ(t["pairs_differ"], 0);
  for (const auto& m : t["methods"]) {
    EXPECT_DOUBLE_EQ(m["mae_real_minus_synthetic"].get<double>(), 0.0) << m.dump();
    EXPECT_EQ(m["real"]["rank"], m["synthetic"]["rank"]) << m.dump();
  }
  for (const char* f : {"twin.md", "twin.json", "real/select.md", "real/results.csv", "synthetic/select.md",
                        "synthetic/data/manifest.csv"})
    EXPECT_TRUE(fs::exists(root / "out" / f)) << f;
}

TEST(TwinCli, AnotherSeedsTwinIsComparedAndTheReportSaysHow) {
  const fs::path root = tb::test::process_scratch().path() / "twin_other";
  fs::remove_all(root);
  ASSERT_EQ(run_cli(fmt::format("synth --preset eggplant-kinect --count 6 --seed 3 --out '{}'", (root / "real").string()))
                .code,
            0);
  const auto r = run_cli(fmt::format("twin --real '{}' --crop eggplant-kinect --count 8 --seed 4 --trait leaf_length "
                                     "--methods 'lw.pca_box,lw.boundary_polygon' --bootstrap 200 --out '{}'",
                                     (root / "real").string(), (root / "out").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("leaf_length: Kendall tau-b"), std::string::npos) << r.out;
  std::ifstream in(root / "out" / "twin.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("Real: 6 scored samples"), std::string::npos) << md;
  EXPECT_NE(md.find("Synthetic: 8 scored samples"), std::string::npos) << md;
  EXPECT_NE(md.find("| lw.pca_box |"), std::string::npos) << md;
}

TEST(TwinCli, MissingTheRealDataOrTheCropIsAUsageError) {
  EXPECT_EQ(run_cli("twin --crop eggplant-kinect --trait leaf_length").code, 2);
  EXPECT_EQ(run_cli("twin --real /nonexistent --trait leaf_length").code, 2);
  const auto r = run_cli("twin --real /nonexistent/dir --crop eggplant-kinect --trait leaf_length --out /tmp/tb_twin_x");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/dir"), std::string::npos) << r.err;
}

}  // namespace
