// lettuce-kinect's stages and heights behind the registries: filter.hsi_plant
// and seg.pot_cone set the sample's cloud and parts (attributes travel with
// the points), refuse what they cannot use, and the height methods give the
// same numbers from a pipeline's parts as from a plain scene scan, on which
// they run the stages themselves and say so.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "methods/height/lettuce_height.hpp"
#include "methods/method.hpp"
#include "methods/stage.hpp"
#include "methods/stage/filter/hsi_plant.hpp"
#include "methods/stage/seg/pot_cone.hpp"
#include "support/errors.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"

using namespace tb;
using tb::test::message_of;

namespace tb::test {
const SyntheticSample& lettuce_scan(int index);  // stage_hsi_test.cpp
}

namespace {

constexpr double kPi = std::numbers::pi;

// A coloured, labelled pot scene: grey cone wall (outer radius 0.06 m at
// z = 0, 0.085 m at 0.17 m), brown soil at 0.14 m, a green plant whose top
// is at 0.25 m and whose in-pot bottom is at 0.146 m (beyond the colour
// smoothing's 4 mm from the soil, so that no colour mixes).
Sample constructed_scene() {
  Sample s;
  s.id = "constructed";
  s.level = Level::Plant;
  auto add = [&](const Vec3& p, Rgb c, int label) {
    s.cloud.points.push_back(p);
    s.cloud.colors.push_back(c);
    s.cloud.labels.push_back(label);
  };
  for (int k = 0; k <= 85; ++k)
    for (int a = 0; a < 180; ++a) {
      const double z = 0.002 * k, r = 0.06 + 0.025 / 0.17 * z, th = 2 * kPi * a / 180;
      add(Vec3(r * std::cos(th), r * std::sin(th), z), {40, 40, 42}, organ::pot);
    }
  for (int j = 0; j <= 30; ++j)
    for (int a = 0; a < 60; ++a) {
      const double r = 0.002 * j, th = 2 * kPi * a / 60;
      add(Vec3(r * std::cos(th), r * std::sin(th), 0.14), {95, 70, 45}, organ::soil);
    }
  for (int k = 0; k <= 104; ++k) add(Vec3(0.002, 0.0, 0.146 + 0.001 * k), {70, 140, 50}, organ::leaf(1));
  for (int a = 0; a < 36; ++a)
    add(Vec3(0.12 * std::cos(a * kPi / 18), 0.12 * std::sin(a * kPi / 18), 0.09), {70, 140, 50}, organ::leaf(2));
  return s;
}

Sample scan_sample(const SyntheticSample& syn) {
  Sample s;
  s.id = syn.id;
  s.level = Level::Plant;
  s.cloud = syn.scan;
  for (auto [t, v] : syn.model.truth) s.truth[t] = v;
  return s;
}

}  // namespace

TEST(StagesLettuce, RegisteredAndCited) {
  for (const char* id : {"filter.hsi_plant", "seg.pot_cone"}) {
    const Stage* s = builtin_stages().find(id);
    ASSERT_NE(s, nullptr) << id;
    EXPECT_EQ(s->citation.paper, "lettuce-kinect");
    EXPECT_TRUE(s->deterministic);
    for (const auto& o : s->options) EXPECT_FALSE(o.source.empty()) << id << "." << o.key;
  }
  EXPECT_EQ(builtin_stages().get("seg.pot_cone").options.size(), 10u);
  const auto& reg = builtin_methods();
  for (auto [id, trait] : {std::pair{"height.relative", Trait::HeightRelative},
                           std::pair{"height.absolute_soil", Trait::HeightAbsolute},
                           std::pair{"height.absolute_plant_bottom", Trait::HeightAbsolute}}) {
    const Method* m = reg.find(id);
    ASSERT_NE(m, nullptr) << id;
    EXPECT_EQ(m->level, Level::Plant);
    EXPECT_EQ(m->traits, std::vector<Trait>{trait});
    EXPECT_EQ(m->citation.paper, "lettuce-kinect");
    EXPECT_TRUE(m->deterministic);
  }
  EXPECT_EQ(reg.get("height.absolute_soil").options.at(0).key, "min_soil_points");
  EXPECT_EQ(reg.get("height.absolute_soil").options.at(0).default_value, 10.0);
}

