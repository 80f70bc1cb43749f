// height.relative (lettuce-kinect 2.6.1, Figure 7): a hand-sized plant with
// a known top, errors, and what the catalogue entry reports.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "harness/run.hpp"
#include "methods/height/relative.hpp"
#include "methods/method.hpp"
#include "methods/stage/seg/pot_cone.hpp"
#include "support/errors.hpp"

using namespace tb;
using tb::test::message_of;

TEST(HeightRelative, KnownAnswerOnAConstructedScene) {
  // A plant whose top is at 0.31 m, outer leaves hanging to 0.09 m outside
  // the pot.
  const std::vector<Vec3> plant{{0, 0, 0.142}, {0.01, 0, 0.2}, {0, 0.02, 0.31}, {0.12, 0, 0.09}};
  const auto rel = height_relative(plant);
  EXPECT_DOUBLE_EQ(rel.height, 0.31);
  EXPECT_DOUBLE_EQ(rel.top_z, 0.31);
  EXPECT_EQ(rel.reference_z, 0.0);
}

TEST(HeightRelative, Errors) {
  EXPECT_EQ(message_of([] { (void)height_relative({}); }), "the plant cloud is empty");
}

// The catalogue entry on a segmented sample: the top and the point count in
// the details; the method's own refusals named by the harness.
TEST(HeightRelative, CatalogueEntryDetailsAndMessages) {
  Sample s;
  s.level = Level::Plant;
  s.cloud.points = {{0, 0, 0.142}, {0.01, 0, 0.2}, {0, 0.02, 0.31}};
  s.parts[kPartInPotPlant].points = s.cloud.points;
  const auto& method = builtin_methods().get("height.relative");
  const Measurement m = method.measure(s, {});
  EXPECT_DOUBLE_EQ(m.values.at(Trait::HeightRelative), 0.31);
  EXPECT_DOUBLE_EQ(m.details.at("top_z_m"), 0.31);
  EXPECT_EQ(m.details.at("plant_points"), 3.0);
  EXPECT_EQ(m.notes, std::vector<std::string>{"plant and parts from the sample's stages"});
  s.frame.up = Vec3::UnitY();
  EXPECT_EQ(run_one(method, s, {}).error,
            "height.relative: needs the turntable frame, z up with the pot bottom at z = 0; the sample's up is (0, 1, "
            "0)");
  s.frame.up = Vec3::UnitZ();
  s.cloud.points.clear();
  EXPECT_EQ(run_one(method, s, {}).error, "height.relative: the plant cloud is empty");
}
