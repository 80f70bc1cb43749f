// The harness path: manifest in, rows out; failures isolated per sample;
// outputs complete, atomic and deterministic.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <fmt/format.h>
#include <fstream>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "datasets/manifest.hpp"
#include "harness/merge.hpp"
#include "harness/outputs.hpp"
#include "harness/run.hpp"
#include "support/errors.hpp"
#include "support/temp_dir.hpp"
#include "synthetic/analytic_leaf.hpp"

namespace fs = std::filesystem;
using namespace tb;
using tb::test::message_of;

namespace {

fs::path fresh_dir(const std::string& name) { return tb::test::process_scratch().folder(name); }

void write_xyz(const fs::path& p, const PointCloud& c, double scale = 1.0) {
  std::ofstream out(p);
  out.precision(17);
  for (const auto& q : c.points) out << q.x() * scale << ' ' << q.y() * scale << ' ' << q.z() * scale << '\n';
}

std::string slurp(const fs::path& p) { return tb::test::read_file(p); }

// Four leaves (one written in mm), one sample whose file is missing, one with
// two points (the methods decline it), one with no truth.
fs::path make_dataset() {
  const auto dir = fresh_dir("dataset");
  std::vector<Sample> leaves;
  for (int i = 0; i < 4; ++i) {
    EllipseLeafSpec spec;
    spec.semi_length = 0.05 + 0.01 * i;
    spec.semi_width = 0.02 + 0.004 * i;
    spec.inclination_deg = 10.0 * i;
    spec.seed = i + 1;
    leaves.push_back(make_ellipse_leaf(spec, "leaf" + std::to_string(i)));
  }
  std::string manifest = "sample_id,path,level,unit,species,group,leaf_length,leaf_width,leaf_inclination\n";
  for (int i = 0; i < 4; ++i) {
    const bool mm = i == 3;
    write_xyz(dir / ("leaf" + std::to_string(i) + ".xyz"), leaves[i].cloud, mm ? 1000.0 : 1.0);
    manifest += fmt::format("leaf{0},leaf{0}.xyz,leaf,{1},test,g{2},{3},{4},{5}\n", i, mm ? "mm" : "m", i % 2,
                            leaves[i].truth.at(Trait::LeafLength), leaves[i].truth.at(Trait::LeafWidth),
                            leaves[i].truth.at(Trait::LeafInclination));
  }
  manifest += "missing,nothere.xyz,leaf,m,test,g0,0.1,0.05,10\n";
  std::ofstream(dir / "two.xyz") << "0 0 0\n0.1 0 0\n";
  manifest += "two,two.xyz,leaf,m,test,g0,0.1,0.05,10\n";
  write_xyz(dir / "notruth.xyz", leaves[0].cloud);
  manifest += "notruth,notruth.xyz,leaf,m,test,g1,,,\n";
  std::ofstream(dir / "manifest.csv") << manifest;
  return dir;
}

std::vector<const Method*> both() { return builtin_methods().match("lw.pca_box,angle.pca_normal"); }

}  // namespace

TEST(Run, FailuresBecomeRowsAndTheRestGoesOn) {
  const auto ds = read_dataset(make_dataset());
  ASSERT_EQ(ds.samples.size(), 7u);
  const auto res = run_methods(ds, both(), {});
  // 7 samples x (1 trait of angle.pca_normal + 2 of lw.pca_box).
  ASSERT_EQ(res.rows.size(), 21u);
  std::size_t ok = 0;
  for (const auto& r : res.rows) {
    if (r.sample_id == "missing") {
      EXPECT_FALSE(r.ok);
      EXPECT_NE(r.error.find("nothere.xyz"), std::string::npos) << r.error;
    } else if (r.sample_id == "two") {
      EXPECT_FALSE(r.ok);
      EXPECT_NE(r.error.find("need at least 3 points, got 2"), std::string::npos) << r.error;
    } else {
      EXPECT_TRUE(r.ok) << r.sample_id << ": " << r.error;
      ++ok;
    }
  }
  EXPECT_EQ(ok, 15u);
  // The leaf written in millimetres was converted: same result as in metres.
  for (const auto& r : res.rows)
    if (r.sample_id == "leaf3" && r.trait == Trait::LeafLength) {
      EXPECT_NEAR(*r.estimate, 0.16, 0.003);
    }
}

