// reg.icp (corn-tof 2.1.4): turntable scans of a constructed asymmetric set
// of boxes and of a synthetic lettuce, with reported poses off by exactly
// known amounts: ICP removes most of the perturbation, the sequential
// scheme keeps view 0 and drifts, a limited correction stays within r and t,
// and the result is deterministic.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "core/random.hpp"
#include "methods/stage/reg/icp.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/plant.hpp"
#include "turntable_scans.hpp"

using namespace tb;
using namespace tb::test;

TEST(StageRegistration, StagesAreRegisteredWithTheirPapers) {
  const auto& t = builtin_stages().get("reg.turntable");
  EXPECT_EQ(t.citation.paper, "corn-tof");
  const auto& icp = builtin_stages().get("reg.icp");
  EXPECT_EQ(icp.citation.paper, "corn-tof");
  std::map<std::string, double> defaults;
  for (const auto& o : icp.options) defaults[o.key] = o.default_value;
  EXPECT_EQ(defaults.at("max_iterations"), 100);          // m
  EXPECT_EQ(defaults.at("rotation_epsilon_deg"), 0.256);  // r
  EXPECT_EQ(defaults.at("translation_epsilon"), 0.0003);  // t
}

TEST(StageRegistration, IcpReducesThePerturbationOfBoxes) {
  // Each view against all the others (sequential = false, ours).
  // Point-to-point ICP on depth-grid samples of planar faces converges
  // slowly: with the paper's epsilons (an update below 0.256 deg and 0.3 mm
  // ends a view's ICP) three rounds remove about a quarter of the points'
  // displacement (measured: 12.9 -> 9.7 mm); finer epsilons and six rounds
  // about half (12.9 -> 6.9 mm). PCL's ICP gives the same pair results
  // (OurIcpAgreesWithPclOnAViewPair).
  Sample s = boxes_sample(1.0, 0.005);
  Sample fine = s;
  const auto r = run("reg.icp", s, {{"sequential", "false"}});
  EXPECT_NEAR(r.values.at("rotation_rms_deg_before"), 1.0, 1e-9);
  EXPECT_NEAR(r.values.at("translation_rms_before"), 0.005, 1e-12);
  EXPECT_NEAR(r.values.at("point_rms_before"), 0.0129, 0.0005);
  EXPECT_LT(r.values.at("point_rms"), 0.85 * r.values.at("point_rms_before"));
  EXPECT_LT(r.values.at("pair_rms"), 0.004);
  EXPECT_EQ(r.values.at("unregistered_views"), 0.0);
  const auto f = run("reg.icp", fine,
                     {{"sequential", "false"}, {"rotation_epsilon_deg", "0.01"}, {"translation_epsilon", "0.00001"},
                      {"rounds", "6"}});
  EXPECT_LT(f.values.at("point_rms"), 0.6 * f.values.at("point_rms_before"));
  // The refined poses are kept in the views, and the merge used them.
  for (std::size_t v = 0; v < s.views.size(); ++v)
    EXPECT_TRUE(s.cloud.points.empty() || !s.views[v].reported_pose.isApprox(*s.views[v].true_pose, 1e-12));
  EXPECT_TRUE(s.cloud.points.front().isApprox(s.views[0].reported_pose * s.views[0].cloud.points.front(), 1e-12));
}

// corn-tof 2.1.4's scheme (the default): view 0 is the first target and
// keeps its reported pose exactly; each later view is aligned to the views
// before it. Measured on the boxes (1 deg, 5 mm per view): point RMS 12.9
// -> 12.4 mm, pair RMS 4.6 mm, but the rotation RMS grows from 1.0 to 3.1
// deg: early views, aligned to little overlap, turn about the table's axis
// and every later view follows them (the all-others scheme: 12.9 -> 9.7 mm,
// IcpReducesThePerturbationOfBoxes).

TEST(StageRegistration, SequentialIcpKeepsViewZeroAndAlignsTheRest) {
  Sample s = boxes_sample(1.0, 0.005);
  const Eigen::Isometry3d first = s.views[0].reported_pose;
  const auto r = run("reg.icp", s);
  std::printf("[registration] sequential ICP on boxes: point RMS %.2f -> %.2f mm, rotation RMS %.3f -> %.3f deg, "
              "pair RMS %.2f mm\n",
              1e3 * r.values.at("point_rms_before"), 1e3 * r.values.at("point_rms"),
              r.values.at("rotation_rms_deg_before"), r.values.at("rotation_rms_deg"), 1e3 * r.values.at("pair_rms"));
  EXPECT_EQ(r.values.at("sequential"), 1.0);
  EXPECT_EQ(r.values.at("rounds"), 1.0);
  EXPECT_TRUE(s.views[0].reported_pose.isApprox(first, 0.0));
  for (std::size_t v = 1; v < s.views.size(); ++v) EXPECT_FALSE(s.views[v].reported_pose.isApprox(first, 1e-9)) << v;
  EXPECT_LT(r.values.at("point_rms"), r.values.at("point_rms_before"));
  EXPECT_LT(r.values.at("pair_rms"), 0.5 * r.values.at("point_rms_before"));  // the views agree with each other
  EXPECT_GT(r.values.at("rotation_rms_deg"), r.values.at("rotation_rms_deg_before"));  // the drift (finding)
  EXPECT_EQ(r.values.at("unregistered_views"), 0.0);
}

