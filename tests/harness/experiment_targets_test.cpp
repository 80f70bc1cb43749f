// Pipeline targets in experiment files (harness/experiment.hpp `targets`,
// issue 16): read and checked with errors naming the key, and stated at the
// top of the report, met or not, on a constructed pipeline result whose
// answers are known.
#include <gtest/gtest.h>

#include <string>

#include "harness/experiment.hpp"
#include "harness/experiment_report.hpp"
#include "support/errors.hpp"
#include "support/temp_dir.hpp"

using namespace tb;
using tb::test::message_of;
using tb::test::TempDir;

namespace {

const std::string kHead = "name: t\npreset: maranta-mvs\ncount: 2\npipeline: mvs-ornamentals\n";

PlantRecord plant(const std::string& id, std::size_t found, std::size_t truth, double stem_precision) {
  PlantRecord p;
  p.plant_id = id;
  p.ok = true;
  SegmentationScore g;
  g.leaves_true = truth;
  g.leaves_found = found;
  g.leaves_predicted = found + 2;
  g.leaves_merged = 1;
  g.leaves_spurious = 1;
  g.leaf_precision = g.leaf_recall = 0.99;
  g.stem_precision = stem_precision;
  g.stem_recall = 0.95;
  p.segmentation = g;
  return p;
}

}  // namespace

TEST(ExperimentTargets, AreReadAndChecked) {
  TempDir d;
  const auto e = read_experiment(d.write(
      "a.yaml", kHead + "targets:\n  - {what: leaves_found, sample: 1, min: 20, source: \"III-C: 21 of 23\"}\n"
                        "  - {what: stem_precision, min: 0.9, source: \"ours\"}\n"));
  ASSERT_EQ(e.targets.size(), 2u);
  EXPECT_EQ(e.targets[0].what, "leaves_found");
  EXPECT_EQ(e.targets[0].sample, 1);
  EXPECT_EQ(e.targets[0].min, 20.0);
  EXPECT_FALSE(e.targets[0].max.has_value());
  EXPECT_EQ(e.targets[1].sample, 0);

  const auto bad = [&](const std::string& body) {
    return message_of([&] { (void)read_experiment(d.write("b.yaml", kHead + "targets:\n  - " + body + "\n")); });
  };
  EXPECT_NE(bad("{what: leaves, sample: 1, min: 1, source: x}").find("'leaves' (known:"), std::string::npos);
  EXPECT_NE(bad("{what: leaves_found, min: 1, source: x}").find("needs a plant"), std::string::npos);
  EXPECT_NE(bad("{what: leaves_found, sample: 3, min: 1, source: x}").find("expected 0 or a plant 1..2"),
            std::string::npos);
  EXPECT_NE(bad("{what: stem_recall, source: x}").find("needs min or max"), std::string::npos);
  EXPECT_NE(bad("{what: stem_recall, min: 0.9}").find("source"), std::string::npos);
  const auto no_pipeline = message_of([&] {
    (void)read_experiment(d.write("c.yaml", "name: t\npreset: maranta-mvs\nmethods: lw.pca_box\ntargets:\n"
                                            "  - {what: stem_recall, min: 0.9, source: x}\n"));
  });
  EXPECT_NE(no_pipeline.find("targets need a pipeline"), std::string::npos) << no_pipeline;
}

TEST(ExperimentTargets, TheReportSaysWhichAreMetWithTheNumbers) {
  ExperimentSpec e;
  e.pipeline = "mvs-ornamentals";
  e.targets = {{"leaves_found", 1, 20.0, std::nullopt, "III-C: 21 of 23"},
               {"leaves_found", 2, 19.0, std::nullopt, "III-C: 20 of 21"},
               {"leaves_found_fraction", 0, 0.9, std::nullopt, "ours"},
               {"stem_precision", 0, 0.9, std::nullopt, "ours"}};
  PipelineResult r;
  r.plants = {plant("p1", 20, 23, 0.95), plant("p2", 13, 21, 0.85)};
  const auto md = internal::targets_section(e, r);
  EXPECT_NE(md.find("**3 of 4 targets not met.**"), std::string::npos) << md;
  EXPECT_NE(md.find("| leaves_found | p1 | >= 20 | 20 of 23 (22 predicted: 20 matched, 1 fragments of a true leaf, 1 "
                    "spurious; 1 merging two or more true leaves; 0 true leaves split) | met | III-C: 21 of 23 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| leaves_found | p2 | >= 19 | 13 of 21 "), std::string::npos) << md;
  EXPECT_NE(md.find("| leaves_found_fraction | all plants | >= 0.9 | 0.750 (33 of 44) | **not met** |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| stem_precision | every plant | >= 0.9 | 0.850 to 0.950; missed by 1 of 2 | **not met** |"),
            std::string::npos)
      << md;

  // A stopped plant is not scored: its target is not met.
  r.plants[0].ok = false;
  r.plants[0].error = "stage 4 (seg.stem_don): too few points";
  r.plants[0].segmentation.reset();
  r.plants[0].listed_leaves = 23;
  e.targets = {{"leaves_found", 1, 20.0, std::nullopt, "x"}, {"leaves_found_fraction", 0, 0.5, std::nullopt, "x"}};
  const auto stopped = internal::targets_section(e, r);
  EXPECT_NE(stopped.find("| leaves_found | p1 | >= 20 | not scored (stopped: stage 4 (seg.stem_don): too few points) "
                         "| **not met** |"),
            std::string::npos)
      << stopped;
  EXPECT_NE(stopped.find("**2 of 2 targets not met.**"), std::string::npos) << stopped;
  // Its 23 true leaves stay in the fraction's denominator.
  EXPECT_NE(stopped.find("| 0.295 (13 of 44) |"), std::string::npos) << stopped;

  // All met; no targets: no section.
  r.plants[0] = plant("p1", 20, 23, 0.95);
  e.targets = {{"stem_recall", 0, 0.9, 1.0, "x"}};
  EXPECT_NE(internal::targets_section(e, r).find("**1 of 1 targets met.**"), std::string::npos);
  e.targets.clear();
  EXPECT_EQ(internal::targets_section(e, r), "");
}
