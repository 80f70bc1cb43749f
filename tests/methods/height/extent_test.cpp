// height.extent (corn-kinect): a tilted cylinder with a pot under it, the
// stalk from the stem part or the lower plant, errors, and what the
// catalogue entry reports.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "harness/run.hpp"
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

double measure(const Sample& s, Settings settings = {}) {
  MethodCall call;
  call.settings = std::move(settings);
  return builtin_methods().get("height.extent").measure(s, call).values.at(Trait::HeightExtent);
}

}  // namespace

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
  EXPECT_NEAR(measure(s), len, 1e-9);
  // From the lower plant (10 cm) instead of a stem part.
  s.parts.clear();
  const double lower = measure(s, {{"lower_height", "0.1"}});
  std::printf("[height.extent] tilted cylinder, axis from the lower 0.1 m: %.5f m (true %.5f)\n", lower, len);
  EXPECT_NEAR(lower, len, 5e-4);
  // A pot: a 2 cm deep disk of points under the stalk, cut at 2 cm.
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j) s.cloud.points.push_back(tilt * Vec3(-0.05 + 0.0025 * i, -0.05 + 0.0025 * j, -0.02) + Vec3(0, 0, 0.2));
  EXPECT_GT(measure(s), len * std::cos(0.35));  // z: no alignment
  s.parts[kPartStem].points = pts;
  EXPECT_NEAR(measure(s), len + 0.02, 1e-9);
  EXPECT_NEAR(measure(s, {{"cut_height", "0.019"}}), len, 1e-9);
  HeightExtentOptions o;
  o.cut_height = 1.0;
  EXPECT_EQ(message_of([&] { (void)height_extent(pts, pts, o); }), "no point above cut_height = 1 m");
}

// The catalogue entry: the stalk and the cut in the details, the method's
// own refusals named by the harness.
TEST(HeightExtent, CatalogueEntryDetailsAndMessages) {
  Sample s;
  s.level = Level::Plant;
  s.cloud.points = tb::test::elliptic_cylinder(0.01, 0.01, 0.0, {0, 0}, 0.0, 0.5, 0.0025, 60);
  const auto& method = builtin_methods().get("height.extent");
  const Measurement m = method.measure(s, {});
  EXPECT_NEAR(m.values.at(Trait::HeightExtent), 0.5, 1e-12);
  EXPECT_EQ(m.details.at("axis_points"), 0.0);
  EXPECT_EQ(m.details.at("tilt_deg"), 0.0);
  EXPECT_EQ(m.details.at("kept_points"), static_cast<double>(s.cloud.size()));
  EXPECT_EQ(m.details.at("plant_points"), static_cast<double>(s.cloud.size()));
  EXPECT_EQ(m.notes, std::vector<std::string>{"stalk from the sample's z"});
  s.parts[kPartStem].points = {s.cloud.points[0], s.cloud.points[1]};  // too few for its PCA: z
  EXPECT_EQ(method.measure(s, {}).details.at("plant_points"), static_cast<double>(s.cloud.size() + 2));
  MethodCall call;
  call.settings = {{"cut_height", "1"}};
  EXPECT_EQ(run_one(method, s, call).error, "height.extent: no point above cut_height = 1 m");
  s.frame.up = Vec3::UnitY();
  EXPECT_EQ(run_one(method, s, {}).error, "height.extent: needs z up; the sample's up is (0, 1, 0)");
}

