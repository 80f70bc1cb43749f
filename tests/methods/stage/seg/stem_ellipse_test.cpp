// seg.stem_ellipse (corn-kinect, "(1) Ellipse fitting of corn stalk"): an
// exact elliptic stalk with a leaf leaving it and a drooping leaf tip at
// the section's height: the stem part is exactly the stalk, the fitted axes
// are the stalk's, the tip stays out of the fit only with the section
// radius; height.extent still sees the whole plant; errors; synthetic
// corn-kinect plants (Kinect v2 scans, plant points by their true labels):
// stem point precision and recall, measured and bounded loosely.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "methods/method.hpp"
#include "methods/stage.hpp"
#include "methods/stage/seg/stem_ellipse.hpp"
#include "support/corn_plants.hpp"
#include "support/errors.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

// Stalk 24 x 18 mm (semi-axes 12, 9 mm), 0.3 m tall; a leaf leaving it at
// z = 0.15 m toward +x (from 2 cm out); a drooping tip patch 0.2 m out at
// the section's height (z 0.015-0.025 m).
PointCloud constructed_plant(std::size_t& stalk_points) {
  PointCloud c;
  for (const auto& p : tb::test::elliptic_cylinder(0.012, 0.009, 0.3, {0.002, -0.001}, 0.0, 0.3, 0.002, 60))
    c.points.push_back(p), c.labels.push_back(organ::stem);
  stalk_points = c.size();
  for (double x = 0.02; x <= 0.3; x += 0.002)
    for (double y = -0.02; y <= 0.02; y += 0.002)
      c.points.emplace_back(x, y, 0.15 + 0.3 * (x - 0.02)), c.labels.push_back(organ::leaf(1));
  for (double x = 0.19; x <= 0.21; x += 0.002)
    for (double z = 0.015; z <= 0.025; z += 0.001)
      c.points.emplace_back(x, 0.0, z), c.labels.push_back(organ::leaf(2));
  return c;
}

}  // namespace

TEST(StageStemEllipse, ExactStalkIsTheStemPart) {
  std::size_t stalk = 0;
  Sample s;
  s.level = Level::Plant;
  s.cloud = constructed_plant(stalk);
  const std::size_t n = s.cloud.size();
  StageCall call;
  call.seed = 3;
  const auto report = apply_stage(builtin_stages().get("seg.stem_ellipse"), s, call);
  for (const auto& note : report.notes) std::printf("[stem_ellipse] %s\n", note.c_str());
  const auto& stem = s.parts.at(kPartStem);
  ASSERT_EQ(stem.size(), stalk);
  for (int l : stem.labels) EXPECT_EQ(l, organ::stem);
  EXPECT_EQ(s.cloud.size(), n - stalk);
  for (int l : s.cloud.labels) EXPECT_NE(l, organ::stem);
  // Six exact points on the ellipse give its conic exactly.
  EXPECT_NEAR(report.values.at("major_axis"), 0.024, 1e-9);
  EXPECT_NEAR(report.values.at("minor_axis"), 0.018, 1e-9);
  // The stem part is what stem.ransac_ellipse then measures.
  MethodCall mc;
  mc.seed = 3;
  const auto axes = builtin_methods().get("stem.ransac_ellipse").measure(s, mc);
  EXPECT_NEAR(axes.values.at(Trait::StemMajorAxis), 0.024, 1e-9);
  // height.extent: the plant is the leaves left in the cloud and the stem
  // part (the stalk's foot at z = 0, the leaf's top at 0.15 + 0.3 x 0.28).
  const auto& extent = builtin_methods().get("height.extent");
  EXPECT_NEAR(extent.measure(s, {}).values.at(Trait::HeightExtent), 0.3, 1e-9);
  MethodCall without;
  without.settings = {{"with_stem", "false"}};
  EXPECT_NEAR(extent.measure(s, without).values.at(Trait::HeightExtent), 0.15 + 0.3 * 0.28 - 0.015, 1e-3);
}

