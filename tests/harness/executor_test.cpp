// The one executor (harness/executor.hpp) and its work units: outputs in
// unit order whatever --jobs, one worker per batch (a sample loaded once for
// all its methods), a unit that throws costing only its own rows, and every
// unit and output kind surviving a JSON round trip bit for bit
// (harness/unit_json.hpp), as a worker process and a journal will need.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/error.hpp"
#include "harness/executor.hpp"
#include "harness/outputs.hpp"
#include "harness/pipeline.hpp"
#include "harness/run.hpp"
#include "harness/unit_json.hpp"
#include "support/temp_dir.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;

namespace {

// A unit of the generic executor: `batch` groups it, `fails` makes it throw.
struct TestUnit {
  int id = 0;
  std::size_t group = 0;
  int fails = 0;  // 0: runs; 1: throws std::runtime_error; 2: throws an int
  [[nodiscard]] std::size_t batch() const { return group; }
};

struct Counter {
  int units = 0;  // units this worker has run
};

struct TestOutput {
  int id = -1;
  int nth_in_batch = -1;
  std::string error;
};

std::vector<TestOutput> run_test_units(const std::vector<TestUnit>& units, int jobs) {
  return execute_units<Counter>(
      units, jobs,
      [](const TestUnit& u, Counter& worker) {
        if (u.fails == 1) throw std::runtime_error("unit " + std::to_string(u.id) + " broke");
        if (u.fails == 2) throw 7;
        return TestOutput{u.id, worker.units++, ""};
      },
      [](const TestUnit& u, const std::string& message, Failure) { return TestOutput{u.id, -1, message}; });
}

std::vector<TestUnit> test_units() {
  std::vector<TestUnit> units;
  for (int i = 0; i < 40; ++i) units.push_back({i, static_cast<std::size_t>(i / 4), 0});
  return units;
}

// Bit-for-bit equality, NaN included.
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A leaf method reporting typed details, and one that throws for sample "b".
Method details_method() {
  Method m;
  m.id = "lw.test_details";
  m.traits = {Trait::LeafLength, Trait::LeafWidth};
  m.citation = {"test", "none"};
  m.measure = [](const Sample& s, const MethodCall&) {
    Measurement out;
    out.values[Trait::LeafLength] = static_cast<double>(s.cloud.size());
    out.values[Trait::LeafWidth] = 0.5;
    out.details["points"] = static_cast<double>(s.cloud.size());
    out.details["ratio_m"] = 0.1;
    out.notes.push_back("a qualitative note");
    return out;
  };
  return m;
}

Method throwing_method() {
  Method m;
  m.id = "lw.test_throws";
  m.traits = {Trait::LeafLength};
  m.citation = {"test", "none"};
  m.measure = [](const Sample& s, const MethodCall& call) -> Measurement {
    if (s.id == "b") throw Error(Error::Kind::Input, "declined b");
    Measurement out;
    out.values[Trait::LeafLength] = static_cast<double>(call.seed % 1000);
    return out;
  };
  return m;
}

// Three in-memory leaves; their loaders count how often they are called.
Dataset counted_dataset(std::atomic<int>& loads) {
  Dataset ds;
  ds.name = "counted";
  for (const char* id : {"a", "b", "c"}) {
    SampleSource src;
    src.meta.id = id;
    src.meta.level = Level::Leaf;
    src.meta.truth[Trait::LeafLength] = 100.0;
    src.loader = [&loads, id = std::string(id)] {
      ++loads;
      Sample s;
      s.id = id;
      s.level = Level::Leaf;
      for (int i = 0; i < 10 + static_cast<int>(id[0]); ++i) s.cloud.points.emplace_back(0.001 * i, 0.0, 0.0);
      return s;
    };
    ds.samples.push_back(std::move(src));
  }
  return ds;
}

ResultRow row_with_every_kind_of_value() {
  ResultRow r;
  r.sample_id = "leaf,\"1\"";
  r.method = "lw.x";
  r.trait = Trait::LeafArea;
  r.truth = 0.1;
  r.ok = true;
  r.estimate = -0.0;
  r.error = "";
  r.seconds = 1.2345678901234567e-5;
  r.group = "g";
  r.species = "é";
  r.notes = "n1; n2";
  r.details = {{"count", 3.0},
               {"huge", 1e300},
               {"big_integer", 9007199254740993.0},
               {"nan", std::numeric_limits<double>::quiet_NaN()},
               {"inf", std::numeric_limits<double>::infinity()},
               {"minus_inf", -std::numeric_limits<double>::infinity()},
               {"tiny", std::numeric_limits<double>::denorm_min()}};
  return r;
}

void expect_same_row(const ResultRow& a, const ResultRow& b) {
  EXPECT_EQ(a.sample_id, b.sample_id);
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.trait, b.trait);
  ASSERT_EQ(a.truth.has_value(), b.truth.has_value());
  if (a.truth) {
    EXPECT_TRUE(same_bits(*a.truth, *b.truth));
  }
  ASSERT_EQ(a.estimate.has_value(), b.estimate.has_value());
  if (a.estimate) {
    EXPECT_TRUE(same_bits(*a.estimate, *b.estimate));
  }
  EXPECT_EQ(a.ok, b.ok);
  EXPECT_EQ(a.load_failed, b.load_failed);
  EXPECT_EQ(a.error, b.error);
  EXPECT_TRUE(same_bits(a.seconds, b.seconds));
  EXPECT_EQ(a.group, b.group);
  EXPECT_EQ(a.species, b.species);
  EXPECT_EQ(a.notes, b.notes);
  ASSERT_EQ(a.details.size(), b.details.size());
  for (const auto& [k, v] : a.details) {
    ASSERT_TRUE(b.details.count(k)) << k;
    EXPECT_TRUE(same_bits(v, b.details.at(k)) || (std::isnan(v) && std::isnan(b.details.at(k)))) << k;
  }
}

