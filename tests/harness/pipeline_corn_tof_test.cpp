// The corn-tof pipeline end to end (harness/pipelines/corn-tof.yaml) on the
// seeded corn-tof-v3 plants of the experiment corn-tof-pipeline (seed 1)
// from their 72 raw SR4000 views: the paper's one-by-one ICP (corn-tof
// 2.1.4) must not drift, and the leaf cut must find the leaves. All 72 views
// (the drift this guards against grows with the number of views:
// results/corn-tof-pipeline/ABLATION.md); plant 1 from exact poses, plants
// 1-2 from perturbed ones; about 35 s CPU.
//
// What the tolerances come from (measured, ABLATION.md): with a 2 cm
// correspondence distance the one-by-one ICP drifted, from exact poses, to
// 7.7 deg rotation RMS and 141 mm point RMS (plant 1), because the
// camera-fixed mixed pixels at the pot's silhouette of consecutive views
// (7 mm apart in the turntable frame) were paired; at the pipeline's 7 mm it
// stays at 0.08 deg and 1.5 mm. From poses off by 0.5 deg and 2 mm it ended
// at 7.6 / 6.0 deg and 139 / 113 mm (rough alignment 14.1 / 13.4 mm); at
// 7 mm at 0.76 / 0.95 deg and 13.5 / 17.6 mm: it no longer drifts but does
// not remove the perturbation either (plant 2 ends worse than its rough
// alignment), so the bounds below are on drift, not on a correction. They
// hold for plants 1-2 only: on the experiment's plants 3-5 the one-by-one
// ICP at 7 mm still turns the views by 1.0-1.6 deg RMS and ends at 1.4-2.1
// times the rough alignment's point RMS (ABLATION.md, "What remains").
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "datasets/manifest.hpp"
#include "harness/pipeline.hpp"
#include "harness/synth.hpp"
#include "support/temp_dir.hpp"

using namespace tb;

namespace {

struct CornTofRun {
  PipelineResult result;
};

// The first `plants` plants of corn-tof-v3 (seed 1) with their views, the reported poses off by
// `deg` and `m`, through the built-in corn-tof pipeline at its defaults.
CornTofRun run_corn_tof(const test::TempDir& dir, int plants, double deg, double m) {
  SynthOptions s;
  s.preset = "corn-tof-v3";
  s.count = plants;
  s.seed = 1;
  s.out = dir.path() / "data";
  s.write_views = true;
  s.jobs = 1;
  s.pose_rotation_error_deg = deg;
  s.pose_translation_error = m;
  (void)synthesize(s);
  CornTofRun r;
  PipelineOptions o;
  o.jobs = 1;
  const Dataset data = read_dataset(s.out);
  r.result = run_pipeline(find_pipeline("corn-tof"), data, o);
  return r;
}

// The step `stage` of plant `plant`.
const StageRecord& step(const CornTofRun& r, const std::string& plant, const std::string& stage) {
  for (const auto& st : r.result.stages)
    if (st.plant_id == plant && st.stage == stage) return st;
  ADD_FAILURE() << plant << " has no step " << stage;
  static const StageRecord none;
  return none;
}

void print(const char* what, const CornTofRun& r, std::size_t plant) {
  const auto& p = r.result.plants.at(plant);
  const auto& v = step(r, p.plant_id, "reg.icp").report.values;
  const auto& seg = *p.segmentation;
  std::printf("[corn-tof] %s, %s: ICP rotation RMS %.3f deg (max %.3f), point RMS %.2f -> %.2f mm, leaves %zu/%zu, "
              "predicted %zu, stem precision %.3f recall %.3f\n",
              what, p.plant_id.c_str(), v.at("rotation_rms_deg"), v.at("rotation_max_deg"),
              1e3 * v.at("point_rms_before"), 1e3 * v.at("point_rms"), seg.leaves_found, seg.leaves_true,
              seg.leaves_predicted, seg.stem_precision, seg.stem_recall);
}

}  // namespace

TEST(PipelineCornTof, OneByOneIcpDoesNotDriftFromExactPoses) {
  const test::TempDir dir;
  const CornTofRun r = run_corn_tof(dir, 1, 0.0, 0.0);
  ASSERT_EQ(r.result.plants.size(), 1u);
  const auto& p = r.result.plants[0];
  ASSERT_TRUE(p.ok) << p.error;
  ASSERT_TRUE(p.segmentation.has_value());
  print("exact poses", r, 0);
  const auto& icp = step(r, p.plant_id, "reg.icp");
  ASSERT_TRUE(icp.ok) << icp.error;
  const auto& v = icp.report.values;
  EXPECT_EQ(v.at("sequential"), 1.0);  // corn-tof 2.1.4's scheme is the default
  EXPECT_EQ(v.at("point_rms_before"), 0.0);
  // Exact poses: a correct ICP has (almost) nothing to do. Bounds: the
  // experiment's perturbation (0.5 deg), and 3 mm, twice the measured
  // 1.5 mm (the drift was 7.7 deg and 141 mm).
  EXPECT_LT(v.at("rotation_rms_deg"), 0.5);
  EXPECT_LT(v.at("point_rms"), 0.003);
  // Of the 5 true leaves 4 are found (4 with the registration off too: the
  // leaf cut loses one on these SR4000 views).
  EXPECT_EQ(p.segmentation->leaves_true, 5u);
  EXPECT_GE(p.segmentation->leaves_found, 4u);
}

TEST(PipelineCornTof, OneByOneIcpDoesNotDriftFromPerturbedPoses) {
  const test::TempDir dir;
  const CornTofRun r = run_corn_tof(dir, 2, 0.5, 0.002);
  ASSERT_EQ(r.result.plants.size(), 2u);
  const std::size_t leaves_true[2] = {5, 4};
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& p = r.result.plants[k];
    SCOPED_TRACE(p.plant_id);
    ASSERT_TRUE(p.ok) << p.error;
    ASSERT_TRUE(p.segmentation.has_value());
    print("poses off by 0.5 deg, 2 mm", r, k);
    const auto& t = step(r, p.plant_id, "reg.turntable").report.values;
    EXPECT_NEAR(t.at("rotation_rms_deg"), 0.5, 1e-9);
    EXPECT_NEAR(t.at("translation_rms"), 0.002, 1e-12);
    const auto& v = step(r, p.plant_id, "reg.icp").report.values;
    EXPECT_EQ(v.at("sequential"), 1.0);
    // No drift: the rotation RMS within three times the perturbation
    // (measured 0.76 / 0.95 deg; the drift was 7.6 / 6.0) and the point RMS
    // within 1.5 times the rough alignment's (measured 0.96 / 1.31; the drift
    // was 9.9 / 8.5 times).
    EXPECT_LT(v.at("rotation_rms_deg"), 1.5);
    EXPECT_LT(v.at("point_rms"), 1.5 * v.at("point_rms_before"));
    // Leaves: 4 of 5 and 4 of 4 are found (3 of 4 on plant 2 before).
    EXPECT_EQ(p.segmentation->leaves_true, leaves_true[k]);
    EXPECT_GE(p.segmentation->leaves_found, 4u);
  }
}
