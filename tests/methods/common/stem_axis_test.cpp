// The stem axis of the leaf angle methods: the centre line L from the part
// "stem_axis", else the PCA line of the part "stem" near the leaf's
// junction; the junction itself; the line helpers under it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "methods/common/stem_axis.hpp"
#include "methods/stage.hpp"
#include "support/errors.hpp"

using namespace tb;
using tb::test::message_of;

TEST(StemAxis, JunctionIsTheFirstNearestLeafPoint) {
  const Line3 z{Vec3::Zero(), Vec3::UnitZ()};
  const std::vector<Vec3> leaf{{0.03, 0, 0.1}, {0.01, 0, 0.2}, {0, 0.01, 0.3}, {0.02, 0, 0.1}};
  EXPECT_EQ(leaf_junction(leaf, z), 1u);  // (0, 0.01) is as near: the first wins
  EXPECT_EQ(leaf_junction({}, z), 0u);
}

TEST(StemAxis, CentreLineFirstThenTheStemPoints) {
  Sample leaf;
  leaf.cloud.points = {{0.02, 0, 0.1}, {0.05, 0, 0.12}};
  // A tilted stem: points along (sin 10°, 0, cos 10°), three rings.
  const double t = 10.0 * std::numbers::pi / 180.0;
  const Vec3 dir(std::sin(t), 0.0, std::cos(t));
  for (int k = 0; k < 40; ++k)
    for (int j = 0; j < 6; ++j) {
      const double a = 2 * std::numbers::pi * j / 6;
      leaf.parts[kPartStem].points.push_back(0.005 * k * dir + 0.003 * Vec3(std::cos(a) * std::cos(t), std::sin(a),
                                                                           -std::cos(a) * std::sin(t)));
    }
  std::string source;
  const Line3 stem = leaf_stem_axis(leaf, {}, "test", &source);
  EXPECT_NEAR(std::abs(stem.direction.dot(dir)), 1.0, 1e-9);
  EXPECT_GE(stem.direction.z(), 0.0);
  EXPECT_EQ(source, "the PCA line of 240 stem points near the junction");
  // Two centres: the line through both, pointing up.
  leaf.parts[kPartStemAxis].points = {Vec3(0, 0, 0.1), Vec3(0, 0, 0)};
  const Line3 two = leaf_stem_axis(leaf, {}, "test", &source);
  EXPECT_EQ(two.direction, Vec3::UnitZ());
  EXPECT_EQ(source, "the stem centre line L through 2 slice-ellipse centres");
  // centre_line = false: the stem points again.
  StemAxisOptions off;
  off.centre_line = false;
  EXPECT_NEAR(std::abs(leaf_stem_axis(leaf, off, "test").direction.dot(dir)), 1.0, 1e-9);
  // Neither part: refused, naming the caller.
  Sample bare;
  bare.cloud.points = leaf.cloud.points;
  EXPECT_EQ(message_of([&] { (void)leaf_stem_axis(bare, {}, "angle.x"); }),
            "angle.x: the leaf sample has no 'stem_axis' or 'stem' part (its plant's stem centre line or stem points, "
            "which the pipeline supplies): no stem axis");
  EXPECT_EQ(message_of([&] { (void)stem_axis_near_leaf(std::vector<Vec3>(2, Vec3::Zero()), {}, 0.05, Vec3::UnitZ(),
                                                       "angle.x"); }),
            "angle.x: 2 stem points, the stem axis needs 3");
}

TEST(StemAxis, OptionsDeclaredOnce) {
  const auto& specs = StemAxisOptions::table().specs();
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_EQ(specs[0].key, "stem_window");
  EXPECT_DOUBLE_EQ(specs[0].default_value, 0.05);
  EXPECT_EQ(specs[1].key, "centre_line");
  EXPECT_EQ(specs[1].type, OptionType::Boolean);
}
