// `traitbench check` as a user runs it (exit 0 clean or warnings only, 1
// errors, 2 nothing to check), `run` stopping on the same errors unless
// --no-check, and the real datasets and synthetic presets passing.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/cli.hpp"
#include "support/shared_data.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

using tb::test::run_cli;

// A flat 12 cm x 5 cm elliptic leaf in millimetres.
std::string leaf_mm() {
  std::ostringstream s;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 20; ++j) {
      const double u = (i / 40.0 - 0.5) * 120.0, v = (j / 20.0 - 0.5) * 50.0;
      if (u * u / 3600.0 + v * v / 625.0 <= 1.0) s << u << ' ' << v << " 0\n";
    }
  return s.str();
}

fs::path dataset(const tb::test::TempDir& dir, const std::string& name, const std::string& manifest) {
  const auto d = dir.folder(name);
  std::ofstream(d / "leaf.xyz") << leaf_mm();
  std::ofstream(d / "leaf2.xyz") << leaf_mm();
  std::ofstream(d / "manifest.csv") << manifest;
  return d;
}

TEST(CheckCli, ExitCodesCleanWarningsErrorsUnreadable) {
  tb::test::TempDir dir;
  const auto clean = dataset(dir, "clean", "sample_id,path,level,unit,leaf_length,leaf_width\na,leaf.xyz,leaf,mm,0.12,0.05\n");
  auto r = run_cli("check --dataset " + clean.string());
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("1 rows, 1 files read: 0 errors, 0 warnings"), std::string::npos) << r.out;

  const auto warned = dataset(dir, "warned", "sample_id,path,level,unit,leaf_lenght\na,leaf.xyz,leaf,mm,0.12\n");
  r = run_cli("check --dataset " + warned.string());
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("warning: " + (warned / "manifest.csv").string() + ":1: column leaf_lenght"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("did you mean leaf_length?"), std::string::npos) << r.out;

  // The case: unit mm on a file in metres... here metres declared
  // on millimetres, and a leaf area typed in cm².
  const auto wrong = dataset(dir, "wrong",
                             "sample_id,path,level,unit,leaf_area\na,leaf.xyz,leaf,m,\nb,leaf2.xyz,leaf,mm,47.1\n");
  r = run_cli("check --dataset " + wrong.string() + " --extents");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("error: " + (wrong / "manifest.csv").string() + ":2: column unit = 'm' (sample a, file "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(":3: column leaf_area = '47.1'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("fix: if it was typed in cm², write 0.00471"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sample_id\tline\tpoints\tbox_m\tdiagonal_m\na\t2\t"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nb\t3\t"), std::string::npos) << r.out;

  r = run_cli("check --dataset " + (dir.path() / "none").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find((dir.path() / "none").string()), std::string::npos) << r.err;
  EXPECT_EQ(run_cli("check").code, 2);
}

TEST(CheckCli, RunStopsOnTheSameErrorsUnlessNoCheck) {
  tb::test::TempDir dir;
  const auto ds = dataset(dir, "ds", "sample_id,path,level,unit,leaf_length\na,leaf.xyz,leaf,m,0.12\n");
  const auto out = dir.path() / "out";
  auto r = run_cli(fmt::format("run --dataset {} --methods lw.pca_box --out {} --bootstrap 10", ds.string(), out.string()));
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("1 errors found before the run"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(":2: column unit = 'm'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "results.csv"));
  r = run_cli(fmt::format("run --dataset {} --methods lw.pca_box --out {} --bootstrap 10 --no-check", ds.string(),
                          out.string()));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "results.csv"));
  // Warnings are printed and the run goes on.
  const auto warned = dataset(dir, "warned", "sample_id,path,level,unit,leaf_lenght\na,leaf.xyz,leaf,mm,0.12\n");
  r = run_cli(fmt::format("run --dataset {} --methods lw.pca_box --out {} --bootstrap 10", warned.string(),
                          (dir.path() / "out2").string()));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: "), std::string::npos) << r.err;
  // The pipeline form checks too.
  r = run_cli(fmt::format("run --pipeline eggplant-lw --dataset {} --out {}", ds.string(), (dir.path() / "out3").string()));
  EXPECT_EQ(r.code, 1) << r.err;
}

TEST(CheckCli, SyntheticPresetsPass) {
  tb::test::TempDir dir;
  for (const char* preset : {"eggplant-kinect", "dieffenbachia-mvs"}) {
    const auto ds = dir.path() / preset;
    ASSERT_EQ(run_cli(fmt::format("synth --preset {} --count 2 --seed 3 --out {}", preset, ds.string())).code, 0);
    const auto r = run_cli("check --dataset " + ds.string());
    EXPECT_EQ(r.code, 0) << preset << "\n" << r.out << r.err;
    EXPECT_NE(r.out.find(" 0 errors, 0 warnings"), std::string::npos) << preset << "\n" << r.out;
  }
}

TEST(CheckCli, TheRealMaizeDatasetPasses) {
  const auto data = tb::test::data_root();
  if (!fs::is_directory(data / "real" / "maize-polycam-leafarea")) GTEST_SKIP() << "no real maize scans under " << data;
  tb::test::TempDir dir;
  const auto script = fs::path(tb::test::source_dir()) / "scripts" / "maize_polycam_dataset.sh";
  ASSERT_EQ(std::system(fmt::format("'{}' '{}' '{}' >/dev/null", script.string(), data.string(),
                                    (dir.path() / "maize").string())
                            .c_str()),
            0);
  const auto r = run_cli("check --dataset " + (dir.path() / "maize").string());
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("24 rows, 4 files read: 0 errors, 0 warnings"), std::string::npos) << r.out;
}

}  // namespace