TEST(StagesLettuce, StagesSetCloudAndPartsOnAConstructedScene) {
  Sample s = constructed_scene();
  const std::size_t wall = 86 * 180, soil = 31 * 60, plant = 105 + 36;
  ASSERT_EQ(s.cloud.size(), wall + soil + plant);
  const auto hsi = apply_stage(builtin_stages().get("filter.hsi_plant"), s, {});
  EXPECT_EQ(s.cloud.size(), plant);
  EXPECT_EQ(s.parts.at(kPartNonPlant).size(), wall + soil);
  EXPECT_EQ(s.parts.at(kPartHsiAmbiguous).size(), 0u);
  EXPECT_EQ(hsi.values.at("plant_points"), double(plant));
  for (int l : s.cloud.labels) EXPECT_TRUE(organ::is_leaf(l));
  ASSERT_EQ(s.parts.at(kPartNonPlant).colors.size(), wall + soil);  // attributes travel

  const auto cone = apply_stage(builtin_stages().get("seg.pot_cone"), s, {});
  EXPECT_NEAR(cone.values.at("apex_z"), -0.408, 1e-10);
  EXPECT_NEAR(cone.values.at("r1"), 0.06 + 0.025 / 0.17 * 0.035, 1e-12);
  EXPECT_EQ(s.cloud.size(), plant);  // seg.pot_cone leaves the cloud
  // Soil inside 0.9 R(0.14) = 0.0725 m: rings out to 0.060 m, all of them.
  EXPECT_EQ(s.parts.at(kPartSoil).size(), soil);
  for (int l : s.parts.at(kPartSoil).labels) EXPECT_EQ(l, organ::soil);
  EXPECT_EQ(s.parts.at(kPartInPotPlant).size(), 105u);  // the hanging leaf is outside
  EXPECT_EQ(s.parts.at(kPartPot).size(), 12u * 180u);
  ASSERT_FALSE(cone.notes.empty());
  EXPECT_NE(cone.notes[0].find("apex z = -0.4080 m"), std::string::npos) << cone.notes[0];

  const auto& reg = builtin_methods();
  EXPECT_NEAR(reg.get("height.relative").measure(s, {}).values.at(Trait::HeightRelative), 0.25, 1e-12);
  EXPECT_NEAR(reg.get("height.absolute_soil").measure(s, {}).values.at(Trait::HeightAbsolute), 0.25 - 0.14, 1e-12);
  EXPECT_NEAR(reg.get("height.absolute_plant_bottom").measure(s, {}).values.at(Trait::HeightAbsolute), 0.25 - 0.146,
              1e-12);
  // The plain scene: the methods run the stages and say so.
  const Sample plain = constructed_scene();
  const Measurement m = reg.get("height.absolute_soil").measure(plain, {});
  EXPECT_NEAR(m.values.at(Trait::HeightAbsolute), 0.11, 1e-12);
  ASSERT_GE(m.notes.size(), 3u);
  EXPECT_EQ(m.notes[0], "no filter.hsi_plant parts: ran filter.hsi_plant with its defaults");
}

