// Named pipelines and organ matching (harness/pipeline.hpp,
// harness/organ_match.hpp): the matching rule on constructed segmentations
// with known answers (perfect, merged, split, spurious, petioles as stem),
// pipeline validation, and a pipeline run over a synthetic dataset: plants
// grouped by file, stages recorded, a failing stage stopping only its plant,
// results independent of --jobs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include "core/error.hpp"
#include "datasets/write.hpp"
#include "harness/failure_groups.hpp"
#include "harness/organ_match.hpp"
#include "harness/pipeline.hpp"
#include "harness/summary.hpp"
#include "harness/summary_files.hpp"
#include "harness/synth.hpp"
#include "methods/stage.hpp"
#include "support/errors.hpp"
#include "support/temp_dir.hpp"
#include "synthetic/scene.hpp"

using namespace tb;
namespace fs = std::filesystem;
using tb::test::message_of;

namespace {

// A reference cloud: `n` points per label, on a line per label (geometry
// does not matter to matching).
PointCloud labelled(const std::vector<std::pair<int, int>>& label_counts) {
  PointCloud c;
  for (const auto& [label, n] : label_counts)
    for (int i = 0; i < n; ++i) {
      c.points.emplace_back(0.001 * i, 0.01 * label, 0.0);
      c.labels.push_back(label);
    }
  return c;
}

// The reference points with these labels (the first `take` of each, all when -1).
PointCloud pick(const PointCloud& ref, const std::vector<std::pair<int, int>>& label_take) {
  std::vector<std::size_t> idx;
  for (const auto& [label, take] : label_take) {
    int got = 0;
    for (std::size_t i = 0; i < ref.size(); ++i)
      if (ref.labels[i] == label && (take < 0 || got < take)) {
        idx.push_back(i);
        ++got;
      }
  }
  return ref.subset(idx);
}

const int L1 = organ::leaf(1), L2 = organ::leaf(2), L3 = organ::leaf(3);

}  // namespace

TEST(OrganMatch, PerfectSegmentationFindsEveryLeaf) {
  const auto ref = labelled({{organ::stem, 100}, {L1, 200}, {L2, 150}});
  Sample s;
  s.id = "plant";
  s.parts[leaf_part_name(1)] = pick(ref, {{L1, -1}});
  s.parts[leaf_part_name(2)] = pick(ref, {{L2, -1}});
  s.parts[kPartStem] = pick(ref, {{organ::stem, -1}});
  const auto g = score_segmentation(ref, s);
  EXPECT_EQ(g.leaves_true, 2u);
  EXPECT_EQ(g.leaves_predicted, 2u);
  EXPECT_EQ(g.leaves_found, 2u);
  EXPECT_EQ(g.leaves_merged + g.leaves_split + g.leaves_spurious, 0u);
  EXPECT_DOUBLE_EQ(g.leaf_precision, 1.0);
  EXPECT_DOUBLE_EQ(g.leaf_recall, 1.0);
  EXPECT_DOUBLE_EQ(g.stem_precision, 1.0);
  EXPECT_DOUBLE_EQ(g.stem_recall, 1.0);
  ASSERT_EQ(g.matches.size(), 2u);
  EXPECT_EQ(g.matches[0].true_label, L1);
  EXPECT_EQ(g.matches[0].overlap, 200u);
  EXPECT_EQ(g.matches[1].true_label, L2);
  EXPECT_TRUE(g.missed.empty());
}

TEST(OrganMatch, MergedLeavesMatchOnlyTheMajority) {
  const auto ref = labelled({{L1, 200}, {L2, 150}});
  Sample s;
  s.parts[leaf_part_name(1)] = pick(ref, {{L1, -1}, {L2, -1}});  // 200 of 350: L1 holds the majority
  const auto g = score_segmentation(ref, s);
  EXPECT_EQ(g.leaves_found, 1u);
  EXPECT_EQ(g.leaves_merged, 1u);
  ASSERT_EQ(g.missed.size(), 1u);
  EXPECT_EQ(g.missed[0], L2);
  EXPECT_EQ(g.leaves_split, 0u);  // L2's points sit in one part, but as a minority
  EXPECT_DOUBLE_EQ(g.leaf_precision, 1.0);
  EXPECT_DOUBLE_EQ(g.leaf_recall, 1.0);
}

