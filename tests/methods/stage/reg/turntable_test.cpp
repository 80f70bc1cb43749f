// reg.turntable (corn-tof 2.1.3, lettuce-kinect 2.2): turntable scans of a
// constructed asymmetric set of boxes with reported poses off by exactly
// known amounts: the merge keeps the perturbation and reports it exactly
// (zero with exact poses); synth --write-views read back and merged
// reproduces samples/<id>.ply; errors (for reg.icp too).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "datasets/manifest.hpp"
#include "datasets/read.hpp"
#include "datasets/views.hpp"
#include "harness/synth.hpp"
#include "methods/stage/common/point_to_point_icp.hpp"
#include "methods/stage/reg/turntable.hpp"
#include "support/errors.hpp"
#include "support/temp_dir.hpp"
#include "turntable_scans.hpp"

using namespace tb;
using namespace tb::test;

TEST(StageRegistration, ExactPosesMergeExactlyWithZeroResidual) {
  Sample s = boxes_sample(0.0, 0.0);
  const auto r = run("reg.turntable", s);
  std::size_t total = 0;
  for (const auto& v : s.views) total += v.cloud.size();
  EXPECT_EQ(s.cloud.size(), total);
  EXPECT_EQ(r.values.at("views"), 8.0);
  EXPECT_EQ(r.values.at("points"), static_cast<double>(total));
  for (const char* k :
       {"rotation_rms_deg", "rotation_max_deg", "translation_rms", "translation_max", "point_rms", "plant_point_rms"})
    EXPECT_EQ(r.values.at(k), 0.0) << k;
  // Labels travel with the points: view 0's first point is the merge's first.
  ASSERT_TRUE(s.cloud.has_labels());
  EXPECT_EQ(s.cloud.labels.front(), s.views.front().cloud.labels.front());
  EXPECT_TRUE(s.cloud.points.front().isApprox(*s.views.front().true_pose * s.views.front().cloud.points.front()));
}

TEST(StageRegistration, TurntableKeepsThePerturbationAndReportsItExactly) {
  Sample s = boxes_sample(1.0, 0.005);
  const auto r = run("reg.turntable", s);
  // Every reported pose is off by exactly 1 deg and 5 mm (synthetic/sensor_turntable.hpp).
  EXPECT_NEAR(r.values.at("rotation_rms_deg"), 1.0, 1e-9);
  EXPECT_NEAR(r.values.at("rotation_max_deg"), 1.0, 1e-9);
  EXPECT_NEAR(r.values.at("translation_rms"), 0.005, 1e-12);
  EXPECT_NEAR(r.values.at("translation_max"), 0.005, 1e-12);
  // The point RMS against an oracle: each point's displacement.
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& v : s.views)
    for (const auto& p : v.cloud.points) sum += (v.reported_pose * p - *v.true_pose * p).squaredNorm(), ++n;
  EXPECT_NEAR(r.values.at("point_rms"), std::sqrt(sum / static_cast<double>(n)), 1e-12);
  // The plant's own points (the stem and leaf boxes, not the pot box) alone.
  double plant_sum = 0.0;
  std::size_t plant_n = 0, pot_n = 0;
  for (const auto& v : s.views)
    for (std::size_t k = 0; k < v.cloud.size(); ++k) {
      const Vec3& p = v.cloud.points[k];
      if (v.cloud.labels[k] == organ::pot) ++pot_n;
      if (v.cloud.labels[k] != organ::stem && !organ::is_leaf(v.cloud.labels[k])) continue;
      plant_sum += (v.reported_pose * p - *v.true_pose * p).squaredNorm(), ++plant_n;
    }
  ASSERT_GT(plant_n, 0u);
  ASSERT_GT(pot_n, 0u);
  EXPECT_NEAR(r.values.at("plant_point_rms"), std::sqrt(plant_sum / static_cast<double>(plant_n)), 1e-12);
  EXPECT_NE(r.values.at("plant_point_rms"), r.values.at("point_rms"));
  // About 1 deg at ~0.9 m plus 5 mm: 10-25 mm.
  EXPECT_GT(r.values.at("point_rms"), 0.010);
  EXPECT_LT(r.values.at("point_rms"), 0.025);
}

TEST(StageRegistration, NoViewsIsAnErrorNamingTheStage) {
  Sample s;
  s.id = "p1";
  s.cloud.points = {Vec3(0, 0, 0)};
  EXPECT_EQ(message_of([&] { (void)run("reg.turntable", s); }),
            "reg.turntable: sample p1 has no views (a multi-view scan: manifest column `views`, datasets/views.hpp)");
  EXPECT_EQ(message_of([&] { (void)run("reg.icp", s); }),
            "reg.icp: sample p1 has no views (a multi-view scan: manifest column `views`, datasets/views.hpp)");
  Sample b = boxes_sample(0.0, 0.0);
  EXPECT_NE(message_of([&] { (void)run("reg.icp", b, {{"rounds", "0"}}); }).find("rounds"), std::string::npos);
  EXPECT_EQ(message_of([&] { (void)run("reg.turntable", b, {{"crop_z_min", "1"}, {"crop_z_max", "0"}}); }),
            "reg.turntable: crop z range [1, 0] m is empty");
}

TEST(StageRegistration, SynthViewsReadBackMergeToTheSampleCloud) {
  const auto& tmp = tb::test::process_scratch();
  SynthOptions o;
  o.preset = "lettuce-kinect";
  o.count = 1;
  o.seed = 2;
  o.out = tmp.folder("reg_roundtrip");
  o.write_views = true;
  (void)synthesize(o);
  const Dataset ds = read_dataset(o.out);
  const SampleSource* plant = nullptr;
  for (const auto& src : ds.samples)
    if (src.meta.level == Level::Plant) plant = &src;
  ASSERT_NE(plant, nullptr);
  EXPECT_EQ(plant->views, o.out / "views" / "lettuce-kinect_0001");
  Sample s = plant->load();
  ASSERT_EQ(s.views.size(), 18u);
  const PointCloud reference = s.cloud;  // samples/<id>.ply
  // The synthetic presets keep the set-up region (synthetic/presets.cpp).
  const auto r = run("reg.turntable", s, {{"crop_radius", "0.4"}, {"crop_z_min", "-0.01"}, {"crop_z_max", "2"}});
  EXPECT_EQ(r.values.at("rotation_max_deg"), 0.0);
  EXPECT_EQ(r.values.at("translation_max"), 0.0);
  // Points written as float in the camera frame and in the turntable frame:
  // a few float roundings apart; a point right on the crop's border may
  // fall either side.
  ASSERT_NEAR(static_cast<double>(s.cloud.size()), static_cast<double>(reference.size()), 5.0);
  const IcpTarget ref(reference.points);
  std::size_t far = 0;
  for (const auto& p : s.cloud.points) far += ref.nearest(p, 1e-10) < 0;
  EXPECT_LE(far, 5u);
  EXPECT_EQ(s.cloud.has_labels(), reference.has_labels());
  EXPECT_EQ(s.cloud.has_colors(), reference.has_colors());
  if (s.cloud.size() == reference.size()) {
    double worst = 0.0;
    for (std::size_t i = 0; i < s.cloud.size(); ++i) worst = std::max(worst, (s.cloud.points[i] - reference.points[i]).norm());
    EXPECT_LT(worst, 1e-5);
    EXPECT_EQ(s.cloud.labels, reference.labels);
  }
}
