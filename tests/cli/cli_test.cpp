// The traitbench binary's contracts (design.md): list, measure, run, audit,
// exercised as a user or a script would, including on bad input: every bad
// file gives a message naming the file and the problem, a defined exit code,
// and no crash or hang (each call runs under `timeout`).
#include <gtest/gtest.h>

#include <cstdio>
#include <fmt/format.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "support/cli.hpp"
#include "support/paths.hpp"
#include "support/shared_data.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

using Result = tb::test::CliResult;
using tb::test::run_cli;

fs::path scratch() { return tb::test::process_scratch().path(); }

std::string slurp(const fs::path& p) { return tb::test::read_file(p); }

fs::path write(const std::string& name, const std::string& content) {
  const auto p = scratch() / name;
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

// A flat 10 x 5 grid leaf of 40 mm by 20 mm, in mm, tilted 30 degrees about y.
std::string grid_leaf_mm(const std::string& sep = " ") {
  std::ostringstream s;
  s.precision(17);
  const double c = std::cos(M_PI / 6), z = std::sin(M_PI / 6);
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 20; ++j) s << i * c << sep << j << sep << i * z << "\n";
  return s.str();
}

nlohmann::json json_of(const Result& r) { return nlohmann::json::parse(r.out); }

template <class... Args>
std::string fmt_args(fmt::format_string<Args...> f, Args&&... args) {
  return fmt::format(f, std::forward<Args>(args)...);
}

}  // namespace

TEST(Cli, ListMethodsHasFourTabSeparatedFields) {
  const auto r = run_cli("list methods");
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    ++n;
    EXPECT_EQ(std::count(line.begin(), line.end(), '\t'), 3) << line;
  }
  EXPECT_GE(n, 2);
  EXPECT_NE(r.out.find("lw.pca_box\tleaf\tleaf_length,leaf_width\tmvs-ornamentals II-G-2"), std::string::npos) << r.out;
  EXPECT_EQ(run_cli("list gadgets").code, 2);
}

TEST(Cli, MeasureConvertsUnitsAndPrintsOneJsonObject) {
  const auto f = write("leaf_mm.xyz", grid_leaf_mm());
  const auto r = run_cli("measure --method lw.pca_box --unit mm " + f.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["method"], "lw.pca_box");
  EXPECT_EQ(j["status"], "ok");
  EXPECT_NEAR(j["traits"]["leaf_length"].get<double>(), 0.040, 1e-9);
  EXPECT_NEAR(j["traits"]["leaf_width"].get<double>(), 0.020, 1e-9);
  EXPECT_TRUE(j.contains("seconds"));
  const auto a = run_cli("measure --method angle.pca_normal --unit mm " + write("leaf.csv", grid_leaf_mm(",")).string());
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_NEAR(json_of(a)["traits"]["leaf_inclination"].get<double>(), 30.0, 1e-9);
}

TEST(Cli, MeasureOnDataTheMethodDeclinesIsAnErrorStatusNotAFailure) {
  const auto r = run_cli("measure --method lw.pca_box " + write("two.xyz", "0 0 0\n1 0 0\n").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["status"], "error");
  EXPECT_EQ(j["error"], "lw.pca_box: need at least 3 points, got 2");
  EXPECT_TRUE(j["traits"].empty());
}

TEST(Cli, MeasureDropsAndCountsNonFinitePoints) {
  const auto r = run_cli("measure --method lw.pca_box --unit mm " +
                    write("nan.xyz", grid_leaf_mm() + "nan 1 2\n1 inf 2\n").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["dropped_non_finite"], 2);
  EXPECT_NEAR(j["traits"]["leaf_length"].get<double>(), 0.040, 1e-9);
}

TEST(Cli, BadFilesNameTheFileAndTheProblem) {
  struct Case {
    std::string name, content, needle;
  };
  std::string random_bytes;
  for (int i = 0; i < 4096; ++i) random_bytes += static_cast<char>((i * 7919 + 13) % 256);
  const std::vector<Case> cases{
      {"empty.ply", "", "empty"},
      {"empty.xyz", "", "empty"},
      {"header_only.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header\n", "no points"},
      {"truncated.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\nproperty float y\nproperty float z\nend_header\n" + std::string(100, '\0'), "truncated"},
      {"random.ply", random_bytes, "random.ply"},
      {"random.pcd", random_bytes, "random.pcd"},
      {"random.obj", random_bytes, "random.obj"},
      {"allnan.xyz", "nan nan nan\ninf 0 0\n", "non-finite"},
      {"shape.stl", "solid x\n", "stl"},
  };
  for (const auto& c : cases) {
    const auto f = write(c.name, c.content);
    const auto r = run_cli("measure --method lw.pca_box " + f.string());
    EXPECT_EQ(r.code, 1) << c.name << ": " << r.out << r.err;
    EXPECT_NE(r.err.find(c.name), std::string::npos) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.name << ": stdout must stay clean for scripts: " << r.out;
  }
  const auto missing = run_cli("measure --method lw.pca_box /nonexistent/leaf.ply");
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("/nonexistent/leaf.ply"), std::string::npos) << missing.err;
}