template <class T>
T round_trip(const T& value) {
  const std::string text = nlohmann::json(value).dump();
  return nlohmann::json::parse(text).get<T>();
}

}  // namespace

TEST(Executor, OutputsComeBackInUnitOrderWhateverTheJobs) {
  const auto units = test_units();
  for (int jobs : {1, 2, 3, 16}) {
    const auto out = run_test_units(units, jobs);
    ASSERT_EQ(out.size(), units.size());
    for (std::size_t k = 0; k < out.size(); ++k) {
      EXPECT_EQ(out[k].id, static_cast<int>(k)) << "jobs " << jobs;
      // One worker per batch: the units of a batch run in order on it.
      EXPECT_EQ(out[k].nth_in_batch, static_cast<int>(k % 4)) << "jobs " << jobs;
    }
  }
  EXPECT_TRUE(run_test_units({}, 4).empty());
}

TEST(Executor, AUnitThatThrowsCostsOnlyItsOwnOutput) {
  auto units = test_units();
  units[5].fails = 1;
  units[22].fails = 2;
  const auto out = run_test_units(units, 2);
  for (std::size_t k = 0; k < out.size(); ++k) {
    EXPECT_EQ(out[k].id, static_cast<int>(k));
    if (k == 5) {
      EXPECT_EQ(out[k].error, "unit 5 broke");
    } else if (k == 22) {
      EXPECT_EQ(out[k].error, "unknown exception");
    } else {
      EXPECT_EQ(out[k].error, "") << k;
      EXPECT_GE(out[k].nth_in_batch, 0);
    }
  }
  // The worker goes on after a unit of its batch threw.
  EXPECT_EQ(out[6].nth_in_batch, 1);
  EXPECT_EQ(out[7].nth_in_batch, 2);
}

TEST(Executor, JobsAreClampedToTheBatchesAndToSaneCounts) {
  EXPECT_EQ(clamp_jobs(1, 100), 1);
  EXPECT_EQ(clamp_jobs(3, 2), 2);
  EXPECT_EQ(clamp_jobs(0, 0), 1);
  EXPECT_EQ(clamp_jobs(1000000, 1), 1);
  EXPECT_GE(clamp_jobs(0, 1000), 1);
  EXPECT_LE(clamp_jobs(1000000, 1000000), 4 * clamp_jobs(0, 1000000));
}