TEST(OrganMatch, ASplitLeafIsNotFound) {
  const auto ref = labelled({{L1, 200}});
  Sample s;
  // 90 + 90 of 200: each part is all L1 but holds under half of it.
  PointCloud all = pick(ref, {{L1, -1}});
  std::vector<std::size_t> a, b;
  for (std::size_t i = 0; i < 90; ++i) a.push_back(i);
  for (std::size_t i = 90; i < 180; ++i) b.push_back(i);
  s.parts[leaf_part_name(1)] = all.subset(a);
  s.parts[leaf_part_name(2)] = all.subset(b);
  const auto g = score_segmentation(ref, s);
  EXPECT_EQ(g.leaves_found, 0u);
  EXPECT_EQ(g.leaves_split, 1u);
  EXPECT_EQ(g.leaves_spurious, 0u);
  EXPECT_DOUBLE_EQ(g.leaf_recall, 0.9);
  // A fragment of exactly half is not a majority either.
  std::vector<std::size_t> half;
  for (std::size_t i = 0; i < 100; ++i) half.push_back(i);
  Sample h;
  h.parts[leaf_part_name(1)] = all.subset(half);
  EXPECT_EQ(score_segmentation(ref, h).leaves_found, 0u);
  half.push_back(100);
  h.parts[leaf_part_name(1)] = all.subset(half);
  EXPECT_EQ(score_segmentation(ref, h).leaves_found, 1u);
}

TEST(OrganMatch, SpuriousPartsAndPetiolesAsStem) {
  const auto ref = labelled({{organ::stem, 100}, {organ::petiole, 50}, {L1, 200}, {organ::background, 40}});
  Sample s;
  s.parts[leaf_part_name(1)] = pick(ref, {{L1, 150}});
  s.parts[leaf_part_name(2)] = pick(ref, {{organ::background, -1}, {L1, 10}});  // mostly background
  s.parts[kPartStem] = pick(ref, {{organ::stem, 80}, {organ::petiole, 50}, {L1, 20}});
  const auto g = score_segmentation(ref, s);
  EXPECT_EQ(g.leaves_found, 1u);
  EXPECT_EQ(g.leaves_spurious, 1u);
  EXPECT_DOUBLE_EQ(g.leaf_precision, 160.0 / 200.0);
  EXPECT_DOUBLE_EQ(g.leaf_recall, 160.0 / 200.0);
  EXPECT_DOUBLE_EQ(g.stem_precision, 130.0 / 150.0);
  EXPECT_DOUBLE_EQ(g.stem_recall, 130.0 / 150.0);
}

TEST(OrganMatch, TrueLeavesFromTheDatasetAndUndefinedShares) {
  const auto ref = labelled({{L1, 200}, {L2, 30}, {L3, 100}});
  Sample s;
  s.parts[leaf_part_name(1)] = pick(ref, {{L1, -1}});
  s.parts[leaf_part_name(2)] = pick(ref, {{L2, -1}});  // L2 not listed: not a true leaf
  const auto g = score_segmentation(ref, s, {L1, L3});
  EXPECT_EQ(g.leaves_true, 2u);
  EXPECT_EQ(g.leaves_found, 1u);
  EXPECT_EQ(g.leaves_spurious, 1u);
  ASSERT_EQ(g.missed.size(), 1u);
  EXPECT_EQ(g.missed[0], L3);
  EXPECT_TRUE(std::isnan(g.stem_precision));  // no stem part
  EXPECT_TRUE(std::isnan(g.stem_recall));     // and no true stem
  PointCloud unlabelled;
  unlabelled.points.emplace_back(0, 0, 0);
  EXPECT_NE(message_of([&] { (void)score_segmentation(unlabelled, s); }).find("no labels"), std::string::npos);
}

TEST(Pipelines, BuiltinPipelinesValidateAndAreCited) {
  ASSERT_FALSE(builtin_pipelines().empty());
  for (const auto& p : builtin_pipelines()) {
    EXPECT_NO_THROW(validate_pipeline(p, builtin_stages(), builtin_methods())) << p.name;
    EXPECT_FALSE(p.citation.paper.empty()) << p.name;
    EXPECT_FALSE(p.summary.empty()) << p.name;
  }
  EXPECT_NE(message_of([] { (void)find_pipeline("nope"); }).find("lettuce-kinect"), std::string::npos);
}