TEST(StagesLettuce, RefusalsNameTheStageOrMethodAndTheValue) {
  Sample s = constructed_scene();
  EXPECT_EQ(message_of([&] { (void)apply_stage(builtin_stages().get("seg.pot_cone"), s, {}); }),
            "seg.pot_cone: the sample has no 'non_plant' part: run filter.hsi_plant first");
  StageCall bad;
  bad.settings = {{"shrink", "2"}};
  EXPECT_NE(message_of([&] { (void)apply_stage(builtin_stages().get("seg.pot_cone"), s, bad); }).find("shrink"),
            std::string::npos);
  Sample tilted = s;
  tilted.frame.up = Vec3::UnitY();
  (void)apply_stage(builtin_stages().get("filter.hsi_plant"), tilted, {});
  EXPECT_NE(message_of([&] { (void)apply_stage(builtin_stages().get("seg.pot_cone"), tilted, {}); })
                .find("seg.pot_cone: needs the turntable frame"),
            std::string::npos);

  const auto& reg = builtin_methods();
  // Too few soil points: no value (MinSoilPoints).
  Sample few = s;
  (void)apply_stage(builtin_stages().get("filter.hsi_plant"), few, {});
  (void)apply_stage(builtin_stages().get("seg.pot_cone"), few, {});
  few.parts.at(kPartSoil).points.resize(5);
  EXPECT_EQ(message_of([&] { (void)reg.get("height.absolute_soil").measure(few, {}); }),
            "height.absolute_soil: 5 soil points, fewer than MinSoilPoints = 10: no soil height (lettuce-kinect 2.6.1)");
  MethodCall one;
  one.settings = {{"min_soil_points", "5"}};
  EXPECT_NEAR(reg.get("height.absolute_soil").measure(few, one).values.at(Trait::HeightAbsolute), 0.11, 1e-12);
  // No colours, no parts: height.relative takes the cloud, the others cannot.
  Sample grey = constructed_scene();
  grey.cloud.colors.clear();
  const auto rel = reg.get("height.relative").measure(grey, {});
  EXPECT_NEAR(rel.values.at(Trait::HeightRelative), 0.25, 1e-12);
  EXPECT_EQ(rel.notes.at(0), "no parts and no colours: the whole cloud taken as the plant");
  EXPECT_EQ(message_of([&] { (void)reg.get("height.absolute_plant_bottom").measure(grey, {}); }),
            "height.absolute_plant_bottom: the sample has no 'soil' and 'in_pot_plant' parts and its cloud no colours, "
            "so filter.hsi_plant cannot separate the plant from the pot and soil");
  // A stage failing inside a method: the method's id first.
  Sample plant_only;
  plant_only.cloud.points = {Vec3(0, 0, 0.2)};
  plant_only.cloud.colors = {Rgb{70, 140, 50}};
  EXPECT_EQ(message_of([&] { (void)reg.get("height.absolute_soil").measure(plant_only, {}); }),
            "height.absolute_soil: running seg.pot_cone on the scan: seg.pot_cone: C1 (non-plant points with z in "
            "[0.029, 0.041] m) holds 0 points, fewer than min_circle_points = 10: no pot wall there?");
  MethodCall unknown;
  unknown.settings = {{"radius", "1"}};
  EXPECT_NE(message_of([&] { (void)reg.get("height.relative").measure(s, unknown); }).find("unknown option 'radius'"),
            std::string::npos);
}

// The chain on a synthetic lettuce-kinect scan (day 49): the registered
// stages then the methods, the same numbers as the pure functions, and the
// same again from the plain scan.
TEST(StagesLettuce, PipelineOnASyntheticLettuceScan) {
  const auto& syn = tb::test::lettuce_scan(3);
  Sample s = scan_sample(syn);
  const std::size_t scan_points = s.cloud.size();
  (void)apply_stage(builtin_stages().get("filter.hsi_plant"), s, {});
  (void)apply_stage(builtin_stages().get("seg.pot_cone"), s, {});
  EXPECT_LT(s.cloud.size(), scan_points);
  for (const char* p : {kPartNonPlant, kPartSoil, kPartInPotPlant, kPartPot}) EXPECT_FALSE(s.parts.at(p).empty()) << p;

  const HsiSplit split = hsi_plant_split(syn.scan);
  const PointCloud non_plant = syn.scan.subset(split.non_plant), plant = syn.scan.subset(split.plant);
  const PotSegmentation seg = segment_pot_cone(non_plant.points, plant.points);
  const PointCloud soil = non_plant.subset(seg.soil), in_pot = plant.subset(seg.in_pot_plant);

  const auto& reg = builtin_methods();
  const Sample plain = scan_sample(syn);
  for (const char* id : {"height.relative", "height.absolute_soil", "height.absolute_plant_bottom"}) {
    const Method& m = reg.get(id);
    const Trait t = m.traits.at(0);
    const Measurement from_parts = m.measure(s, {});
    const Measurement from_scan = m.measure(plain, {});
    const double expected = std::string(id) == "height.relative"        ? height_relative(plant.points).height
                            : std::string(id) == "height.absolute_soil" ? height_absolute_soil(plant.points, soil.points).height
                                                                        : height_absolute_plant_bottom(plant.points, in_pot.points).height;
    EXPECT_EQ(from_parts.values.at(t), expected) << id;
    EXPECT_EQ(from_scan.values.at(t), expected) << id;
    EXPECT_EQ(from_parts.notes.at(0), "plant and parts from the sample's stages") << id;
    EXPECT_EQ(from_scan.notes.at(0), "no filter.hsi_plant parts: ran filter.hsi_plant with its defaults") << id;
    // Measured on this scan: -0.5 mm (relative), -2.4 mm (soil), -0.9 mm
    // (plant bottom); see height_lettuce_test.cpp for the spread.
    EXPECT_NEAR(from_parts.values.at(t), s.truth.at(t), 0.003) << id;
  }
}