TEST(MethodUnits, ASampleIsLoadedOnceForAllItsMethods) {
  std::atomic<int> loads{0};
  const Dataset ds = counted_dataset(loads);
  const Method a = details_method(), b = throwing_method();
  const auto* pca = &builtin_methods().get("lw.pca_box");
  RunOptions o;
  o.jobs = 2;
  o.execution.isolate = false;  // the loads are counted in this process
  const auto res = run_methods(ds, {&a, &b, pca}, o);
  EXPECT_EQ(loads.load(), 3);
  // 3 samples x (2 + 1 + 2 traits), in sample order, then method order.
  ASSERT_EQ(res.rows.size(), 15u);
  EXPECT_EQ(res.rows[0].sample_id, "a");
  EXPECT_EQ(res.rows[0].method, "lw.test_details");
  EXPECT_EQ(res.rows[2].method, "lw.test_throws");
  EXPECT_EQ(res.rows[3].method, "lw.pca_box");
  EXPECT_EQ(res.rows[5].sample_id, "b");
}

TEST(MethodUnits, AMethodThatThrowsCostsOnlyItsOwnRows) {
  std::atomic<int> loads{0};
  const Dataset ds = counted_dataset(loads);
  const Method a = details_method(), b = throwing_method();
  const auto res = run_methods(ds, {&a, &b}, {});
  ASSERT_EQ(res.rows.size(), 9u);
  for (const auto& r : res.rows) {
    if (r.sample_id == "b" && r.method == b.id) {
      EXPECT_FALSE(r.ok);
      EXPECT_EQ(r.error, "lw.test_throws: declined b");
    } else {
      EXPECT_TRUE(r.ok) << r.sample_id << " " << r.method << ": " << r.error;
    }
  }
}

TEST(MethodUnits, AUnitThatCannotRunFailsAloneInsideTheExecutor) {
  // A unit naming a sample that is not where it says (a journal of another
  // dataset) throws inside the executor: its rows fail, the others run.
  std::atomic<int> loads{0};
  const Dataset ds = counted_dataset(loads);
  const Method a = details_method();
  auto units = plan_method_units(ds, {&a}, {});
  ASSERT_EQ(units.size(), 3u);
  units[1].sample_id = "elsewhere";
  const MethodRunContext context{&ds, {&a}};
  const auto out = execute_units<SampleCache>(
      units, 2, [&](const MethodUnit& u, SampleCache& c) { return run_method_unit(u, context, c); },
      [&](const MethodUnit& u, const std::string& m, Failure f) { return failed_method_unit(u, context, m, f); });
  ASSERT_EQ(out.size(), 3u);
  EXPECT_TRUE(out[0].rows.at(0).ok);
  EXPECT_TRUE(out[2].rows.at(0).ok);
  ASSERT_EQ(out[1].rows.size(), 2u);
  EXPECT_FALSE(out[1].rows[0].ok);
  EXPECT_EQ(out[1].rows[0].sample_id, "elsewhere");
  EXPECT_EQ(out[1].rows[0].error,
            "lw.test_details: method unit: sample elsewhere is not at position 1 of dataset counted");
}

TEST(MethodUnits, ALoadFailureIsReadOnceAndFailsEveryMethodOfTheSample) {
  std::atomic<int> loads{0};
  Dataset ds = counted_dataset(loads);
  ds.samples[1].loader = [&loads]() -> Sample {
    ++loads;
    throw Error(Error::Kind::Input, "b.ply: truncated");
  };
  const Method a = details_method(), b = throwing_method();
  RunOptions o;
  o.execution.isolate = false;  // the loads are counted in this process
  const auto res = run_methods(ds, {&a, &b}, o);
  EXPECT_EQ(loads.load(), 3);
  for (const auto& r : res.rows)
    if (r.sample_id == "b") {
      EXPECT_FALSE(r.ok);
      EXPECT_TRUE(r.load_failed);
      EXPECT_EQ(r.error, "load failed: b.ply: truncated");
    }
}