TEST(Pipelines, ValidationNamesTheStepAndTheProblem) {
  Pipeline p;
  p.name = "test";
  p.steps = {{"filter.hsi_plant", {}, false, false}, {"seg.nothing", {}, false, false}};
  EXPECT_NE(message_of([&] { validate_pipeline(p, builtin_stages(), builtin_methods()); })
                .find("step 2: unknown stage 'seg.nothing'"),
            std::string::npos);
  p.steps = {{"seg.pot_cone", {{"shrink", "2"}}, false, false}};
  EXPECT_NE(message_of([&] { validate_pipeline(p, builtin_stages(), builtin_methods()); }).find("step 1"),
            std::string::npos);
  p.steps = {{"seg.pot_cone", {}, false, false}};
  p.level = Level::Leaf;
  p.measures = {{"height.relative", {}}};
  EXPECT_NE(message_of([&] { validate_pipeline(p, builtin_stages(), builtin_methods()); }).find("leaf pipeline"),
            std::string::npos);
}

namespace {

// Two synthetic lettuce scenes (18 Kinect views merged, colours, labels) and
// a third plant row whose file has no colours, so that filter.hsi_plant
// must refuse it.
const fs::path& lettuce_dataset() {
  static const fs::path dir = [] {
    const auto d = tb::test::process_scratch().folder("pipeline_lettuce");
    SynthOptions o;
    o.preset = "lettuce-kinect";
    o.count = 2;
    o.seed = 3;
    o.out = d;
    (void)synthesize(o);
    PointCloud grey;
    for (int i = 0; i < 100; ++i) grey.points.emplace_back(0.001 * i, 0.0, 0.2);
    write_ply(d / "samples" / "grey.ply", grey);
    std::string header;
    std::getline(std::ifstream(d / "manifest.csv") >> std::ws, header);
    const auto fields = std::count(header.begin(), header.end(), ',') + 1;
    std::ofstream(d / "manifest.csv", std::ios::app) << "grey,samples/grey.ply,plant,m" << std::string(fields - 4, ',')
                                                     << "\n";
    return d;
  }();
  return dir;
}

Pipeline heights_pipeline() {
  Pipeline p;
  p.name = "test-lettuce-heights";
  p.citation = {"lettuce-kinect", "2.3, 2.5, 2.6.1"};
  p.summary = "test";
  p.steps = {{"filter.hsi_plant", {}, false, false}, {"seg.pot_cone", {}, false, false}};
  p.measures = {{"height.relative", {}}, {"height.absolute_soil", {}}};
  return p;
}

}  // namespace

TEST(Pipelines, RunsStagesPerPlantAndIsolatesAFailingStage) {
  const Dataset ds = read_dataset(lettuce_dataset());
  PipelineOptions o;
  o.jobs = 2;
  const auto r = run_pipeline(heights_pipeline(), ds, o);
  ASSERT_EQ(r.plants.size(), 3u);  // two synthetic plants (their leaf rows join them) and the grey file
  EXPECT_TRUE(r.plants[0].ok) << r.plants[0].error;
  EXPECT_TRUE(r.plants[1].ok) << r.plants[1].error;
  EXPECT_FALSE(r.plants[2].ok);
  EXPECT_NE(r.plants[2].error.find("stage 1 (filter.hsi_plant)"), std::string::npos) << r.plants[2].error;
  EXPECT_FALSE(r.plants[0].segmentation.has_value());  // seg.pot_cone separates no leaves: nothing to match
  // 2 plants x 2 steps ok, the grey plant stops at step 1.
  ASSERT_EQ(r.stages.size(), 5u);
  EXPECT_TRUE(r.stages[0].ok && r.stages[1].ok);
  EXPECT_GT(r.stages[0].points_in, r.stages[0].points_out);  // the plant of the scene
  EXPECT_FALSE(r.stages[1].report.values.empty());
  // Rows: 3 plants x 2 methods x 1 trait, truth from the plant rows.
  ASSERT_EQ(r.run.rows.size(), 6u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_TRUE(r.run.rows[i].ok) << r.run.rows[i].error;
    ASSERT_TRUE(r.run.rows[i].truth.has_value());
    EXPECT_NEAR(*r.run.rows[i].estimate, *r.run.rows[i].truth, 0.01) << r.run.rows[i].sample_id;
  }
  EXPECT_FALSE(r.run.rows[4].ok);
  EXPECT_NE(r.run.rows[4].error.find("pipeline test-lettuce-heights stopped"), std::string::npos);
  // The same numbers with one job.
  o.jobs = 1;
  const auto r1 = run_pipeline(heights_pipeline(), ds, o);
  ASSERT_EQ(r1.run.rows.size(), r.run.rows.size());
  for (std::size_t i = 0; i < r.run.rows.size(); ++i) EXPECT_EQ(r1.run.rows[i].estimate, r.run.rows[i].estimate);
  // The files describe the same run.
  const auto seg = segmentation_csv(r);
  EXPECT_NE(seg.find("grey,,error,"), std::string::npos) << seg;
  EXPECT_NE(stages_csv(r).find(",seg.pot_cone,ok,"), std::string::npos);
  EXPECT_NE(pipeline_report_md(heights_pipeline(), r).find("1 stopped by a stage error"), std::string::npos);
}

