// The corn-kinect pipeline end to end (issue 16): the first two plants of
// the corn-kinect preset at seed 1, scanned as the experiment scans them
// (results/experiments/corn-kinect-pipeline.yaml: 10 Kinect v2 views, the
// rig's reported poses off by exactly 0.5 deg and 2 mm), through every stage
// of harness/pipelines/corn-kinect.yaml (registration, filters, voxel, stem
// ellipse, region growing), scored by harness/organ_match.hpp. A regression
// in any stage shows as leaves not found or as stem points lost or gained.
//
// What the plants give at the commit that added this test (measured,
// results/corn-kinect-pipeline/ABLATION.md, the same numbers from the CLI):
//   plant 1: 9 of 11 leaves found, leaf precision 0.962, recall 0.923,
//            stem precision 0.972, recall 0.887;
//   plant 2: 10 of 10, 0.983, 0.948, stem 0.962, 0.596.
// Before the ICP convergence fix (the corn-tof epsilons, 3 rounds): 6 of 11
// and 0 of 10 leaves, leaf recall 0.39 and 0.35.
// The bounds below leave one leaf of slack on the 21 and about 0.04 on each
// share; stem recall is bounded at 0.55 because plant 2 holds 0.596: the
// issue's target of 0.9 is not reached there (ABLATION.md, "what remains"),
// and the bound guards against it getting worse, it does not claim the target.
#include <gtest/gtest.h>

#include <cstddef>

#include "datasets/manifest.hpp"
#include "harness/organ_match.hpp"
#include "harness/pipeline.hpp"
#include "harness/synth.hpp"
#include "support/temp_dir.hpp"

using namespace tb;

namespace {

const PipelineResult& two_corn_kinect_plants() {
  static const PipelineResult result = [] {
    SynthOptions so;
    so.preset = "corn-kinect";
    so.count = 2;
    so.seed = 1;
    so.write_views = true;
    so.pose_rotation_error_deg = 0.5;  // the experiment's
    so.pose_translation_error = 0.002;
    so.out = tb::test::process_scratch().folder("corn_kinect_pipeline");
    (void)synthesize(so);
    PipelineOptions po;
    po.seed = 1;
    return run_pipeline(find_pipeline("corn-kinect"), read_dataset(so.out), po);
  }();
  return result;
}

}  // namespace

TEST(PipelineCornKinect, FindsTheLeavesOfTwoPlantsFromRawViews) {
  const auto& r = two_corn_kinect_plants();
  ASSERT_EQ(r.plants.size(), 2u);
  std::size_t found = 0, truth = 0;
  for (const auto& p : r.plants) {
    ASSERT_TRUE(p.ok) << p.plant_id << ": " << p.error;
    ASSERT_TRUE(p.segmentation.has_value()) << p.plant_id;
    const auto& g = *p.segmentation;
    found += g.leaves_found;
    truth += g.leaves_true;
    EXPECT_GE(g.leaf_precision, 0.92) << p.plant_id;
    EXPECT_GE(g.leaf_recall, 0.88) << p.plant_id;
    EXPECT_LE(g.leaves_merged, 1u) << p.plant_id;
  }
  EXPECT_EQ(truth, 21u);  // 11 + 10 leaves seen by at least 50 points
  EXPECT_GE(found, 18u) << found << " of " << truth << " leaves found";
}

TEST(PipelineCornKinect, SeparatesTheStemFromTheLeaves) {
  const auto& r = two_corn_kinect_plants();
  ASSERT_EQ(r.plants.size(), 2u);
  for (const auto& p : r.plants) {
    ASSERT_TRUE(p.ok) << p.plant_id << ": " << p.error;
    ASSERT_TRUE(p.segmentation.has_value()) << p.plant_id;
    const auto& g = *p.segmentation;
    EXPECT_GE(g.stem_precision, 0.92) << p.plant_id;
    EXPECT_GE(g.stem_recall, 0.55) << p.plant_id;
  }
}