TEST(MethodUnits, RowsAndSeedsDoNotDependOnJobs) {
  std::atomic<int> loads{0};
  const Dataset ds = counted_dataset(loads);
  const Method a = details_method(), b = throwing_method();
  RunOptions one, three;
  one.jobs = 1;
  three.jobs = 3;
  const auto x = run_methods(ds, {&a, &b}, one), y = run_methods(ds, {&a, &b}, three);
  ASSERT_EQ(x.rows.size(), y.rows.size());
  for (std::size_t i = 0; i < x.rows.size(); ++i) {
    auto p = x.rows[i], q = y.rows[i];
    p.seconds = q.seconds = 0.0;
    expect_same_row(p, q);
  }
}

TEST(MethodUnits, DetailsReachResultsCsvTheReportAndMergeBack) {
  std::atomic<int> loads{0};
  const Dataset ds = counted_dataset(loads);
  const Method a = details_method();
  const auto res = run_methods(ds, {&a}, {});
  const std::string csv = results_csv(res);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "sample_id,method,trait,truth,estimate,status,error,seconds,details");
  EXPECT_NE(csv.find(",\"{\"\"points\"\":107,\"\"ratio_m\"\":0.1}\"\n"), std::string::npos) << csv;

  tb::test::TempDir dir;
  ReportContext ctx;
  ctx.bootstrap.resamples = 20;
  write_run_outputs(dir.path(), res, ctx);
  const auto back = read_results_csv(dir.path() / "results.csv");
  ASSERT_EQ(back.size(), res.rows.size());
  for (std::size_t i = 0; i < back.size(); ++i) EXPECT_EQ(back[i].details, res.rows[i].details);
  const std::string md = tb::test::read_file(dir.path() / "report.md");
  EXPECT_NE(md.find("## Method notes"), std::string::npos);
  EXPECT_NE(md.find("| `lw.test_details` | a qualitative note | 3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Method details"), std::string::npos) << md;
  // Points 107, 108, 109 over the three samples (each sample counted once,
  // though it has two rows).
  EXPECT_NE(md.find("| `lw.test_details` | points | 3 | 108 | 107 | 109 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `lw.test_details` | ratio_m | 3 | 0.1 | 0.1 | 0.1 |"), std::string::npos) << md;

  // A results.csv written before the column existed still reads.
  const auto old = dir.write("old.csv",
                             "sample_id,method,trait,truth,estimate,status,error,seconds\n"
                             "a,lw.x,leaf_length,1,2,ok,,0.5\n");
  const auto rows = read_results_csv(old);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_TRUE(rows[0].details.empty());
  const auto bad = dir.write("bad.csv",
                             "sample_id,method,trait,truth,estimate,status,error,seconds,details\n"
                             "a,lw.x,leaf_length,1,2,ok,,0.5,\"{\"\"k\"\":\"\"x\"\"}\"\n");
  try {
    (void)read_results_csv(bad);
    ADD_FAILURE() << "bad details accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 2: details"), std::string::npos) << e.what();
  }
}

TEST(MethodUnits, DetailsTextIsCompactSortedAndExact) {
  EXPECT_EQ(details_text({}), "");
  EXPECT_EQ(details_text({{"triangles", 1234.0}, {"facets", 3.0}}), "{\"facets\":3,\"triangles\":1234}");
  const auto r = row_with_every_kind_of_value();
  const auto back = parse_details(details_text(r.details), "test");
  ASSERT_EQ(back.size(), r.details.size());
  for (const auto& [k, v] : r.details)
    EXPECT_TRUE(same_bits(v, back.at(k)) || (std::isnan(v) && std::isnan(back.at(k)))) << k;
}