TEST(StageStemEllipse, SectionRadiusKeepsTheDroopingTipOutOfTheFit) {
  std::size_t stalk = 0;
  const PointCloud c = constructed_plant(stalk);
  StemEllipseOptions o;
  const auto near = stem_ellipse_segmentation(c.points, o, 3);
  o.section_radius = 0.0;
  const auto all = stem_ellipse_segmentation(c.points, o, 3);
  std::printf("[stem_ellipse] section of %zu points within 0.05 m of z, %zu without the limit; axes %.2f x %.2f mm "
              "without it\n",
              near.fit.section_points, all.fit.section_points, 1e3 * all.fit.ellipse.major, 1e3 * all.fit.ellipse.minor);
  // The tip's points within 5 mm of z = 0.02 m are in the unlimited section only.
  std::size_t tip = 0;
  for (std::size_t i = 0; i < c.size(); ++i) tip += c.labels[i] == organ::leaf(2) && std::abs(c.points[i].z() - 0.02) <= 0.005;
  EXPECT_GT(tip, 50u);
  EXPECT_EQ(all.fit.section_points, near.fit.section_points + tip);
  EXPECT_EQ(near.fit.section_points, 300u);  // 5 rings of 60 stalk points
}

TEST(StageStemEllipse, Errors) {
  const auto& stage = builtin_stages().get("seg.stem_ellipse");
  Sample s;
  s.cloud.points = {Vec3(0, 0, 0), Vec3(0.001, 0, 0), Vec3(0, 0.001, 0)};
  EXPECT_EQ(message_of([&] { (void)apply_stage(stage, s, {}); }),
            "seg.stem_ellipse: 0 points within 0.005 m of z = 0.0200 m (0.02 m above the lowest point) and 0.05 m of "
            "the z axis, an ellipse fit needs 6");
  Sample empty;
  EXPECT_EQ(message_of([&] { (void)apply_stage(stage, empty, {}); }), "seg.stem_ellipse: the plant cloud is empty");
  StemEllipseOptions o;
  o.section_radius = -1;
  EXPECT_EQ(message_of([&] { (void)stem_ellipse_segmentation(s.cloud.points, o, 1); }),
            "option section_radius = -1 is outside its valid range [0, 10]");
  StageCall call;
  call.settings = {{"inlier_distance", "0"}};
  EXPECT_NE(message_of([&] { (void)apply_stage(stage, s, call); }).find("inlier_distance"), std::string::npos);
}

// corn-kinect's plants scanned by the Kinect v2 (10 views), plant points by
// their true labels: stem precision and recall of the stage's stem part.
// Measured; bounded loosely (the stem part takes every point inside the
// ellipse at every height, leaf bases wrapped round the stalk included).
TEST(StageStemEllipse, SyntheticCornKinectPlants) {
  for (int index = 0; index < 3; ++index) {
    const auto& p = tb::test::corn_plant("corn-kinect", index, SensorKind::KinectV2, 2e5);
    const auto r = stem_ellipse_segmentation(p.plant.points, {}, 5);
    std::size_t true_stem = 0, hit = 0;
    for (int l : p.plant.labels) true_stem += l == organ::stem;
    for (auto i : r.stem) hit += p.plant.labels[i] == organ::stem;
    const double precision = r.stem.empty() ? 0.0 : static_cast<double>(hit) / static_cast<double>(r.stem.size());
    const double recall = static_cast<double>(hit) / static_cast<double>(true_stem);
    const double tm = p.sample.model.truth.at(Trait::StemMajorAxis), tn = p.sample.model.truth.at(Trait::StemMinorAxis);
    std::printf("[stem_ellipse] %s: %zu stem points, precision %.3f, recall %.3f; ellipse %.1f x %.1f mm (true %.1f x "
                "%.1f) from %zu section points\n",
                p.sample.id.c_str(), r.stem.size(), precision, recall, 1e3 * r.fit.ellipse.major,
                1e3 * r.fit.ellipse.minor, 1e3 * tm, 1e3 * tn, r.fit.section_points);
    EXPECT_GT(recall, 0.3) << p.sample.id;
    EXPECT_GT(precision, 0.3) << p.sample.id;
  }
}
