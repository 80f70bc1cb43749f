// The organs of a plant sample: leaf parts in name order and the stem part,
// or, when asked, the true organ labels.
#include <gtest/gtest.h>

#include "core/organ.hpp"
#include "methods/common/plant_organs.hpp"
#include "methods/stage.hpp"
#include "support/errors.hpp"

using namespace tb;
using tb::test::message_of;

TEST(PlantOrgans, PartsFirstThenLabels) {
  Sample s;
  s.cloud.points = {{0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 0, 3}};
  s.cloud.labels = {organ::stem, organ::leaf(2), organ::leaf(1), organ::petiole};
  s.parts[leaf_part_name(2)].points = {{0, 0, 5}};
  s.parts[leaf_part_name(1)].points = {{0, 0, 4}};
  PlantOrgans o = plant_organs(s, false, "height.x");
  ASSERT_EQ(o.leaves.size(), 2u);
  EXPECT_EQ(o.leaves[0].points[0].z(), 4.0);  // leaf_001 first
  EXPECT_TRUE(o.stem.empty());
  EXPECT_FALSE(o.from_labels);
  clear_leaf_parts(s);
  EXPECT_EQ(message_of([&] { (void)plant_organs(s, false, "height.x"); }),
            "height.x: the sample has no leaf parts (leaf_001, ...): run a leaf segmentation stage first "
            "(seg.corn_leaf_cut), or set use_labels=true to take the true organ labels");
  o = plant_organs(s, true, "height.x");
  ASSERT_EQ(o.leaves.size(), 2u);
  EXPECT_EQ(o.leaves[0].points[0].z(), 2.0);  // by label, bottom to top
  EXPECT_EQ(o.leaves[1].points[0].z(), 1.0);
  ASSERT_EQ(o.stem.size(), 1u);
  EXPECT_TRUE(o.from_labels);
  s.cloud.labels = {organ::stem, organ::stem, organ::petiole, organ::petiole};
  EXPECT_EQ(message_of([&] { (void)plant_organs(s, true, "height.x"); }),
            "height.x: use_labels=true but no point carries a leaf label");
  s.cloud.labels.clear();
  EXPECT_EQ(message_of([&] { (void)plant_organs(s, true, "height.x"); }),
            "height.x: use_labels=true but the sample has neither leaf parts nor point labels");
}
