// The mvs-ornamentals pipeline end to end on its paper presets (issue 16,
// point 4): one seeded plant of each species, synthesised by the preset's
// MVS sensor, through `mvs-ornamentals` at the experiments' settings
// (results/experiments/{maranta,dieffenbachia}-pipeline.yaml), with the
// organ counts and point precision / recall asserted. A regression in any
// stage (filters, DoN, fill-back, overlap removal, region growing) or in the
// MVS simulation moves these counts.
//
// The bounds are what the pipeline gives now (results/mvs-ornamentals-
// ablation/ablation.csv, step +noise), each one leaf or a few hundredths
// below, not the paper's counts: Maranta sample 1 finds 20 of 23 (the paper
// 21), Dieffenbachia sample 1 7 of 10 (the paper 9); the leaves lost are
// leaves that touch another (merged) and the MVS noise's fragments. The
// second test keeps the finding that made the Maranta experiment use the
// paper's printed radii: the stage's own reading of the spacing loses every
// leaf on these scans.
#include <gtest/gtest.h>

#include <string>

#include "harness/pipeline.hpp"
#include "harness/synth.hpp"
#include "support/temp_dir.hpp"

using namespace tb;
namespace fs = std::filesystem;

namespace {

// One plant of `preset` (seed 1, the experiments' seed) through the pipeline
// with the given stem-removal settings.
PlantRecord first_plant(const std::string& preset, const Settings& stem_don) {
  const auto dir = tb::test::process_scratch().folder("mvs_ornamentals_" + preset);
  if (!fs::exists(dir / "manifest.csv")) {
    SynthOptions o;
    o.preset = preset;
    o.count = 1;
    o.seed = 1;
    o.out = dir;
    (void)synthesize(o);
  }
  PipelineOptions po;
  po.jobs = 1;
  po.settings["seg.stem_don"] = stem_don;
  const auto r = run_pipeline(find_pipeline("mvs-ornamentals"), read_dataset(dir), po);
  EXPECT_EQ(r.plants.size(), 1u);
  return r.plants.at(0);
}

}  // namespace

TEST(PipelineMvsOrnamentals, MarantaAtThePapersRadiiFindsItsLeavesAndRemovesTheStem) {
  const auto p = first_plant("maranta-mvs", {{"threshold", "0.03"}, {"spacing", "0.002"}});
  ASSERT_TRUE(p.ok) << p.error;
  ASSERT_TRUE(p.segmentation.has_value());
  const auto& g = *p.segmentation;
  EXPECT_EQ(g.leaves_true, 23u);
  EXPECT_GE(g.leaves_found, 19u);  // 20 now; the paper 21 (III-C)
  EXPECT_LE(g.leaves_merged, 4u);  // 3 now: leaves touching another
  EXPECT_GE(g.leaf_recall, 0.99);  // 0.9988 (the paper after fill-back: 0.974)
  EXPECT_GE(g.leaf_precision, 0.98);
  EXPECT_GE(g.stem_precision, 0.95);  // 0.978
  EXPECT_GE(g.stem_recall, 0.85);     // 0.888
}

TEST(PipelineMvsOrnamentals, MarantaAtTheMeasuredSpacingLosesTheLeavesToTheDoN) {
  // r1 = 2 x 1.2 mm under 0.5 mm noise: the DoN keeps ~4 % of the points
  // (the paper at its radii: 19.4 %), fill-back cannot restore them.
  const auto p = first_plant("maranta-mvs", {{"threshold", "0.03"}});
  ASSERT_TRUE(p.ok) << p.error;
  ASSERT_TRUE(p.segmentation.has_value());
  EXPECT_LE(p.segmentation->leaves_found, 2u);
  EXPECT_LE(p.segmentation->leaf_recall, 0.3);
}

TEST(PipelineMvsOrnamentals, DieffenbachiaAtThePapersThresholdFindsMostLeaves) {
  const auto p = first_plant("dieffenbachia-mvs", {{"threshold", "0.09"}});
  ASSERT_TRUE(p.ok) << p.error;
  ASSERT_TRUE(p.segmentation.has_value());
  const auto& g = *p.segmentation;
  EXPECT_EQ(g.leaves_true, 10u);
  EXPECT_GE(g.leaves_found, 7u);  // 7 now; the paper 9 (III-C)
  EXPECT_GE(g.leaf_recall, 0.97);  // 0.990
  EXPECT_GE(g.stem_precision, 0.8);  // 0.873
  EXPECT_GE(g.stem_recall, 0.95);    // 0.978
}
