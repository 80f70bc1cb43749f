// height.stem (corn-tof 2.4.1) and height.extent (corn-kinect): a
// constructed plant with a known second leaf from the top, the leaf parts
// and the label fallback, errors; a tilted cylinder with a pot under it;
// synthetic maize of both presets against the truth.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "methods/height/extent.hpp"
#include "methods/method.hpp"
#include "methods/stage.hpp"
#include "support/corn_plants.hpp"
#include "support/errors.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"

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

double measure(const char* id, const Sample& s, Settings settings = {}) {
  MethodCall call;
  call.settings = std::move(settings);
  const auto& m = builtin_methods().get(id);
  return m.measure(s, call).values.at(m.traits.front());
}

}  // namespace

TEST(HeightStem, ConstructedPlantSecondLeafFromTheTop) {
  Sample s = constructed_plant();
  EXPECT_NEAR(measure("height.stem", s), 0.21 - 0.14, 1e-15);
  EXPECT_NEAR(measure("height.stem", s, {{"base_from_stem", "true"}}), 0.07, 1e-15);
  // A leaf tip hanging below the stem base moves the paper's y0 (the
  // cloud's lowest point), not the stem part's.
  s.cloud.points.emplace_back(0.1, 0.0, 0.12);
  s.cloud.labels.push_back(organ::leaf(1));
  EXPECT_NEAR(measure("height.stem", s), 0.21 - 0.12, 1e-15);
  EXPECT_NEAR(measure("height.stem", s, {{"base_from_stem", "true"}}), 0.07, 1e-15);
  // Without leaf parts: an error unless use_labels.
  clear_leaf_parts(s);
  EXPECT_EQ(message_of([&] { (void)measure("height.stem", s); }),
            "height.stem: the sample has no leaf parts (leaf_001, ...): run a leaf segmentation stage first "
            "(seg.corn_leaf_cut), or set use_labels=true to take the true organ labels");
  EXPECT_NEAR(measure("height.stem", s, {{"use_labels", "true"}, {"base_from_stem", "true"}}), 0.07, 1e-15);
  const std::vector<Vec3> one{{0, 0, 0.2}};
  EXPECT_EQ(message_of([&] { (void)height_stem({std::span<const Vec3>(one)}, one); }),
            "height.stem: needs at least 2 leaves (the second from the top), got 1");
}

TEST(HeightExtent, TiltedCylinderAlignedWithItsStalk) {
  // A 0.5 m stalk tilted 20 degrees: its extent along the stalk is 0.5 m;
  // along z it would be 0.5 cos 20 + the radius's share.
  const double len = 0.5;
  auto pts = tb::test::elliptic_cylinder(0.01, 0.01, 0.0, {0, 0}, 0.0, len, 0.0025, 60);
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(20.0 * std::numbers::pi / 180, Vec3::UnitY()).toRotationMatrix();
  for (auto& p : pts) p = tilt * p + Vec3(0, 0, 0.2);
  Sample s;
  s.level = Level::Plant;
  s.cloud.points = pts;
  s.parts[kPartStem].points = pts;
  EXPECT_NEAR(measure("height.extent", s), len, 1e-9);
  // From the lower plant (10 cm) instead of a stem part.
  s.parts.clear();
  const double lower = measure("height.extent", s, {{"lower_height", "0.1"}});
  std::printf("[height.extent] tilted cylinder, axis from the lower 0.1 m: %.5f m (true %.5f)\n", lower, len);
  EXPECT_NEAR(lower, len, 5e-4);
  // A pot: a 2 cm deep disk of points under the stalk, cut at 2 cm.
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j) s.cloud.points.push_back(tilt * Vec3(-0.05 + 0.0025 * i, -0.05 + 0.0025 * j, -0.02) + Vec3(0, 0, 0.2));
  EXPECT_GT(measure("height.extent", s), len * std::cos(0.35));  // z: no alignment
  s.parts[kPartStem].points = pts;
  EXPECT_NEAR(measure("height.extent", s), len + 0.02, 1e-9);
  EXPECT_NEAR(measure("height.extent", s, {{"cut_height", "0.019"}}), len, 1e-9);
  HeightExtentOptions o;
  o.cut_height = 1.0;
  EXPECT_EQ(message_of([&] { (void)height_extent(pts, pts, o); }), "height.extent: no point above cut_height = 1 m");
}

// Synthetic maize, ideal sensor, plant points only (stem, leaves,
// petioles): height.extent from the lower plant against height_extent;
// height.stem from the true leaf labels against stem_height.
TEST(HeightCorn, SyntheticMaizeAgainstTruth) {
  for (const char* preset : {"corn-tof-v3", "corn-kinect"}) {
    for (int index = 0; index < 3; ++index) {
      const double density = std::string(preset) == "corn-kinect" ? 2e5 : 1e6;
      const auto& p = tb::test::corn_plant(preset, index, SensorKind::Ideal, density);
      Sample s;
      s.level = Level::Plant;
      s.cloud = p.plant;
      const double ext_true = p.sample.model.truth.at(Trait::HeightExtent);
      const double ext_z = measure("height.extent", s);
      const double ext_lower = measure("height.extent", s, {{"lower_height", "0.1"}});
      std::vector<std::size_t> stem;
      for (std::size_t i = 0; i < p.plant.size(); ++i)
        if (p.plant.labels[i] == organ::stem) stem.push_back(i);
      s.parts[kPartStem] = p.plant.subset(stem);
      const double ext = measure("height.extent", s);
      std::printf("[height corn] %s: extent along z %.4f m (%+.2f mm), along the lower plant's PCA %.4f m (%+.2f mm)\n",
                  p.sample.id.c_str(), ext_z, 1e3 * (ext_z - ext_true), ext_lower, 1e3 * (ext_lower - ext_true));
      // corn-kinect at 0.2 points per mm² misses the thin tips that make
      // the true top and bottom (measured -59 to -6 mm); corn-tof-v3 at 1 per
      // mm² within -1.3 mm.
      const double tol = std::string(preset) == "corn-kinect" ? 0.06 : 0.005;
      EXPECT_NEAR(ext_z, ext_true, tol * ext_true) << p.sample.id;
      s.parts.erase(kPartStem);
      const double sh = measure("height.stem", s, {{"use_labels", "true"}});
      const double sh_true = p.sample.model.truth.at(Trait::StemHeight);
      std::printf("[height corn] %s: extent along the stem part's PCA %.4f m (true %.4f, %+.2f mm); stem %.4f m (true %.4f, %+.1f mm)\n",
                  p.sample.id.c_str(), ext, ext_true, 1e3 * (ext - ext_true), sh, sh_true, 1e3 * (sh - sh_true));
      EXPECT_NEAR(ext, ext_true, tol * ext_true) << p.sample.id;
      // The lowest point of the second leaf from the top lies on the stem top
      // (its insertion) on these plants: measured within 1.3 mm.
      EXPECT_NEAR(sh, sh_true, 0.005) << p.sample.id;
    }
  }
}