TEST(Pipelines, OverridesMustNameAStageOrMethodOfThePipeline) {
  const Dataset ds = read_dataset(lettuce_dataset());
  PipelineOptions o;
  o.settings["area.gpt_mesh"]["mu"] = "3";
  EXPECT_NE(message_of([&] { (void)run_pipeline(heights_pipeline(), ds, o); }).find("neither a stage nor a method"),
            std::string::npos);
  o.settings.clear();
  o.settings["seg.pot_cone"]["shrink"] = "7";
  EXPECT_THROW((void)run_pipeline(heights_pipeline(), ds, o), Error);
}

namespace {

// A labelled plant file: two flat rectangular leaves (6 x 4 cm and 5 x 3 cm,
// 2 mm grid) at different heights and a thin vertical stem 3 cm away from
// both, with leaf rows carrying each leaf's exact area.
const fs::path& two_leaf_dataset() {
  static const fs::path dir = [] {
    const auto d = tb::test::process_scratch().folder("pipeline_two_leaves");
    PointCloud c;
    const auto add = [&](double x, double y, double z, int label) {
      c.points.emplace_back(x, y, z);
      c.labels.push_back(label);
    };
    for (int i = 0; i <= 30; ++i)
      for (int j = 0; j <= 20; ++j) add(-0.08 + 0.002 * i, -0.02 + 0.002 * j, 0.30, L1);
    for (int i = 0; i <= 25; ++i)
      for (int j = 0; j <= 15; ++j) add(0.03 + 0.002 * i, 0.0 + 0.002 * j, 0.40, L2);
    for (int k = 0; k <= 100; ++k)
      for (int a = 0; a < 12; ++a)
        add(0.0 + 0.004 * std::cos(a * 0.5236), -0.06 + 0.004 * std::sin(a * 0.5236), 0.2 + 0.0025 * k, organ::stem);
    write_ply(d / "plant.ply", c);
    std::ofstream(d / "manifest.csv") << "sample_id,path,level,unit,label,leaf_area\n"
                                         "p_leaf_1,plant.ply,leaf,m,"
                                      << L1 << ",0.0024\np_leaf_2,plant.ply,leaf,m," << L2 << ",0.0015\n";
    return d;
  }();
  return dir;
}

}  // namespace

TEST(Pipelines, SegmentedLeavesAreMatchedAndMeasuredAgainstTheirRows) {
  Pipeline p;
  p.name = "test-regions";
  p.citation = {"mvs-ornamentals", "II-F"};
  p.summary = "test";
  p.steps = {{"seg.region_growing", {}, false, false}};
  p.measures = {{"area.projection_2d", {}}, {"lw.pca_box", {}}};
  const auto r = run_pipeline(p, read_dataset(two_leaf_dataset()), PipelineOptions{});
  ASSERT_EQ(r.plants.size(), 1u);  // the file of the two leaf rows is one plant
  ASSERT_TRUE(r.plants[0].ok) << r.plants[0].error;
  EXPECT_EQ(r.plants[0].plant_id, "plant");
  ASSERT_TRUE(r.plants[0].segmentation.has_value());
  const auto& g = *r.plants[0].segmentation;
  EXPECT_EQ(g.leaves_true, 2u);
  EXPECT_EQ(g.leaves_found, 2u);
  EXPECT_DOUBLE_EQ(g.leaf_precision, 1.0);
  // Matched leaves carry their rows' ids and truth; pca_box has no truth here.
  std::map<std::string, double> area;
  for (const auto& row : r.run.rows)
    if (row.method == "area.projection_2d") {
      ASSERT_TRUE(row.ok) << row.error;
      ASSERT_TRUE(row.truth.has_value()) << row.sample_id;
      area[row.sample_id] = *row.estimate;
    }
  ASSERT_EQ(area.size(), 2u);
  // The outline of a 2 mm grid covers the rectangle to within a row of cells.
  EXPECT_NEAR(area.at("p_leaf_1"), 0.0024, 0.0003);
  EXPECT_NEAR(area.at("p_leaf_2"), 0.0015, 0.0002);
  EXPECT_NE(matches_csv(r).find("plant,leaf_00"), std::string::npos);
  // Leaf methods see the plant's stem and cloud as context parts.
  Pipeline per_leaf = p;
  per_leaf.steps.push_back({"smooth.mls", {{"radius", "0.006"}}, false, false, true});
  const auto r2 = run_pipeline(per_leaf, read_dataset(two_leaf_dataset()), PipelineOptions{});
  ASSERT_EQ(r2.stages.size(), 2u);
  EXPECT_TRUE(r2.stages[1].ok) << r2.stages[1].error;
  EXPECT_NE(r2.stages[1].report.notes.back().find("each of"), std::string::npos);
  EXPECT_EQ(r2.plants[0].segmentation->leaves_found, 2u);  // flat leaves stay flat: labels kept, matches kept
}

