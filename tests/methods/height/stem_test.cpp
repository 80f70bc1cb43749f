// height.stem (corn-tof 2.4.1): a constructed plant with a known second
// leaf from the top, the leaf parts and the label fallback, errors, and
// what the catalogue entry reports.
#include <gtest/gtest.h>

#include <span>
#include <vector>

#include "harness/run.hpp"
#include "methods/height/stem.hpp"
#include "methods/method.hpp"
#include "methods/stage.hpp"
#include "support/corn_plants.hpp"
#include "support/errors.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

// A stem from z = 0.14 to 0.25 and three leaves whose lowest points are at
// 0.16, 0.21 (the second from the top) and 0.245 m, with labels.
Sample constructed_plant() {
  Sample s;
  s.level = Level::Plant;
  const auto stem = tb::test::elliptic_cylinder(0.004, 0.003, 0.0, {0, 0}, 0.14, 0.25, 0.001, 24);
  for (const auto& p : stem) s.cloud.points.push_back(p), s.cloud.labels.push_back(organ::stem);
  const double bottoms[3] = {0.16, 0.21, 0.245};
  for (int k = 0; k < 3; ++k) {
    PointCloud leaf;
    const double dir = k % 2 ? -1.0 : 1.0;
    for (int i = 0; i <= 50; ++i)
      leaf.points.emplace_back(dir * (0.004 + 0.002 * i), 0.0, bottoms[k] + 0.001 * i * (1 + k)),
          leaf.labels.push_back(organ::leaf(k + 1));
    for (std::size_t i = 0; i < leaf.size(); ++i)
      s.cloud.points.push_back(leaf.points[i]), s.cloud.labels.push_back(leaf.labels[i]);
    s.parts[leaf_part_name(3 - k)] = leaf;  // parts numbered top to bottom: the method sorts
  }
  std::vector<std::size_t> idx(stem.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  s.parts[kPartStem] = s.cloud.subset(idx);
  return s;
}

double measure(const Sample& s, Settings settings = {}) {
  MethodCall call;
  call.settings = std::move(settings);
  return builtin_methods().get("height.stem").measure(s, call).values.at(Trait::StemHeight);
}

}  // namespace

TEST(HeightStem, ConstructedPlantSecondLeafFromTheTop) {
  Sample s = constructed_plant();
  EXPECT_NEAR(measure(s), 0.21 - 0.14, 1e-15);
  EXPECT_NEAR(measure(s, {{"base_from_stem", "true"}}), 0.07, 1e-15);
  // A leaf tip hanging below the stem base moves the paper's y0 (the
  // cloud's lowest point), not the stem part's.
  s.cloud.points.emplace_back(0.1, 0.0, 0.12);
  s.cloud.labels.push_back(organ::leaf(1));
  EXPECT_NEAR(measure(s), 0.21 - 0.12, 1e-15);
  EXPECT_NEAR(measure(s, {{"base_from_stem", "true"}}), 0.07, 1e-15);
  // Without leaf parts: an error unless use_labels.
  clear_leaf_parts(s);
  EXPECT_EQ(message_of([&] { (void)measure(s); }),
            "height.stem: the sample has no leaf parts (leaf_001, ...): run a leaf segmentation stage first "
            "(seg.corn_leaf_cut), or set use_labels=true to take the true organ labels");
  EXPECT_NEAR(measure(s, {{"use_labels", "true"}, {"base_from_stem", "true"}}), 0.07, 1e-15);
  const std::vector<Vec3> one{{0, 0, 0.2}};
  EXPECT_EQ(message_of([&] { (void)height_stem({std::span<const Vec3>(one)}, one); }),
            "needs at least 2 leaves (the second from the top), got 1");
}

// The catalogue entry: the leaves and the two heights in the details, the
// method's own refusals named by the harness.
TEST(HeightStem, CatalogueEntryDetailsAndMessages) {
  Sample s = constructed_plant();
  const auto& method = builtin_methods().get("height.stem");
  const Measurement m = method.measure(s, {});
  EXPECT_EQ(m.details.at("leaves"), 3.0);
  EXPECT_EQ(m.details.at("leaf"), 2.0);  // leaf_002: the parts are numbered top to bottom
  EXPECT_NEAR(m.details.at("leaf_bottom_z_m"), 0.21, 1e-15);
  EXPECT_NEAR(m.details.at("base_z_m"), 0.14, 1e-15);
  EXPECT_EQ(m.notes, std::vector<std::string>{"leaves from the leaf parts; base from the plant cloud"});
  s.parts.erase(kPartStem);
  MethodCall call;
  call.settings = {{"base_from_stem", "true"}};
  EXPECT_EQ(run_one(method, s, call).error, "height.stem: base_from_stem=true but the sample has no 'stem' points");
  s.frame.up = Vec3::UnitY();
  EXPECT_EQ(run_one(method, s, {}).error, "height.stem: needs z up; the sample's up is (0, 1, 0)");
}