TEST(UnitJson, MethodUnitsAndTheirOutputsRoundTrip) {
  MethodUnit u;
  u.sample = 7;
  u.sample_id = "leaf 7";
  u.method = "area.facet_delaunay";
  u.settings = {{"radius", "0.02"}, {"k", "30"}};
  u.seed = 18446744073709551615ull;
  const auto v = round_trip(u);
  EXPECT_EQ(v.sample, u.sample);
  EXPECT_EQ(v.sample_id, u.sample_id);
  EXPECT_EQ(v.method, u.method);
  EXPECT_EQ(v.settings, u.settings);
  EXPECT_EQ(v.seed, u.seed);

  MethodUnitOutput out;
  out.rows.push_back(row_with_every_kind_of_value());
  ResultRow failed;
  failed.sample_id = "b";
  failed.method = "lw.x";
  failed.load_failed = true;
  failed.error = "load failed: b.ply";
  out.rows.push_back(failed);
  const auto back = round_trip(out);
  ASSERT_EQ(back.rows.size(), 2u);
  expect_same_row(back.rows[0], out.rows[0]);
  expect_same_row(back.rows[1], out.rows[1]);
  EXPECT_FALSE(back.rows[1].truth.has_value());

  // And a real unit's output.
  std::atomic<int> loads{0};
  const Dataset ds = counted_dataset(loads);
  const Method a = details_method();
  const MethodRunContext context{&ds, {&a}};
  SampleCache cache;
  const auto units = plan_method_units(ds, {&a}, {});
  const auto real = run_method_unit(units.at(0), context, cache);
  const auto real_back = round_trip(real);
  ASSERT_EQ(real_back.rows.size(), real.rows.size());
  for (std::size_t i = 0; i < real.rows.size(); ++i) expect_same_row(real_back.rows[i], real.rows[i]);
  EXPECT_EQ(nlohmann::json(real_back).dump(), nlohmann::json(real).dump());
}

TEST(UnitJson, PlantUnitsAndTheirOutputsRoundTrip) {
  PlantUnit u;
  u.plant = 2;
  u.plant_id = "plant_2";
  u.pipeline = "lettuce-kinect";
  u.seed = 5;
  u.step_settings = {{}, {{"radius", "0.01"}}};
  u.measure_settings = {{{"mu", "2.5"}}};
  const auto v = round_trip(u);
  EXPECT_EQ(v.plant, u.plant);
  EXPECT_EQ(v.plant_id, u.plant_id);
  EXPECT_EQ(v.pipeline, u.pipeline);
  EXPECT_EQ(v.seed, u.seed);
  EXPECT_EQ(v.step_settings, u.step_settings);
  EXPECT_EQ(v.measure_settings, u.measure_settings);

  PlantUnitOutput out;
  out.plant.plant_id = "plant_2";
  out.plant.group = "g";
  out.plant.species = "lettuce";
  out.plant.ok = true;
  out.plant.points = 12345;
  SegmentationScore g;
  g.leaves_true = 5;
  g.leaves_predicted = 4;
  g.leaves_found = 3;
  g.leaves_split = 1;
  g.leaves_merged = 1;
  g.leaves_spurious = 0;
  g.leaf_precision = 0.987654321;
  g.leaf_recall = 1.0 / 3.0;
  g.stem_precision = std::numeric_limits<double>::quiet_NaN();
  g.stem_recall = std::numeric_limits<double>::quiet_NaN();
  g.matches.push_back({"leaf_001", 3, 200, 210, 190, 3, 190});
  g.matches.push_back({"leaf_002", 0, 20, 0, 0, 0, 0});
  g.missed = {4, 5};
  out.plant.segmentation = g;
  StageRecord st;
  st.plant_id = "plant_2";
  st.step = 1;
  st.stage = "seg.region_growing";
  st.ok = false;
  st.error = "seg.region_growing: no seeds";
  st.seconds = 0.25;
  st.points_in = 100;
  st.points_out = 0;
  st.report.notes = {"a", "b"};
  st.report.values = {{"residual_m", 1e-7}, {"bad", std::numeric_limits<double>::infinity()}};
  out.stages.push_back(st);
  out.rows.push_back(row_with_every_kind_of_value());

  const auto back = round_trip(out);
  EXPECT_EQ(nlohmann::json(back).dump(), nlohmann::json(out).dump());
  EXPECT_EQ(back.plant.plant_id, "plant_2");
  EXPECT_EQ(back.plant.points, 12345u);
  ASSERT_TRUE(back.plant.segmentation.has_value());
  EXPECT_TRUE(std::isnan(back.plant.segmentation->stem_precision));
  EXPECT_TRUE(same_bits(back.plant.segmentation->leaf_recall, 1.0 / 3.0));
  ASSERT_EQ(back.plant.segmentation->matches.size(), 2u);
  EXPECT_EQ(back.plant.segmentation->matches[0].overlap, 190u);
  EXPECT_EQ(back.plant.segmentation->missed, (std::vector<int>{4, 5}));
  ASSERT_EQ(back.stages.size(), 1u);
  EXPECT_EQ(back.stages[0].error, st.error);
  EXPECT_TRUE(std::isinf(back.stages[0].report.values.at("bad")));
  EXPECT_TRUE(same_bits(back.stages[0].report.values.at("residual_m"), 1e-7));
  ASSERT_EQ(back.rows.size(), 1u);
  expect_same_row(back.rows[0], out.rows[0]);
  // A plant without segmentation keeps having none.
  out.plant.segmentation.reset();
  EXPECT_FALSE(round_trip(out).plant.segmentation.has_value());
}