// Coverage (issue 17): a true leaf the segmentation never delivered is a
// not_found row, counted by the summary as n_unmatched (not as a failure);
// a plant whose pipeline stopped before segmenting has all its leaves so.
TEST(Pipelines, TrueLeavesNotDeliveredAreCountedAsNotFound) {
  const auto d = tb::test::process_scratch().folder("pipeline_coverage");
  fs::copy_file(two_leaf_dataset() / "plant.ply", d / "plant.ply", fs::copy_options::overwrite_existing);
  // A third true leaf (label 7) that no point carries: nothing can match it.
  std::ofstream(d / "manifest.csv") << "sample_id,path,level,unit,label,leaf_area\n"
                                       "p_leaf_1,plant.ply,leaf,m,"
                                    << L1 << ",0.0024\np_leaf_2,plant.ply,leaf,m," << L2
                                    << ",0.0015\np_leaf_7,plant.ply,leaf,m,7,0.001\n";
  Pipeline p;
  p.name = "test-regions";
  p.citation = {"mvs-ornamentals", "II-F"};
  p.summary = "test";
  p.steps = {{"seg.region_growing", {}, false, false}};
  p.measures = {{"area.projection_2d", {}}};
  const auto r = run_pipeline(p, read_dataset(d), PipelineOptions{});
  ASSERT_TRUE(r.plants[0].ok) << r.plants[0].error;
  const ResultRow* missing = nullptr;
  for (const auto& row : r.run.rows)
    if (row.sample_id == "p_leaf_7") missing = &row;
  ASSERT_NE(missing, nullptr);
  EXPECT_FALSE(missing->ok);
  EXPECT_EQ(missing->failure, Failure::NotFound);
  EXPECT_STREQ(row_status(*missing), "not_found");
  EXPECT_NE(missing->error.find("no predicted leaf matches this true leaf"), std::string::npos) << missing->error;
  ASSERT_TRUE(missing->truth.has_value());
  const auto summary = summarize(r.run, BootstrapOptions{100, 1});
  ASSERT_EQ(summary.size(), 1u);
  EXPECT_EQ(summary[0].agreement.n, 2u);
  EXPECT_EQ(summary[0].n_failed, 0u);
  EXPECT_EQ(summary[0].n_truth, 3u);
  EXPECT_EQ(summary[0].n_unmatched, 1u);
  EXPECT_EQ(summary[0].n_matched(), 2u);
  EXPECT_EQ(summary[0].n_spurious, r.plants[0].segmentation->leaves_spurious);
  EXPECT_NE(summary_csv(summary).find("n_truth,n_matched,n_unmatched,n_spurious"), std::string::npos);
  EXPECT_TRUE(failure_groups(r.run).empty());  // coverage, not a failure

  // A pipeline that stops at its first stage (plant.ply has no colours):
  // every true leaf is not found, with the stop in the message.
  p.steps = {{"filter.hsi_plant", {}, false, false}, {"seg.region_growing", {}, false, false}};
  const auto stopped = run_pipeline(p, read_dataset(d), PipelineOptions{});
  ASSERT_FALSE(stopped.plants[0].ok);
  EXPECT_EQ(stopped.plants[0].listed_leaves, 3u);  // its true leaves, for the targets' denominators
  std::size_t not_found = 0;
  for (const auto& row : stopped.run.rows) {
    EXPECT_EQ(row.failure, Failure::NotFound) << row.sample_id;
    EXPECT_NE(row.error.find("stopped before its leaves"), std::string::npos) << row.error;
    not_found += !row.ok;
  }
  EXPECT_EQ(not_found, 3u);
  const auto s2 = summarize(stopped.run, BootstrapOptions{100, 1});
  ASSERT_EQ(s2.size(), 1u);
  EXPECT_EQ(s2[0].n_truth, 3u);
  EXPECT_EQ(s2[0].n_matched(), 0u);

  // A leaf method whose trait no row has truth of (lw.pca_box: no length
  // truth here): its not-found rows are in no coverage count.
  p.measures = {{"lw.pca_box", {}}};
  const auto no_truth = run_pipeline(p, read_dataset(d), PipelineOptions{});
  for (const auto& s : summarize(no_truth.run, BootstrapOptions{100, 1})) {
    EXPECT_EQ(s.n_truth, 0u) << trait_id(s.trait);
    EXPECT_EQ(s.n_unmatched, 0u) << trait_id(s.trait);
    EXPECT_EQ(s.n_matched(), 0u) << trait_id(s.trait);
  }
}

