// lettuce-kinect's heights (2.6.1, eq. 8-9): hand-sized point sets with
// known answers, MinSoilPoints, errors, and synthetic lettuce-kinect scans
// through the HSI models and the pot cone, against the plant's true heights.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "methods/height/lettuce_height.hpp"
#include "methods/stage/filter/hsi_plant.hpp"
#include "methods/stage/seg/pot_cone.hpp"
#include "support/errors.hpp"
#include "synthetic/presets.hpp"

using namespace tb;
using tb::test::message_of;

namespace tb::test {
const SyntheticSample& lettuce_scan(int index);  // stage_hsi_test.cpp
}

TEST(HeightLettuce, KnownAnswersOnAConstructedScene) {
  // A plant whose top is at 0.31 m, outer leaves hanging to 0.09 m outside
  // the pot, the in-pot part down to the stem base at 0.142 m; soil at
  // 0.138, 0.140 and 0.142 m.
  const std::vector<Vec3> plant{{0, 0, 0.142}, {0.01, 0, 0.2}, {0, 0.02, 0.31}, {0.12, 0, 0.09}};
  const std::vector<Vec3> in_pot{{0, 0, 0.142}, {0.01, 0, 0.2}, {0, 0.02, 0.31}};
  std::vector<Vec3> soil;
  for (int k = 0; k < 12; ++k) soil.emplace_back(0.001 * k, 0.0, 0.138 + 0.002 * (k % 3));
  const auto rel = height_relative(plant);
  EXPECT_DOUBLE_EQ(rel.height, 0.31);
  EXPECT_DOUBLE_EQ(rel.top_z, 0.31);
  EXPECT_EQ(rel.reference_z, 0.0);
  const auto as = height_absolute_soil(plant, soil);
  EXPECT_NEAR(as.reference_z, 0.140, 1e-15);
  EXPECT_NEAR(as.height, 0.31 - 0.140, 1e-15);
  EXPECT_EQ(as.reference_points, 12u);
  const auto ap = height_absolute_plant_bottom(plant, in_pot);
  EXPECT_DOUBLE_EQ(ap.reference_z, 0.142);
  EXPECT_DOUBLE_EQ(ap.height, 0.31 - 0.142);
  // The whole plant's bottom (the hanging leaf, 0.09 m) is not the stem base:
  // that is why eq. 9 takes the in-pot plant.
  EXPECT_DOUBLE_EQ(height_absolute_plant_bottom(plant, plant).height, 0.31 - 0.09);
}

TEST(HeightLettuce, MinSoilPointsAndErrors) {
  const std::vector<Vec3> plant{{0, 0, 0.3}};
  std::vector<Vec3> soil(9, Vec3(0, 0, 0.14));
  EXPECT_EQ(message_of([&] { (void)height_absolute_soil(plant, soil); }),
            "height.absolute_soil: 9 soil points, fewer than MinSoilPoints = 10: no soil height (lettuce-kinect 2.6.1)");
  soil.emplace_back(0, 0, 0.14);
  EXPECT_NEAR(height_absolute_soil(plant, soil).height, 0.16, 1e-15);
  HeightAbsoluteSoilOptions o;
  o.min_soil_points = 11;
  EXPECT_THROW((void)height_absolute_soil(plant, soil, o), Error);
  o.min_soil_points = 0;
  EXPECT_EQ(message_of([&] { (void)height_absolute_soil(plant, soil, o); }),
            "height.absolute_soil: min_soil_points must be >= 1, got 0");
  EXPECT_EQ(message_of([] { (void)height_relative({}); }), "height.relative: the plant cloud is empty");
  EXPECT_EQ(message_of([&] { (void)height_absolute_plant_bottom(plant, {}); }),
            "height.absolute_plant_bottom: no in-pot plant points: no plant bottom (eq. 9)");
  EXPECT_EQ(message_of([&] { (void)height_absolute_soil({}, soil); }), "height.absolute_soil: the plant cloud is empty");
}

// The paper's chain on raw synthetic scans (no denoising stage between):
// HSI plant / non-plant, pot cone, then eq. 8-9, against the truth
// (height_relative: pot bottom to the plant's top; height_absolute: stem
// base on the soil to the top).
TEST(HeightLettuce, SyntheticLettuceScansAgainstTruth) {
  for (int index : {0, 3, 6}) {  // day 28, 49, 70
    const auto& s = tb::test::lettuce_scan(index);
    const HsiSplit split = hsi_plant_split(s.scan);
    const PointCloud non_plant = s.scan.subset(split.non_plant), plant = s.scan.subset(split.plant);
    const PotSegmentation seg = segment_pot_cone(non_plant.points, plant.points);
    const PointCloud soil = non_plant.subset(seg.soil), in_pot = plant.subset(seg.in_pot_plant);
    const double true_rel = s.model.truth.at(Trait::HeightRelative);
    const double true_abs = s.model.truth.at(Trait::HeightAbsolute);
    const auto rel = height_relative(plant.points);
    const auto as = height_absolute_soil(plant.points, soil.points);
    const auto ap = height_absolute_plant_bottom(plant.points, in_pot.points);
    const double soil_z = s.model.pot->soil_height;
    std::printf("[height] %s: relative %.4f m (true %.4f, err %+.2f mm); absolute_soil %.4f (true %.4f, err %+.2f mm; "
                "soil mean z %.4f from %zu pts, true %.4f); absolute_plant_bottom %.4f (err %+.2f mm; bottom z %.4f "
                "from %zu in-pot pts)\n",
                s.id.c_str(), rel.height, true_rel, 1e3 * (rel.height - true_rel), as.height, true_abs,
                1e3 * (as.height - true_abs), as.reference_z, as.reference_points, soil_z, ap.height,
                1e3 * (ap.height - true_abs), ap.reference_z, ap.reference_points);
    // Measured (seed 1): relative -1.3 to -0.5 mm (the top is seen a
    // little below the true top); absolute_soil -4.1 to -1.9 mm, because
    // mixed pixels between leaf edges or the rim and the soil pass for soil
    // and lift its mean by 0.7-3.3 mm (most at day 70, where leaves hide the
    // soil); absolute_plant_bottom -3.8 to +1.0 mm (the in-pot bottom is a
    // stem or leaf point near the soil, or a mixed pixel below it).
    EXPECT_NEAR(rel.height, true_rel, 0.002) << s.id;
    EXPECT_NEAR(as.height, true_abs, 0.005) << s.id;
    EXPECT_GE(as.reference_z, soil_z - 0.0005) << s.id;
    EXPECT_NEAR(ap.height, true_abs, 0.005) << s.id;
  }
}
