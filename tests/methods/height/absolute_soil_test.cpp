// height.absolute_soil (lettuce-kinect 2.6.1, eq. 8): a hand-sized plant
// and soil with a known answer, MinSoilPoints, errors, and what the
// catalogue entry reports.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "harness/run.hpp"
#include "methods/height/absolute_soil.hpp"
#include "methods/method.hpp"
#include "methods/stage/seg/pot_cone.hpp"
#include "support/errors.hpp"

using namespace tb;
using tb::test::message_of;

TEST(HeightAbsoluteSoil, KnownAnswerOnAConstructedScene) {
  // A plant whose top is at 0.31 m; soil at 0.138, 0.140 and 0.142 m.
  const std::vector<Vec3> plant{{0, 0, 0.142}, {0.01, 0, 0.2}, {0, 0.02, 0.31}, {0.12, 0, 0.09}};
  std::vector<Vec3> soil;
  for (int k = 0; k < 12; ++k) soil.emplace_back(0.001 * k, 0.0, 0.138 + 0.002 * (k % 3));
  const auto as = height_absolute_soil(plant, soil);
  EXPECT_NEAR(as.reference_z, 0.140, 1e-15);
  EXPECT_NEAR(as.height, 0.31 - 0.140, 1e-15);
  EXPECT_EQ(as.reference_points, 12u);
}

TEST(HeightAbsoluteSoil, MinSoilPointsAndErrors) {
  const std::vector<Vec3> plant{{0, 0, 0.3}};
  std::vector<Vec3> soil(9, Vec3(0, 0, 0.14));
  EXPECT_EQ(message_of([&] { (void)height_absolute_soil(plant, soil); }),
            "9 soil points, fewer than MinSoilPoints = 10: no soil height (lettuce-kinect 2.6.1)");
  soil.emplace_back(0, 0, 0.14);
  EXPECT_NEAR(height_absolute_soil(plant, soil).height, 0.16, 1e-15);
  HeightAbsoluteSoilOptions o;
  o.min_soil_points = 11;
  EXPECT_THROW((void)height_absolute_soil(plant, soil, o), Error);
  o.min_soil_points = 0;
  EXPECT_EQ(message_of([&] { (void)height_absolute_soil(plant, soil, o); }),
            "option min_soil_points = 0 is outside its valid range [1, 1000000000]");
  EXPECT_EQ(message_of([&] { (void)height_absolute_soil({}, soil); }), "the plant cloud is empty");
}

// The catalogue entry on a segmented sample: the top, the soil height and
// the soil count in the details; the method's own refusals named by the
// harness.
TEST(HeightAbsoluteSoil, CatalogueEntryDetailsAndMessages) {
  Sample s;
  s.level = Level::Plant;
  s.cloud.points = {{0, 0, 0.142}, {0.01, 0, 0.2}, {0, 0.02, 0.31}};
  s.parts[kPartInPotPlant].points = s.cloud.points;
  for (int k = 0; k < 12; ++k) s.parts[kPartSoil].points.emplace_back(0.001 * k, 0.0, 0.138 + 0.002 * (k % 3));
  const auto& method = builtin_methods().get("height.absolute_soil");
  const Measurement m = method.measure(s, {});
  EXPECT_NEAR(m.values.at(Trait::HeightAbsolute), 0.31 - 0.140, 1e-15);
  EXPECT_DOUBLE_EQ(m.details.at("top_z_m"), 0.31);
  EXPECT_NEAR(m.details.at("soil_z_m"), 0.140, 1e-15);
  EXPECT_EQ(m.details.at("soil_points"), 12.0);
  EXPECT_EQ(m.notes, std::vector<std::string>{"plant and parts from the sample's stages"});
  MethodCall call;
  call.settings = {{"min_soil_points", "13"}};
  EXPECT_EQ(run_one(method, s, call).error,
            "height.absolute_soil: 12 soil points, fewer than MinSoilPoints = 13: no soil height (lettuce-kinect "
            "2.6.1)");
}
