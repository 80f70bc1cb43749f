// filter.colour (mvs-ornamentals II-D): constructed colours (shaded leaf
// greens kept, near white and near black removed), through the catalogue
// (parts, report values), and its errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "methods/stage/filter/colour.hpp"
#include "support/errors.hpp"
#include "filter_test_clouds.hpp"

using namespace tb;
using namespace tb::test;

TEST(StageFilters, ColourRemovesNearWhiteAndNearBlackOnly) {
  const Rgb leaf{70, 140, 50};
  PointCloud c;
  std::vector<bool> expect_removed;
  const auto add = [&](Rgb col, bool removed) {
    c.points.emplace_back(0.001 * static_cast<double>(c.size()), 0, 0);
    c.colors.push_back(col);
    expect_removed.push_back(removed);
  };
  // The leaf from a quarter to 2.4 times its brightness stays.
  for (double f : {0.25, 0.5, 1.0, 1.5, 2.4}) {
    const auto q = [&](int v) { return static_cast<std::uint8_t>(std::min(255L, std::lround(v * f))); };
    add({q(leaf.r), q(leaf.g), q(leaf.b)}, false);
  }
  add({40, 40, 42}, false);     // synthetic pot, dark grey
  add({95, 70, 45}, false);     // soil
  add({128, 128, 128}, false);  // turntable grey
  add({255, 255, 255}, true);   // white backdrop
  add({220, 220, 220}, true);   // at white_min
  add({219, 255, 255}, false);  // one channel below
  add({250, 240, 120}, false);  // bright yellow: not grey
  add({0, 0, 0}, true);         // black
  add({30, 30, 30}, true);      // at black_max
  add({31, 10, 10}, false);     // one channel above
  const FilterSplit s = colour_filter(c);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const bool removed = std::find(s.removed.begin(), s.removed.end(), i) != s.removed.end();
    EXPECT_EQ(removed, expect_removed[i]) << "colour " << i;
  }
  Sample sample;
  sample.cloud = c;
  const auto report = run_stage("filter.colour", sample);
  EXPECT_EQ(report.values.at("white_points"), 2.0);
  EXPECT_EQ(report.values.at("black_points"), 2.0);
  EXPECT_EQ(sample.parts.at(kPartColourRemoved).size(), 4u);
  // Thresholds off: nothing goes.
  EXPECT_TRUE(colour_filter(c, {256, -1}).removed.empty());
}

TEST(StageFilters, ColourNeedsColours) {
  PointCloud c;
  c.points = {Vec3::Zero(), Vec3::UnitX()};
  EXPECT_EQ(message_of([&] { (void)colour_filter(c); }),
            "the cloud has no colours (2 points); near white / near black needs RGB");
  EXPECT_EQ(message_of([&] { (void)colour_filter(c, {300, 30}); }),
            "option white_min = 300 is outside its valid range [0, 256]");
}
