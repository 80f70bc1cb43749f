// height.absolute_plant_bottom (lettuce-kinect 2.6.1, eq. 9): a hand-sized
// plant with a known in-pot bottom, errors, and what the catalogue entry
// reports.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "harness/run.hpp"
#include "methods/height/absolute_plant_bottom.hpp"
#include "methods/method.hpp"
#include "methods/stage/seg/pot_cone.hpp"
#include "support/errors.hpp"

using namespace tb;
using tb::test::message_of;

TEST(HeightAbsolutePlantBottom, KnownAnswerOnAConstructedScene) {
  // A plant whose top is at 0.31 m, outer leaves hanging to 0.09 m outside
  // the pot, the in-pot part down to the stem base at 0.142 m.
  const std::vector<Vec3> plant{{0, 0, 0.142}, {0.01, 0, 0.2}, {0, 0.02, 0.31}, {0.12, 0, 0.09}};
  const std::vector<Vec3> in_pot{{0, 0, 0.142}, {0.01, 0, 0.2}, {0, 0.02, 0.31}};
  const auto ap = height_absolute_plant_bottom(plant, in_pot);
  EXPECT_DOUBLE_EQ(ap.reference_z, 0.142);
  EXPECT_DOUBLE_EQ(ap.height, 0.31 - 0.142);
  // The whole plant's bottom (the hanging leaf, 0.09 m) is not the stem base:
  // that is why eq. 9 takes the in-pot plant.
  EXPECT_DOUBLE_EQ(height_absolute_plant_bottom(plant, plant).height, 0.31 - 0.09);
}

TEST(HeightAbsolutePlantBottom, Errors) {
  const std::vector<Vec3> plant{{0, 0, 0.3}};
  EXPECT_EQ(message_of([&] { (void)height_absolute_plant_bottom(plant, {}); }),
            "no in-pot plant points: no plant bottom (eq. 9)");
}

// The catalogue entry on a segmented sample: the top, the bottom and the
// in-pot count in the details; the method's own refusals named by the
// harness.
TEST(HeightAbsolutePlantBottom, CatalogueEntryDetailsAndMessages) {
  Sample s;
  s.level = Level::Plant;
  s.cloud.points = {{0, 0, 0.142}, {0.01, 0, 0.2}, {0, 0.02, 0.31}, {0.12, 0, 0.09}};
  s.parts[kPartInPotPlant].points = {{0, 0, 0.142}, {0.01, 0, 0.2}, {0, 0.02, 0.31}};
  s.parts[kPartSoil].points = {{0, 0, 0.14}};
  const auto& method = builtin_methods().get("height.absolute_plant_bottom");
  const Measurement m = method.measure(s, {});
  EXPECT_DOUBLE_EQ(m.values.at(Trait::HeightAbsolute), 0.31 - 0.142);
  EXPECT_DOUBLE_EQ(m.details.at("top_z_m"), 0.31);
  EXPECT_DOUBLE_EQ(m.details.at("bottom_z_m"), 0.142);
  EXPECT_EQ(m.details.at("in_pot_points"), 3.0);
  EXPECT_EQ(m.notes, std::vector<std::string>{"plant and parts from the sample's stages"});
  s.parts.at(kPartInPotPlant).points.clear();
  EXPECT_EQ(run_one(method, s, {}).error, "height.absolute_plant_bottom: no in-pot plant points: no plant bottom (eq. 9)");
}