TEST(Run, SummaryCountsFailuresAndRowsWithoutTruth) {
  const auto res = run_methods(read_dataset(make_dataset()), both(), {});
  const auto summary = summarize(res, {200, 1, 0.95});
  ASSERT_EQ(summary.size(), 3u);
  for (const auto& s : summary) {
    EXPECT_EQ(s.agreement.n, 4u) << s.method;
    EXPECT_EQ(s.n_failed, 2u);
    EXPECT_EQ(s.n_no_truth, 1u);
    EXPECT_TRUE(std::isfinite(s.agreement.at("rmse").value));
  }
}

// A method whose result is its seed: proves each call gets its own seed,
// derived from the run seed, the sample and the method, not from the order
// in which threads pick samples.
Method seed_echo() {
  Method m;
  m.id = "lw.seed_echo";
  m.traits = {Trait::LeafLength};
  m.citation = {"test", "none"};
  m.deterministic = false;
  m.measure = [](const Sample&, const MethodCall& call) {
    Measurement out;
    out.values[Trait::LeafLength] = static_cast<double>(call.seed % 1000003);
    return out;
  };
  return m;
}

TEST(Run, ResultsDoNotDependOnJobsOrOrderOfScheduling) {
  const auto ds = read_dataset(make_dataset());
  const Method echo = seed_echo();
  auto methods = both();
  methods.push_back(&echo);
  RunOptions one, two, other;
  one.jobs = 1;
  two.jobs = 2;
  other.seed = 2;
  const auto a = run_methods(ds, methods, one), b = run_methods(ds, methods, two);
  const auto c = run_methods(ds, methods, other);
  std::set<double> seeds;
  for (std::size_t i = 0; i < a.rows.size(); ++i)
    if (a.rows[i].method == echo.id && a.rows[i].ok) {
      seeds.insert(*a.rows[i].estimate);
      EXPECT_NE(a.rows[i].estimate, c.rows[i].estimate) << "the run seed must change every call's seed";
    }
  EXPECT_EQ(seeds.size(), 6u) << "each sample gets its own seed";
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_EQ(a.rows[i].sample_id, b.rows[i].sample_id);
    EXPECT_EQ(a.rows[i].method, b.rows[i].method);
    EXPECT_EQ(a.rows[i].estimate, b.rows[i].estimate);
  }
}

TEST(Run, ShardsPartitionTheSamples) {
  const auto ds = read_dataset(make_dataset());
  std::size_t total = 0;
  for (int i = 0; i < 3; ++i) {
    RunOptions o;
    o.shard = {i, 3};
    total += run_methods(ds, both(), o).samples;
  }
  EXPECT_EQ(total, 7u);
  EXPECT_THROW((void)parse_shard("3/3"), Error);
  EXPECT_THROW((void)parse_shard("1-2"), Error);
  EXPECT_EQ(parse_shard("2/5").index, 2);
}

TEST(Run, BadSettingsAreRefusedBeforeAnyWork) {
  const auto ds = read_dataset(make_dataset());
  RunOptions o;
  o.settings["lw.pca_box"]["nope"] = "1";
  EXPECT_THROW((void)run_methods(ds, both(), o), Error);
  RunOptions other;
  other.settings["lw.chord"]["x"] = "1";
  EXPECT_THROW((void)run_methods(ds, both(), other), Error);
}