// A registration step's input is the raw views: points_in counts them, not
// the (here empty) cloud the sample was loaded with.
TEST(Pipelines, RegistrationStepCountsTheViewsAsItsInput) {
  std::vector<Sample> samples(1);
  samples[0].id = "plant_views";
  samples[0].level = Level::Plant;
  for (int v = 0; v < 3; ++v) {
    ScanView view;
    for (int i = 0; i < 10 + v; ++i) view.cloud.points.emplace_back(0.01 * i, 0.01 * v, 0.1);
    samples[0].views.push_back(std::move(view));
  }
  Pipeline p;
  p.name = "test-views";
  p.citation = {"corn-tof", "2.1.3"};
  p.summary = "test";
  p.steps = {{"reg.turntable", {}, false, true}};
  const auto r = run_pipeline(p, dataset_from_samples("mem", samples), PipelineOptions{});
  ASSERT_EQ(r.stages.size(), 1u);
  ASSERT_TRUE(r.stages[0].ok) << r.stages[0].error;
  EXPECT_EQ(r.stages[0].points_in, 33u);
  EXPECT_EQ(r.stages[0].points_out, 33u);
}

TEST(Pipelines, RowsWithoutAFileAreOnePlantEach) {
  // In-memory samples (and rows of raw views only) have no file to share.
  std::vector<Sample> samples(2);
  for (int k = 0; k < 2; ++k) {
    samples[k].id = "plant_" + std::to_string(k);
    samples[k].level = Level::Plant;
    for (int i = 0; i < 50; ++i) samples[k].cloud.points.emplace_back(0.001 * i, 0.0, 0.1 * (k + 1));
  }
  Pipeline p;
  p.name = "test-box";
  p.citation = {"mvs-ornamentals", "II-D"};
  p.summary = "test";
  p.steps = {{"filter.box", {{"z_max", "0.15"}}, false, false}};
  const auto r = run_pipeline(p, dataset_from_samples("mem", samples), PipelineOptions{});
  ASSERT_EQ(r.plants.size(), 2u);
  EXPECT_EQ(r.plants[0].points, 50u);
  EXPECT_EQ(r.plants[1].points, 0u);  // above the box
}

// Methods run on their own are told apart from their paper's pipeline
// (issue 17): the eggplant-lw methods' paper cleans the leaves first.
TEST(Pipelines, PreprocessingNotesNameThePapersPipelineAndItsCleaningStages) {
  const auto notes = preprocessing_notes({"lw.cross_section", "lw.cutting_plane", "volume.alpha_shape"});
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0],
            "`lw.cross_section`, `lw.cutting_plane` measured the points as the dataset gives them; their paper's "
            "pipeline `eggplant-lw` (eggplant-lw 2.1-2.2) first applies filter.radius_outlier, smooth.mls "
            "(`traitbench run --pipeline eggplant-lw` runs them so)");
  // A method of a paper whose pipeline cleans nothing, or of no pipeline: no note.
  EXPECT_TRUE(preprocessing_notes({"volume.alpha_shape"}).empty());
  EXPECT_TRUE(preprocessing_notes({}).empty());
}