// limit_correction (corn-tof's "ICP will not rotate the source point cloud
// by an angle more than r", read literally): every view's correction stays
// within r = 0.256 deg and t = 0.3 mm, so the sequential scheme cannot
// drift beyond the reported error plus r.

TEST(StageRegistration, LimitedCorrectionStaysWithinRAndT) {
  for (const char* sequential : {"true", "false"}) {
    Sample s = boxes_sample(1.0, 0.005);
    std::vector<Eigen::Isometry3d> before;
    for (const auto& v : s.views) before.push_back(v.reported_pose);
    const auto r = run("reg.icp", s, {{"sequential", sequential}, {"limit_correction", "true"}, {"rounds", "1"}});
    for (std::size_t v = 0; v < s.views.size(); ++v) {
      const Eigen::Isometry3d c = s.views[v].reported_pose * before[v].inverse();
      EXPECT_LE(angle_deg(c.linear()), 0.256 + 1e-9) << sequential << " " << v;
      EXPECT_LE(c.translation().norm(), 0.0003 + 1e-12) << sequential << " " << v;
    }
    EXPECT_LE(r.values.at("rotation_max_deg"), 1.0 + 0.256 + 1e-9) << sequential;
    std::printf("[registration] limited correction, sequential %s: rotation RMS %.3f -> %.3f deg, point RMS %.2f -> "
                "%.2f mm\n",
                sequential, r.values.at("rotation_rms_deg_before"), r.values.at("rotation_rms_deg"),
                1e3 * r.values.at("point_rms_before"), 1e3 * r.values.at("point_rms"));
  }
}

TEST(StageRegistration, IcpIsDeterministic) {
  Sample a = boxes_sample(1.0, 0.005), b = boxes_sample(1.0, 0.005);
  (void)run("reg.icp", a);
  (void)run("reg.icp", b);
  for (std::size_t v = 0; v < a.views.size(); ++v)
    EXPECT_TRUE(a.views[v].reported_pose.isApprox(b.views[v].reported_pose, 0.0)) << v;
  EXPECT_EQ(a.cloud.points, b.cloud.points);
}

TEST(StageRegistration, IcpOnASyntheticLettuce) {
  Rng rng(3);
  PlantDraw draw;
  draw.kind = PlantKind::Lettuce;
  draw.day = 42;
  PlantSpec spec = random_plant_spec(draw, rng);
  const PlantModel plant = build_plant(spec);
  TurntableRig rig = find_preset("lettuce-kinect").rig;
  rig.camera.intrinsics = PinholeIntrinsics::from_fov(256, 212, 70.6, 60.0);
  TurntableOptions o;
  o.seed = 8;
  o.pose_rotation_error_deg = 1.0;
  o.pose_translation_error = 0.005;
  o.merge = false;
  Sample s = sample_from(scan_turntable(plant.scene, rig, o), "lettuce");
  Sample t = s;
  const auto before = run("reg.turntable", t, {{"crop_radius", "0.4"}, {"crop_z_min", "-0.01"}, {"crop_z_max", "2"}});
  const auto r = run("reg.icp", s,
                     {{"sequential", "false"}, {"crop_radius", "0.4"}, {"crop_z_min", "-0.01"}, {"crop_z_max", "2"}});
  // Each view against all the others (ours).
  // Measured: point RMS 12.9 -> 11.5 mm, rotation RMS 1.0 -> 0.85 deg with
  // the paper's epsilons (translucent leaves' deep returns and the
  // symmetric pot and table weigh against it; see the boxes above).
  EXPECT_NEAR(r.values.at("rotation_rms_deg_before"), 1.0, 1e-9);
  EXPECT_NEAR(r.values.at("point_rms_before"), before.values.at("point_rms"), 1e-12);
  EXPECT_LT(r.values.at("rotation_rms_deg"), 0.95);
  EXPECT_LT(r.values.at("point_rms"), 0.95 * r.values.at("point_rms_before"));
}