TEST(Run, OutputsFollowTheContractAndLeaveNoTemporaries) {
  const auto ds = read_dataset(make_dataset());
  const auto res = run_methods(ds, both(), {});
  const auto out = fresh_dir("out");
  ReportContext ctx;
  ctx.bootstrap.resamples = 200;
  write_run_outputs(out, res, ctx);
  for (const char* f : {"results.csv", "summary.csv", "summary.json", "report.md"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  const auto results = read_csv(out / "results.csv");
  EXPECT_EQ(results.header, (std::vector<std::string>{"sample_id", "method", "trait", "truth", "estimate", "status",
                                                      "error", "seconds", "details"}));
  EXPECT_EQ(results.rows.size(), 21u);
  const auto summary = read_csv(out / "summary.csv");
  for (const char* col : {"method", "trait", "n", "n_failed", "bias", "mae", "rmse", "mape", "laa", "r2",
                          "r2_identity", "pearson_r", "slope", "intercept", "ccc", "loa_low", "loa_high", "r2_low",
                          "r2_high"})
    EXPECT_GE(summary.column(col), 0) << col;
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  ASSERT_EQ(j["summary"].size(), 3u);
  EXPECT_EQ(j["summary"][0]["n_failed"], 2);
  EXPECT_TRUE(j["summary"][0]["metrics"].contains("ccc"));
  const auto md = slurp(out / "report.md");
  EXPECT_NE(md.find("## leaf_length (mm)"), std::string::npos);
  EXPECT_NE(md.find("6 of 21 result rows failed"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(out / "plots" / "leaf_length.png"));
}

TEST(Run, SameSeedGivesIdenticalSummaries) {
  const auto ds = read_dataset(make_dataset());
  const auto a = summarize(run_methods(ds, both(), {}), {500, 7, 0.95});
  const auto b = summarize(run_methods(ds, both(), {}), {500, 7, 0.95});
  // Every metric and interval, exactly (the timing column differs).
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (const auto& [name, v] : a[i].agreement.metrics) {
      const auto& w = b[i].agreement.at(name);
      EXPECT_EQ(std::isnan(v.value), std::isnan(w.value));
      if (!std::isnan(v.value)) {
        EXPECT_EQ(v.value, w.value) << name;
      }
      if (!std::isnan(v.ci95.low)) {
        EXPECT_EQ(v.ci95.low, w.ci95.low) << name;
      }
    }
}

TEST(Manifest, ErrorsNameTheFileLineAndValue) {
  const auto dir = fresh_dir("manifest");
  const auto expect_error = [&](const std::string& content, const std::string& needle) {
    std::ofstream(dir / "manifest.csv") << content;
    try {
      (void)read_dataset(dir);
      ADD_FAILURE() << "no error for: " << content;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("sample_id,path,level\na,a.xyz,leaf\n", "missing required column 'unit'");
  expect_error("sample_id,path,level,unit\na,a.xyz,organ,m\n", "line 2: column level = 'organ'");
  expect_error("sample_id,path,level,unit\na,a.xyz,leaf,inch\n", "column unit = 'inch'");
  expect_error("sample_id,path,level,unit\na,a.xyz,leaf,m\na,b.xyz,leaf,m\n", "line 3: column sample_id = 'a': duplicate");
  expect_error("sample_id,path,level,unit,leaf_area\na,a.xyz,leaf,m,big\n", "column leaf_area = 'big': not a number");
  expect_error("sample_id,path,level,unit,leaf_area\na,a.xyz,leaf,m,-1\n", "non-negative");
  expect_error("sample_id,path,level,unit,keypoint_tip\na,a.xyz,leaf,m,1 2\n", "expected three numbers");
  EXPECT_THROW((void)read_dataset(dir / "nope"), Error);
}

TEST(Manifest, WriteThenReadRoundTripsTruthKeyPointsAndLabels) {
  const auto dir = fresh_dir("roundtrip");
  EllipseLeafSpec spec;
  spec.bend_radius = 0.2;
  spec.inclination_deg = 20;
  const Sample s = make_ellipse_leaf(spec, "leaf,with comma");
  write_xyz(dir / "l.xyz", s.cloud);
  write_manifest(dir, {{&s, "l.xyz", LengthUnit::Metre, std::nullopt}});
  const auto ds = read_dataset(dir);
  ASSERT_EQ(ds.samples.size(), 1u);
  const auto& m = ds.samples[0].meta;
  EXPECT_EQ(m.id, "leaf,with comma");
  EXPECT_EQ(m.group, "bent");
  EXPECT_EQ(m.truth, s.truth);  // %.17g round-trips doubles exactly
  EXPECT_EQ(*m.key_points.tip, *s.key_points.tip);
  EXPECT_EQ(ds.samples[0].load().cloud.size(), s.cloud.size());
}

TEST(Merge, ShardsMergedGiveTheUnshardedSummary) {
  const auto dir = make_dataset();
  const auto ds = read_dataset(dir);
  const BootstrapOptions boot{300, 5, 0.95};
  ReportContext ctx;
  ctx.bootstrap = boot;
  std::vector<fs::path> shard_dirs;
  for (int i = 0; i < 3; ++i) {
    RunOptions o;
    o.shard = {i, 3};
    shard_dirs.push_back(fresh_dir("shard" + std::to_string(i)));
    write_run_outputs(shard_dirs.back(), run_methods(ds, both(), o), ctx);
  }
  const auto merged = merge_runs(shard_dirs, &ds);
  const auto full = run_methods(ds, both(), {});
  ASSERT_EQ(merged.rows.size(), full.rows.size());
  for (std::size_t i = 0; i < full.rows.size(); ++i) {
    EXPECT_EQ(merged.rows[i].sample_id, full.rows[i].sample_id);
    EXPECT_EQ(merged.rows[i].estimate, full.rows[i].estimate);  // shortest round-trip text: exact
    EXPECT_EQ(merged.rows[i].truth, full.rows[i].truth);
    EXPECT_EQ(merged.rows[i].error, full.rows[i].error);
    EXPECT_EQ(merged.rows[i].group, full.rows[i].group);
  }
  const auto a = summarize(merged, boot), b = summarize(full, boot);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].agreement.at("rmse").value, b[i].agreement.at("rmse").value);
    EXPECT_EQ(a[i].agreement.at("rmse").ci95.low, b[i].agreement.at("rmse").ci95.low);
    EXPECT_EQ(a[i].n_failed, b[i].n_failed);
  }
}

TEST(Merge, IncompleteForeignOrOverlappingShardsAndBadFilesAreRefused) {
  const auto ds = read_dataset(make_dataset());
  ReportContext ctx;
  ctx.bootstrap.resamples = 50;
  const auto shard = [&](int i, int n, std::uint64_t seed) {
    RunOptions o;
    o.shard = {i, n};
    o.seed = seed;
    const auto d = fresh_dir(fmt::format("merge_{}_{}_{}", i, n, seed));
    write_run_outputs(d, run_methods(ds, both(), o), ctx);
    return d;
  };
  const auto a = shard(0, 2, 1), b = shard(1, 2, 1), other_seed = shard(1, 2, 9);
  EXPECT_EQ(merge_runs({a, b}, &ds).rows.size(), 21u);
  EXPECT_EQ(merge_runs({a, b}).seed, 1u);
  EXPECT_NE(message_of([&] { (void)merge_runs({a}); }).find("shard 1/2 is missing"), std::string::npos);
  EXPECT_NE(message_of([&] { (void)merge_runs({a, a}); }).find("are both shard 0/2"), std::string::npos);
  EXPECT_NE(message_of([&] { (void)merge_runs({a, other_seed}); }).find("not shards of the same run"), std::string::npos);
  EXPECT_NE(message_of([&] { (void)merge_runs({fresh_dir("not_a_run")}); }).find("cannot open"), std::string::npos);

  const auto bad = fresh_dir("badresults");
  std::ofstream(bad / "results.csv") << "sample_id,method,trait,truth,estimate,status,error,seconds\n"
                                        "a,lw.pca_box,leaf_size,1,1,ok,,0\n";
  EXPECT_NE(message_of([&] { (void)read_results_csv(bad / "results.csv"); }).find("line 2: unknown trait 'leaf_size'"),
            std::string::npos);
  std::ofstream(bad / "results.csv") << "sample_id,method,trait,truth,estimate,status,error,seconds\n"
                                        "a,lw.pca_box,leaf_length,1,,ok,,0\n";
  EXPECT_NE(message_of([&] { (void)read_results_csv(bad / "results.csv"); }).find("status ok without an estimate"),
            std::string::npos);
}

TEST(Run, LinearCalibrationR2IsTheSquaredPearsonR) {
  // The R² of a least-squares line with intercept equals r², whichever way
  // round it is fitted: the calibration table and the metric must agree.
  const auto res = run_methods(read_dataset(make_dataset()), both(), {});
  const auto fits = calibrate(res);
  const auto summary = summarize(res, {0, 1, 0.95});
  std::size_t linear = 0;
  for (const auto& c : fits) {
    if (c.fit.model != "linear") continue;
    ++linear;
    for (const auto& s : summary)
      if (s.method == c.method && s.trait == c.trait) {
        EXPECT_NEAR(c.fit.r2, s.agreement.at("r2").value, 1e-12);
      }
  }
  EXPECT_EQ(linear, 3u);
}