TEST(Cli, UsageErrorsListWhatIsKnown) {
  const auto f = write("leaf_u.xyz", grid_leaf_mm());
  const auto unknown = run_cli("measure --method lw.nope " + f.string());
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("lw.pca_box"), std::string::npos) << unknown.err;
  const auto key = run_cli("measure --method lw.pca_box --set width=3 " + f.string());
  EXPECT_EQ(key.code, 2);
  EXPECT_NE(key.err.find("unknown option 'width'"), std::string::npos) << key.err;
  EXPECT_EQ(run_cli("measure --method lw.pca_box --unit inch " + f.string()).code, 2);
  const auto frob = run_cli("frobnicate");
  EXPECT_EQ(frob.code, 2);
  EXPECT_NE(frob.err.find("unknown command 'frobnicate'"), std::string::npos) << frob.err;
  EXPECT_NE(frob.err.find("commands: "), std::string::npos) << frob.err;
  const auto typo = run_cli("rnu");
  EXPECT_EQ(typo.code, 2);
  EXPECT_NE(typo.err.find("did you mean 'run'?"), std::string::npos) << typo.err;
}

TEST(Cli, RunWithoutArgumentsIsTheMainJobOnBuiltinData) {
  const auto cwd = scratch() / "main_job";
  fs::create_directories(cwd);
  const auto r = run_cli("run --bootstrap 200", cwd);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("builtin-analytic-leaves: 24 samples"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lw.pca_box"), std::string::npos);
  for (const char* f : {"results.csv", "summary.csv", "summary.json", "report.md"})
    EXPECT_TRUE(fs::exists(cwd / "traitbench-out" / f)) << f;
  // No method fails on the built-in data: the leaf-angle methods, which need
  // a stem axis the built-in leaves lack, are left out with the reason.
  EXPECT_NE(r.out.find("(0 failed)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("left out: angle.ransac_plane: needs the part 'stem_axis' or 'stem'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("left out: angle.skeleton"), std::string::npos) << r.out;
  const auto report = slurp(cwd / "traitbench-out" / "report.md");
  EXPECT_NE(report.find("Left out of this run: angle.ransac_plane"), std::string::npos);
  // Named, they run, and the terminal says why they failed, grouped.
  const auto named = run_cli("run --bootstrap 50 --methods 'angle.*' --out named", cwd);
  ASSERT_EQ(named.code, 0) << named.err;
  EXPECT_NE(named.out.find("failed: 48 of 72 rows, by method and reason:"), std::string::npos) << named.out;
  EXPECT_NE(named.out.find("  angle.ransac_plane (24 samples): angle.ransac_plane: the leaf sample has no"), std::string::npos)
      << named.out;
  const auto named_report = slurp(cwd / "named" / "report.md");
  EXPECT_LT(named_report.find("## Failures and what was not scored"), named_report.find("## leaf_inclination"));
}

TEST(Cli, RunOnADatasetWithABadSampleKeepsTheOthers) {
  const auto dir = scratch() / "ds";
  fs::create_directories(dir);
  std::ofstream(dir / "good.xyz") << grid_leaf_mm();
  std::ofstream(dir / "bad.ply") << "ply\nformat binary_little_endian 1.0\nelement vertex 99\nproperty float x\n"
                                    "property float y\nproperty float z\nend_header\n\x01\x02";
  std::ofstream(dir / "manifest.csv") << "sample_id,path,level,unit,leaf_length,leaf_width\n"
                                         "good,good.xyz,leaf,mm,0.04,0.02\nbad,bad.ply,leaf,m,0.1,0.05\n";
  const auto out = scratch() / "ds_out";
  // The check stops a run on the unreadable file; --no-check shows that a
  // run past it still keeps the good sample.
  const auto checked = run_cli("run --dataset " + dir.string() + " --methods 'lw.*' --out " + out.string());
  EXPECT_EQ(checked.code, 1);
  EXPECT_NE(checked.err.find("bad.ply"), std::string::npos) << checked.err;
  const auto r = run_cli("run --dataset " + dir.string() + " --methods 'lw.*' --out " + out.string() +
                         " --bootstrap 100 --no-check");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto results = slurp(out / "results.csv");
  EXPECT_NE(results.find("good,lw.pca_box,leaf_length,0.04,0.04"), std::string::npos) << results;
  EXPECT_NE(results.find("bad,lw.pca_box,leaf_length,0.1,,error,"), std::string::npos) << results;
  EXPECT_NE(results.find("bad.ply"), std::string::npos);
  const auto usage = run_cli("run --dataset " + dir.string() + " --methods 'tomato.*'");
  EXPECT_EQ(usage.code, 2);
  EXPECT_NE(usage.err.find("matches no method"), std::string::npos) << usage.err;
  const auto nodir = run_cli("run --dataset /nonexistent/ds");
  EXPECT_EQ(nodir.code, 1);
  EXPECT_NE(nodir.err.find("/nonexistent/ds"), std::string::npos) << nodir.err;
}

TEST(Cli, AuditJsonReportsDefinitionsAndTheMismatch) {
  const fs::path tables = tb::test::paper_tables_root();
  if (!fs::is_directory(tables)) GTEST_SKIP() << "paper tables not found at " << tables;
  const auto r = run_cli("audit --json " + tables.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  bool stem_height = false, maranta2 = false;
  for (const auto& row : j) {
    for (const char* f : {"paper", "table", "quantity", "published", "recomputed", "definition", "match"})
      ASSERT_TRUE(row.contains(f)) << f;
    const auto q = row["quantity"].get<std::string>();
    if (row["paper"] == "corn-tof" && q == "stem_height r2") {
      stem_height = true;
      EXPECT_TRUE(row["match"].get<bool>());
      EXPECT_NE(row["definition"].get<std::string>().find("squared Pearson"), std::string::npos);
    }
    if (row["paper"] == "mvs-ornamentals" && q == "maranta_arundinacea_2 max_inclination_error") {
      maranta2 = true;
      EXPECT_FALSE(row["match"].get<bool>()) << row.dump();
    }
  }
  EXPECT_TRUE(stem_height);
  EXPECT_TRUE(maranta2) << "no row for the largest inclination error of Maranta sample 2";
  EXPECT_EQ(run_cli("audit --strict " + tables.string()).code, 1);
  EXPECT_EQ(run_cli("audit /nonexistent/tables").code, 1);
}

// The real scans, read in place: single leaves in mm (soybean, sugar beet)
// and in m (maize), and labelled whole maize plants through a manifest.
class CliRealFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    real_ = tb::test::data_root() / "real";
    if (!fs::is_directory(real_)) GTEST_SKIP() << "real scans not found at " << real_ << " (set TRAITBENCH_DATA)";
  }
  fs::path real_;
};

TEST_F(CliRealFiles, SingleLeavesMeasureWithPlausibleSizesInEitherUnit) {
  struct Leaf {
    fs::path path;
    const char* unit;
  };
  std::vector<Leaf> leaves;
  for (const char* crop : {"soybean", "sugarbeet"})
    for (const auto& e : fs::directory_iterator(real_ / "soybean-sugarbeet-leaves" / crop)) leaves.push_back({e.path(), "mm"});
  for (const char* f : {"ELT_leaf_t1.ply", "ELT_leaf_t2.ply", "ELT_leaf_t3.ply"})
    leaves.push_back({real_ / "maize-liu2021" / f, "m"});
  ASSERT_EQ(leaves.size(), 11u);
  // Every leaf-level method that measures length, width or inclination.
  std::vector<std::string> methods;
  {
    std::istringstream lines(run_cli("list methods").out);
    std::string line;
    while (std::getline(lines, line)) {
      std::istringstream fields(line);
      std::string id, level, traits;
      std::getline(fields, id, '\t');
      std::getline(fields, level, '\t');
      std::getline(fields, traits, '\t');
      if (level == "leaf" && (traits.find("leaf_length") != std::string::npos ||
                              traits.find("leaf_inclination") != std::string::npos))
        methods.push_back(id);
    }
  }
  ASSERT_GE(methods.size(), 2u);
  for (const auto& leaf : leaves) {
    for (const auto& method : methods) {
      const auto r = run_cli(fmt_args("measure --method {} --unit {} '{}'", method, leaf.unit, leaf.path.string()));
      ASSERT_EQ(r.code, 0) << method << " " << leaf.path << r.err;
      const auto j = nlohmann::json::parse(r.out);
      ASSERT_EQ(j["status"], "ok") << method << " " << leaf.path << ": " << j.dump();
      const auto& t = j["traits"];
      // Soybean leaflets and sugar beet leaves are centimetres long, these
      // maize leaves decimetres: anything outside 1 cm - 1.5 m is a unit or
      // method bug.
      for (const char* trait : {"leaf_length", "leaf_width"})
        if (t.contains(trait)) {
          EXPECT_GT(t[trait].get<double>(), 0.01) << method << " " << trait << " " << leaf.path;
          EXPECT_LT(t[trait].get<double>(), 1.5) << method << " " << trait << " " << leaf.path;
        }
      if (t.contains("leaf_inclination")) {
        EXPECT_GE(t["leaf_inclination"].get<double>(), 0.0);
        EXPECT_LE(t["leaf_inclination"].get<double>(), 90.0);
      }
    }
  }
  // The declared unit scales the result and nothing else.
  const auto mm = nlohmann::json::parse(run_cli("measure --method lw.pca_box --unit mm '" + leaves[0].path.string() + "'").out);
  const auto m = nlohmann::json::parse(run_cli("measure --method lw.pca_box --unit m '" + leaves[0].path.string() + "'").out);
  EXPECT_NEAR(m["traits"]["leaf_length"].get<double>(), 1000 * mm["traits"]["leaf_length"].get<double>(), 1e-9);
}

TEST_F(CliRealFiles, LabelledMaizePlantsRunThroughAManifest) {
  // One row per organ of one polycam plant (label 1 = stem, k >= 2 = leaf
  // k - 1), each selecting its points by label, truth left unknown.
  const auto plant = real_ / "maize-polycam-leafarea" / "28.2.23_1_edited_no_rgb_labeled.txt";
  const auto dir = scratch() / "maize_ds";
  fs::create_directories(dir);
  std::string manifest = "sample_id,path,level,unit,label,species\n";
  for (int label = 2; label <= 5; ++label)
    manifest += fmt_args("leaf{},{},leaf,m,{},maize\n", label - 1, plant.string(), label);
  manifest += fmt_args("absent,{},leaf,m,99,maize\n", plant.string());
  std::ofstream(dir / "manifest.csv") << manifest;
  const auto out = scratch() / "maize_out";
  EXPECT_EQ(run_cli(fmt_args("run --dataset {} --methods 'lw.pca_box' --out {}", dir.string(), out.string())).code, 1)
      << "the check finds label 99";
  const auto r = run_cli(
      fmt_args("run --dataset {} --methods 'lw.pca_box' --out {} --bootstrap 50 --no-check", dir.string(), out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto results = slurp(out / "results.csv");
  for (int leaf = 1; leaf <= 4; ++leaf)
    EXPECT_NE(results.find(fmt_args("leaf{},lw.pca_box,leaf_length,,", leaf)), std::string::npos) << results;
  EXPECT_NE(results.find("no point has label 99"), std::string::npos) << results;
}

TEST(Cli, HostileInputIsRefusedWithoutCrashOrHang) {
  const auto leaf = write("hostile_leaf.xyz", grid_leaf_mm());
  // Absurd thread counts: refused as usage, never handed to TBB.
  EXPECT_EQ(run_cli("run --jobs 2147483647 --bootstrap 10").code, 2);
  EXPECT_EQ(run_cli("run --jobs -1 --bootstrap 10").code, 2);
  // Seeds are unsigned 64-bit: no silent wrap-around.
  EXPECT_EQ(run_cli("measure --method lw.pca_box --seed -1 " + leaf.string()).code, 2);
  EXPECT_EQ(run_cli("measure --method lw.pca_box --seed 18446744073709551616 " + leaf.string()).code, 2);
  EXPECT_EQ(run_cli("run --shard 0/99999999999 --bootstrap 10").code, 2);
  // Devices and pipes are not files: refused at once, not read forever.
  fs::remove(scratch() / "zero.xyz");
  fs::create_symlink("/dev/zero", scratch() / "zero.xyz");
  const auto zero = run_cli("measure --method lw.pca_box " + (scratch() / "zero.xyz").string());
  EXPECT_EQ(zero.code, 1);
  EXPECT_NE(zero.err.find("not a regular file"), std::string::npos) << zero.err;
  const auto fifo = scratch() / "pipe.ply";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto pipe = run_cli("measure --method lw.pca_box " + fifo.string());
  EXPECT_EQ(pipe.code, 1);
  EXPECT_NE(pipe.err.find("not a regular file"), std::string::npos) << pipe.err;
  // A directory named like a file, and a name with no extension.
  fs::create_directories(scratch() / "folder.ply");
  EXPECT_NE(run_cli("measure --method lw.pca_box " + (scratch() / "folder.ply").string()).err.find("is a directory"),
            std::string::npos);
  EXPECT_NE(run_cli("measure --method lw.pca_box " + scratch().string()).err.find("is a directory"), std::string::npos);
  // A zenith that is not a direction.
  EXPECT_EQ(run_cli("measure --method angle.pca_normal --up '0 0 0' " + leaf.string()).code, 2);
}

TEST(Cli, ZenithAndLabelColumnCanBeGiven) {
  // The grid leaf is tilted 30 degrees from horizontal about y with z up;
  // with x as the zenith it is 60 degrees from horizontal.
  const auto leaf = write("zenith_leaf.xyz", grid_leaf_mm());
  const auto z = json_of(run_cli("measure --method angle.pca_normal --unit mm " + leaf.string()));
  const auto x = json_of(run_cli("measure --method angle.pca_normal --unit mm --up '1 0 0' " + leaf.string()));
  EXPECT_NEAR(z["traits"]["leaf_inclination"].get<double>(), 30.0, 1e-9);
  EXPECT_NEAR(x["traits"]["leaf_inclination"].get<double>(), 60.0, 1e-9);
  // Huge but valid components are scaled before normalising.
  const auto big = json_of(run_cli("measure --method angle.pca_normal --unit mm --up '1e300 0 0' " + leaf.string()));
  EXPECT_NEAR(big["traits"]["leaf_inclination"].get<double>(), 60.0, 1e-9);
  // Labels in the sixth of six headerless columns: only --label-column finds them.
  std::string six;
  for (int i = 0; i < 30; ++i) six += fmt_args("{} {} {} 0.1 0.2 {}\n", i % 6, i / 6, 0.1 * (i % 3), i < 15 ? 7 : 8);
  const auto f = write("six.xyz", six);
  EXPECT_EQ(run_cli("measure --method lw.pca_box --label 7 " + f.string()).code, 1);
  const auto r = run_cli("measure --method lw.pca_box --label 7 --label-column 5 " + f.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json_of(r)["points"], 15);
}

TEST(Cli, SemicolonFilesWithDecimalCommasReadCorrectly) {
  // European spreadsheet exports: ';' separates, ',' is the decimal mark.
  std::string eu;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 20; j += 4) eu += fmt_args("{},5;{};0,0\n", i, j);
  const auto r = run_cli("measure --method lw.pca_box --unit mm " + write("eu.csv", eu).string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(json_of(r)["traits"]["leaf_length"].get<double>(), 0.040, 1e-9);
  EXPECT_NEAR(json_of(r)["traits"]["leaf_width"].get<double>(), 0.020, 1e-9);
}

TEST(Cli, NamesThatAreNotUtf8StillGiveCompleteOutputs) {
  // A Latin-1 group name, as spreadsheet exports write it.
  const auto dir = scratch() / "latin1";
  fs::create_directories(dir);
  std::ofstream(dir / "a.xyz") << grid_leaf_mm();
  std::ofstream(dir / "manifest.csv") << "sample_id,path,level,unit,group,leaf_length\n"
                                         "s1,a.xyz,leaf,mm,gr\xf6\xdf" "e,0.04\n";
  const auto out = scratch() / "latin1_out";
  const auto r = run_cli(fmt_args("run --dataset {} --methods lw.pca_box --out {} --bootstrap 20", dir.string(), out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::accept(slurp(out / "summary.json")));
  EXPECT_NE(slurp(out / "report.md").find("latin1"), std::string::npos);
  const auto odd = write("l\xe9" "af.xyz", grid_leaf_mm());
  const auto m = run_cli("measure --method lw.pca_box '" + odd.string() + "'");
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_NO_THROW((void)json_of(m));
}

TEST(Cli, ARunReplacesTheOutputsOfAnEarlierOne) {
  // Plots of traits the new run has not are removed, not left beside it.
  // Another run's folder is refused (tests/harness/isolation_test.cpp)
  // unless --force, which replaces it.
  const auto out = scratch() / "rerun_out";
  ASSERT_EQ(run_cli("run --methods 'lw.*,angle.*' --bootstrap 10 --out " + out.string()).code, 0);
  EXPECT_TRUE(fs::exists(out / "plots" / "leaf_inclination.png"));
  ASSERT_EQ(run_cli("run --methods 'lw.*' --bootstrap 10 --out " + out.string()).code, 2);
  EXPECT_TRUE(fs::exists(out / "plots" / "leaf_inclination.png"));
  ASSERT_EQ(run_cli("run --methods 'lw.*' --bootstrap 10 --force --out " + out.string()).code, 0);
  EXPECT_FALSE(fs::exists(out / "plots" / "leaf_inclination.png"));
  EXPECT_TRUE(fs::exists(out / "plots" / "leaf_length.png"));
}

TEST(Cli, PipelinesAreListedAndRunOnADataset) {
  const auto l = run_cli("list pipelines");
  ASSERT_EQ(l.code, 0) << l.err;
  EXPECT_NE(l.out.find("eggplant-lw\tleaf\tfilter.radius_outlier,smooth.mls\t"), std::string::npos) << l.out;
  EXPECT_NE(l.out.find("lettuce-kinect\tplant\t"), std::string::npos);
  const auto st = run_cli("list stages");
  ASSERT_EQ(st.code, 0);
  EXPECT_NE(st.out.find("seg.pot_cone\tlettuce-kinect 2.5"), std::string::npos);
  const auto unknown = run_cli("run --pipeline nope --dataset .");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("known: "), std::string::npos) << unknown.err;
  EXPECT_EQ(run_cli("run --pipeline eggplant-lw --methods 'lw.*' --dataset .").code, 2);
  const auto data = scratch() / "pipeline_eggplant";
  ASSERT_EQ(run_cli("synth --preset eggplant-kinect --count 3 --seed 2 --out " + data.string()).code, 0);
  const auto out = scratch() / "pipeline_eggplant_out";
  const auto bad = run_cli(fmt_args("run --pipeline eggplant-lw --dataset {} --out {} --set smooth.mls:radius=-1",
                                    data.string(), out.string()));
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("radius"), std::string::npos) << bad.err;
  const auto r = run_cli(fmt_args("run --pipeline eggplant-lw --dataset {} --out {} --bootstrap 20 --set "
                                  "smooth.mls:radius=0.008",
                                  data.string(), out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"results.csv", "summary.csv", "summary.json", "report.md", "segmentation.csv", "matches.csv",
                        "stages.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto report = slurp(out / "report.md");
  EXPECT_NE(report.find("## Pipeline eggplant-lw"), std::string::npos);
  EXPECT_NE(report.find("| 2 | smooth.mls | radius=0.008 |"), std::string::npos) << report;
  // 3 leaves x 2 stages, every one ok.
  const auto stages = slurp(out / "stages.csv");
  EXPECT_EQ(std::count(stages.begin(), stages.end(), '\n'), 7) << stages;
  std::size_t ok = 0;
  for (auto at = stages.find(",ok,"); at != std::string::npos; at = stages.find(",ok,", at + 1)) ++ok;
  EXPECT_EQ(ok, 6u) << stages;
  const auto results = slurp(out / "results.csv");
  EXPECT_NE(results.find("lw.geodesic_astar,leaf_length"), std::string::npos);
}

TEST(Cli, ADatasetWithoutTruthGetsAReportOfHowTheMethodsAgree) {
  const auto dir = scratch() / "no_truth";
  fs::create_directories(dir);
  std::ofstream(dir / "a.xyz") << grid_leaf_mm();
  std::ofstream(dir / "b.xyz") << grid_leaf_mm(",");
  std::ofstream(dir / "manifest.csv") << "sample_id,path,level,unit\na,a.xyz,leaf,mm\nb,b.xyz,leaf,mm\n";
  const auto out = scratch() / "no_truth_out";
  const auto r = run_cli("run --dataset " + dir.string() + " --methods 'lw.pca_box,lw.chord' --out " + out.string() +
                         " --bootstrap 20");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto report = slurp(out / "report.md");
  EXPECT_NE(report.find("## Agreement between methods (no truth in this dataset)"), std::string::npos) << report;
  // The grid leaf is 40 x 20 mm: the box and the chord between its automatic
  // key points agree on its length to well under a millimetre.
  EXPECT_NE(report.find("| `lw.chord` | `lw.pca_box` | 2 |"), std::string::npos) << report;
  EXPECT_NE(report.find("| a |"), std::string::npos) << report;
}
