// filter.box (mvs-ornamentals II-D): points at and beside its closed bounds,
// the removed ones in their part with their attributes, the default box
// keeping everything, an empty box refused.
#include <gtest/gtest.h>

#include "methods/stage/filter/box.hpp"
#include "support/errors.hpp"
#include "filter_test_clouds.hpp"

using namespace tb;
using namespace tb::test;

TEST(StageFilters, BoxKeepsClosedBoundsAndPutsTheRestInItsPart) {
  std::vector<Vec3> pts;
  // On the faces (kept), just outside each face (removed), inside (kept).
  for (double x : {-0.25, -0.2500001, 0.0, 0.25, 0.2500001})
    for (double z : {0.0, -1e-9, 0.5, 0.5000001}) pts.emplace_back(x, 0.1, z);
  Sample s;
  s.cloud = labelled(pts);
  const auto report = run_stage("filter.box", s,
                                {{"x_min", "-0.25"}, {"x_max", "0.25"}, {"y_min", "-0.25"}, {"y_max", "0.25"},
                                 {"z_min", "0"}, {"z_max", "0.5"}});
  // Kept: x in {-0.25, 0, 0.25} x z in {0, 0.5}.
  EXPECT_EQ(origin(s.cloud), (std::vector<std::size_t>{0, 2, 8, 10, 12, 14}));
  EXPECT_EQ(s.parts.at(kPartOutsideBox).size(), 14u);
  EXPECT_EQ(report.values.at("kept_points"), 6.0);
  EXPECT_EQ(report.values.at("removed_points"), 14.0);
  for (std::size_t k = 0; k < s.cloud.size(); ++k) EXPECT_EQ(s.cloud.points[k], pts[s.cloud.labels[k]]);
  // Colours travel too.
  EXPECT_EQ(s.cloud.colors[2].r, static_cast<std::uint8_t>(8 % 200 + 30));
}

TEST(StageFilters, BoxDefaultKeepsEverythingAndRefusesAnEmptyBox) {
  Sample s;
  s.cloud = labelled(noisy_cloud(100, 10, 3));
  run_stage("filter.box", s);
  EXPECT_EQ(s.cloud.size(), 110u);
  EXPECT_TRUE(s.parts.at(kPartOutsideBox).empty());
  BoxFilterOptions o;
  o.z_min = 0.5, o.z_max = 0.4;
  EXPECT_EQ(message_of([&] { (void)box_filter(s.cloud.points, o); }),
            "empty box: x in [-inf, inf], y in [-inf, inf], z in [0.5, 0.4] m");
}
