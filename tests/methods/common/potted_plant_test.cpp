// The plant, soil and in-pot plant the lettuce-kinect heights read: the
// sample's parts when its stages have run, the whole cloud when there is
// nothing to separate it by, refusals otherwise.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "methods/common/potted_plant.hpp"
#include "methods/stage/seg/pot_cone.hpp"
#include "support/errors.hpp"

using namespace tb;
using tb::test::message_of;

TEST(PottedPlant, PartsOrTheWholeCloud) {
  Sample s;
  s.cloud.points = {{0, 0, 0.2}, {0, 0, 0.3}};
  std::optional<Sample> owned;
  std::vector<std::string> notes;
  EXPECT_EQ(&potted_plant(s, false, owned, notes), &s);
  EXPECT_EQ(notes, std::vector<std::string>{"no parts and no colours: the whole cloud taken as the plant"});
  EXPECT_FALSE(owned.has_value());
  EXPECT_EQ(message_of([&] { (void)potted_plant(s, true, owned, notes); }),
            "the sample has no 'soil' and 'in_pot_plant' parts and its cloud no colours, so filter.hsi_plant cannot "
            "separate the plant from the pot and soil");
  s.parts[kPartSoil].points = {{0, 0, 0.1}};
  s.parts[kPartInPotPlant].points = {{0, 0, 0.2}};
  notes.clear();
  EXPECT_EQ(&potted_plant(s, true, owned, notes), &s);
  EXPECT_EQ(notes, std::vector<std::string>{"plant and parts from the sample's stages"});
  EXPECT_EQ(potted_plant_part(s, kPartSoil).size(), 1u);
  EXPECT_EQ(message_of([&] { (void)potted_plant_part(s, "pot"); }), "the sample has no 'pot' part");
  EXPECT_DOUBLE_EQ(plant_top_z(s.cloud.points), 0.3);
  s.frame.up = Vec3::UnitX();
  EXPECT_EQ(message_of([&] { (void)potted_plant(s, true, owned, notes); }),
            "needs the turntable frame, z up with the pot bottom at z = 0; the sample's up is (1, 0, 0)");
}