namespace {

Pipeline box_pipeline() {
  Pipeline p;
  p.name = "test-box";
  p.citation = {"mvs-ornamentals", "II-D"};
  p.summary = "test";
  p.steps = {{"filter.box", {{"z_max", "0.15"}}, false, false}};
  p.measures = {{"height.relative", {}}};
  return p;
}

Dataset two_plants() {
  std::vector<Sample> samples(2);
  for (int k = 0; k < 2; ++k) {
    samples[k].id = "plant_" + std::to_string(k);
    samples[k].level = Level::Plant;
    for (int i = 0; i < 50; ++i) samples[k].cloud.points.emplace_back(0.001 * i, 0.0, 0.01 * i);
  }
  return dataset_from_samples("mem", samples);
}

}  // namespace

TEST(PlantUnits, ARealPlantOutputRoundTripsAndAUnitThatThrowsFailsAlone) {
  const Pipeline p = box_pipeline();
  const Dataset ds = two_plants();
  PipelineOptions o;
  o.settings["filter.box"]["z_max"] = "0.2";
  const auto context = pipeline_context(p, ds, o);
  auto units = plan_plant_units(context, o);
  ASSERT_EQ(units.size(), 2u);
  EXPECT_EQ(units[0].step_settings.at(0).at("z_max"), "0.2");  // the run's override over the pipeline's
  const auto one = run_plant_unit(units[0], context);
  ASSERT_TRUE(one.plant.ok) << one.plant.error;
  EXPECT_EQ(nlohmann::json(round_trip(one)).dump(), nlohmann::json(one).dump());

  units[1].pipeline = "another";
  struct NoMemory {};
  const auto out = execute_units<NoMemory>(
      units, 2, [&](const PlantUnit& u, NoMemory&) { return run_plant_unit(u, context); },
      [&](const PlantUnit& u, const std::string& m, Failure f) { return failed_plant_unit(u, context, m, f); });
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(out[0].plant.ok);
  EXPECT_FALSE(out[1].plant.ok);
  EXPECT_EQ(out[1].plant.plant_id, "plant_1");
  EXPECT_EQ(out[1].plant.error, "plant unit: pipeline another is not the run's (test-box)");
  ASSERT_EQ(out[1].rows.size(), 1u);
  EXPECT_EQ(out[1].rows[0].error,
            "height.relative: pipeline test-box stopped: plant unit: pipeline another is not the run's (test-box)");
  // The first plant's rows are those of a run of it alone.
  ASSERT_EQ(out[0].rows.size(), one.rows.size());
  EXPECT_EQ(out[0].rows[0].estimate, one.rows[0].estimate);
}
