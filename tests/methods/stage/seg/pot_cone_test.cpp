// seg.pot_cone (lettuce-kinect 2.5, eq. 3-7): a constructed truncated-cone
// pot with soil, rim, inner wall, turntable and plant points gives the exact
// circles, apex and adjusted cone, and exactly the soil and in-pot plant
// points placed inside; an oblique cone against a brute-force cone test;
// trimming of stray points; errors; and a synthetic lettuce-kinect scan
// (after filter.hsi_plant's models) scored against its true labels and its
// true pot.
//
// Through the catalogues, with lettuce-kinect's heights: filter.hsi_plant
// and seg.pot_cone set the sample's cloud and parts (attributes travel with
// the points), refuse what they cannot use, and the height methods give the
// same numbers from a pipeline's parts as from a plain scene scan, on which
// they run the stages themselves and say so.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/random.hpp"
#include "harness/run.hpp"
#include "methods/height/absolute_plant_bottom.hpp"
#include "methods/height/absolute_soil.hpp"
#include "methods/height/relative.hpp"
#include "methods/method.hpp"
#include "methods/stage.hpp"
#include "methods/stage/filter/hsi_plant.hpp"
#include "methods/stage/seg/pot_cone.hpp"
#include "support/errors.hpp"
#include "synthetic/plant_parts.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"
#include "support/lettuce_scans.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

constexpr double kPi = std::numbers::pi;

// The constructed pot: outer radius 0.06 m at z = 0 widening to 0.085 m at
// the rim z = 0.17 m (the synthetic preset's pot), centred off the origin.
struct ConstructedPot {
  Eigen::Vector2d centre{0.012, -0.007};
  double bottom = 0.06, slope = 0.025 / 0.17, rim = 0.17, wall = 0.004, soil = 0.14;
  [[nodiscard]] double radius(double z) const { return bottom + slope * z; }
  [[nodiscard]] double apex_z() const { return -bottom / slope; }
  [[nodiscard]] Vec3 at(double rho, double theta, double z) const {
    return Vec3(centre.x() + rho * std::cos(theta), centre.y() + rho * std::sin(theta), z);
  }
};

struct ConstructedScene {
  std::vector<Vec3> non_plant, plant;
  std::vector<std::size_t> soil_inside, in_pot;  // expected, ascending
};

void ring(std::vector<Vec3>& out, const ConstructedPot& pot, double rho, double z, int n, double phase = 0.0) {
  for (int k = 0; k < n; ++k) out.push_back(pot.at(rho, phase + 2 * kPi * k / n, z));
}

ConstructedScene constructed_scene(const ConstructedPot& pot) {
  ConstructedScene s;
  // Outer wall, rings every 2 mm: C1 gets z = 0.030-0.040 (mean 0.035), C2
  // z = 0.090-0.100 (mean 0.095); the rings at 7 mm from z1, z2 stay out.
  for (int k = 0; k <= 85; ++k) ring(s.non_plant, pot, pot.radius(0.002 * k), 0.002 * k, 360);
  // Rim (z = 0.17, above zs2 = 0.168) and inner wall (outside the shrunk cone).
  for (double f = 0; f <= 1.0; f += 0.25) ring(s.non_plant, pot, pot.radius(pot.rim) - f * pot.wall, pot.rim, 360);
  for (double z = pot.soil + 0.001; z < pot.rim; z += 0.004) ring(s.non_plant, pot, pot.radius(z) - pot.wall, z, 360);
  // Turntable around the pot.
  for (double rho = 0.07; rho < 0.2; rho += 0.01) ring(s.non_plant, pot, rho, 0.0, 180);
  // Soil, uneven by up to 3 mm: rings every 2 mm out to 0.076 m; inside the
  // adjusted cone (0.9 R(z), 0.0721-0.0729 m here) up to 0.072 m.
  for (int j = 0; j <= 38; ++j) {
    const double rho = 0.002 * j;
    const int n = j == 0 ? 1 : 12 * j;
    for (int k = 0; k < n; ++k) {
      const double th = 2 * kPi * k / n, z = pot.soil + 0.003 * std::sin(3 * th + rho * 40);
      if (j <= 36) s.soil_inside.push_back(s.non_plant.size());  // rho <= 0.072 m
      s.non_plant.push_back(pot.at(rho, th, z));
    }
  }
  // Plant: stem and inner leaves inside the pot (in-pot), outer leaves over
  // the rim and hanging outside it, one stray point below zp1 inside the
  // cone and one above zp2 (neither in-pot).
  for (double z = pot.soil; z <= 0.16; z += 0.001) {
    s.in_pot.push_back(s.plant.size());
    s.plant.push_back(pot.at(0.003, 0.5, z));
  }
  for (double z = 0.16; z <= 0.26; z += 0.01)
    for (double rho = 0.0; rho <= 0.06; rho += 0.01) {
      s.in_pot.push_back(s.plant.size());
      s.plant.push_back(pot.at(rho, 40 * z, z));
    }
  for (double rho = 0.08; rho <= 0.16; rho += 0.01)
    for (int k = 0; k < 24; ++k) s.plant.push_back(pot.at(rho, 2 * kPi * k / 24, 0.18 - 0.4 * (rho - 0.08)));
  for (int k = 0; k < 24; ++k) s.plant.push_back(pot.at(0.12, 2 * kPi * k / 24, 0.08));
  s.plant.push_back(pot.at(0.01, 0.0, 0.115));
  s.plant.push_back(pot.at(0.01, 0.0, 1.2));
  return s;
}

// Brute-force test of the adjusted cone: the horizontal distance from the
// cone's axis (the line F -> O1) at the point's height, against eta times
// the cone's radius there.
bool inside_by_axis(const PotCone& c, const Vec3& q) {
  const double t = (q.z() - c.apex.z()) / (c.o1.z() - c.apex.z());
  if (!(t > 0)) return false;
  const Eigen::Vector2d axis = c.apex.head<2>() + t * (c.o1.head<2>() - c.apex.head<2>());
  return (q.head<2>() - axis).norm() < c.shrink * c.circle1.radius * t;
}

bool is_plant_label(int l) { return l == organ::stem || l == organ::petiole || organ::is_leaf(l); }

}  // namespace

TEST(StagePotCone, ConstructedPotGivesExactConeAndSegmentation) {
  const ConstructedPot pot;
  const auto scene = constructed_scene(pot);
  const PotSegmentation seg = segment_pot_cone(scene.non_plant, scene.plant);
  const PotCone& c = seg.cone;
  EXPECT_EQ(c.circle1.points, 6u * 360u);
  EXPECT_EQ(c.circle2.points, 6u * 360u);
  EXPECT_EQ(c.circle1.kept, c.circle1.points);
  EXPECT_NEAR(c.o1.z(), 0.035, 1e-12);
  EXPECT_NEAR(c.o2.z(), 0.095, 1e-12);
  EXPECT_NEAR(c.circle1.radius, pot.radius(0.035), 1e-12);
  EXPECT_NEAR(c.circle2.radius, pot.radius(0.095), 1e-12);
  EXPECT_NEAR(c.circle1.centre.x(), pot.centre.x(), 1e-12);
  EXPECT_NEAR(c.circle1.centre.y(), pot.centre.y(), 1e-12);
  EXPECT_NEAR(c.apex.x(), pot.centre.x(), 1e-12);
  EXPECT_NEAR(c.apex.y(), pot.centre.y(), 1e-12);
  EXPECT_NEAR(c.apex.z(), pot.apex_z(), 1e-10);  // -0.408 m
  // Eq. 4: eta r1 / (z_O1 - z_F) = eta x the cone's slope.
  EXPECT_NEAR(c.datum_radius, 0.9 * pot.slope, 1e-12);
  EXPECT_NEAR(c.datum_centre.x(), pot.centre.x(), 1e-12);
  EXPECT_NEAR(c.radius_at(0.14), pot.radius(0.14), 1e-12);
  EXPECT_EQ(seg.soil, scene.soil_inside);
  EXPECT_EQ(seg.in_pot_plant, scene.in_pot);
  EXPECT_EQ(seg.pot_samples.size(), 12u * 360u);
}

TEST(StagePotCone, ObliqueConeAgreesWithBruteForceTest) {
  // A leaning pot: horizontal sections are circles whose centres move along
  // a slanted line. One ring at z1 and one at z2 fix it exactly.
  const Eigen::Vector2d c0(-0.02, 0.015), lean(0.08, -0.05);  // centre(z) = c0 + lean z
  const double r0 = 0.055, slope = 0.2;
  std::vector<Vec3> non_plant;
  for (double z : {0.035, 0.095})
    for (int k = 0; k < 97; ++k) {
      const double th = 2 * kPi * k / 97, r = r0 + slope * z;
      non_plant.emplace_back(c0.x() + lean.x() * z + r * std::cos(th), c0.y() + lean.y() * z + r * std::sin(th), z);
    }
  const PotCone cone = fit_pot_cone(non_plant);
  const double apex_z = -r0 / slope;
  EXPECT_NEAR(cone.apex.z(), apex_z, 1e-10);
  EXPECT_NEAR(cone.apex.x(), c0.x() + lean.x() * apex_z, 1e-10);
  EXPECT_NEAR(cone.apex.y(), c0.y() + lean.y() * apex_z, 1e-10);
  // Eq. 5-7 against the axis test on random points.
  Rng rng(3);
  std::size_t inside = 0;
  for (int k = 0; k < 100000; ++k) {
    const Vec3 q(rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15), rng.uniform(-0.5, 0.5));
    const bool expected = inside_by_axis(cone, q);
    ASSERT_EQ(cone.inside_adjusted(q), expected) << q.transpose();
    inside += expected;
  }
  EXPECT_GT(inside, 5000u);
}

TEST(StagePotCone, StrayPointsAreTrimmedFromTheCircleFit) {
  const ConstructedPot pot;
  auto scene = constructed_scene(pot);
  // Flying pixels behind the pot's silhouette: 2 cm outside the wall in C1.
  for (int k = 0; k < 40; ++k) scene.non_plant.push_back(pot.at(pot.radius(0.035) + 0.02, 0.3 + 0.01 * k, 0.035));
  const PotCone trimmed = fit_pot_cone(scene.non_plant);
  EXPECT_EQ(trimmed.circle1.points, 6u * 360u + 40u);
  EXPECT_EQ(trimmed.circle1.kept, 6u * 360u);
  EXPECT_NEAR(trimmed.circle1.radius, pot.radius(0.035), 1e-12);
  PotConeOptions plain;
  plain.outlier_trim = 0;
  const PotCone fitted = fit_pot_cone(scene.non_plant, plain);
  EXPECT_EQ(fitted.circle1.kept, fitted.circle1.points);
  EXPECT_GT(std::abs(fitted.circle1.radius - pot.radius(0.035)), 1e-4);  // the plain fit is pulled out
}

TEST(StagePotCone, ErrorsNameTheStageAndTheValue) {
  EXPECT_EQ(message_of([] { (void)fit_pot_cone(std::vector<Vec3>{}); }),
            "C1 (non-plant points with z in [0.029, 0.041] m) holds 0 points, fewer than "
            "min_circle_points = 10: no pot wall there?");
  // A cylinder does not narrow to an apex.
  std::vector<Vec3> cylinder;
  for (double z : {0.035, 0.095})
    for (int k = 0; k < 36; ++k) cylinder.emplace_back(0.07 * std::cos(k * kPi / 18), 0.07 * std::sin(k * kPi / 18), z);
  EXPECT_EQ(message_of([&] { (void)fit_pot_cone(cylinder); }).rfind("the pot does not widen upward: r1 = 0.07", 0),
            0u);
  std::vector<Vec3> line;
  for (double z : {0.035, 0.095})
    for (int k = 0; k < 20; ++k) line.emplace_back(0.01 * k, 0.0, z);
  EXPECT_EQ(message_of([&] { (void)fit_pot_cone(line); }),
            "the 20 points of C1 are collinear in (x, y): no circle");
  PotConeOptions o;
  o.shrink = 1.5;
  EXPECT_EQ(message_of([&] { (void)fit_pot_cone(cylinder, o); }),
            "option shrink = 1.5 is outside its valid range (0, 1]");
  o = {};
  o.z2 = 0.01;
  EXPECT_EQ(message_of([&] { (void)fit_pot_cone(cylinder, o); }),
            "z1 must be below z2, got z1 = 0.035 m, z2 = 0.01 m");
}

// The scan of a synthetic lettuce-kinect pot: the HSI models' non-plant and
// plant clouds in, the fitted cone against the true pot, soil and in-pot
// plant against the true labels.
TEST(StagePotCone, SyntheticLettuceScanAgainstTrueLabelsAndPot) {
  for (int index : {0, 6}) {
    const auto& s = tb::test::lettuce_scan(index);
    ASSERT_TRUE(s.model.pot.has_value());
    const PotSpec& pot = *s.model.pot;
    const HsiSplit split = hsi_plant_split(s.scan);
    const PointCloud non_plant = s.scan.subset(split.non_plant), plant = s.scan.subset(split.plant);
    for (double trim : {3.0, 0.0}) {
      PotConeOptions o;
      o.outlier_trim = trim;
      const PotSegmentation seg = segment_pot_cone(non_plant.points, plant.points, o);
      const PotCone& c = seg.cone;
      const double true_apex = -pot.bottom_radius * pot.height / (pot.top_radius - pot.bottom_radius);
      const double r1_err = c.circle1.radius - pot_outer_radius(pot, c.o1.z());
      const double r2_err = c.circle2.radius - pot_outer_radius(pot, c.o2.z());
      // Soil: precision against the soil label; recall against every soil
      // point of the scan, and against those the true adjusted cone holds.
      std::size_t soil_true = 0, soil_all = 0, soil_reachable = 0;
      for (auto i : seg.soil) soil_true += non_plant.labels[i] == organ::soil;
      const double eta_true = 0.9 * pot_outer_radius(pot, pot.soil_height);
      for (std::size_t i = 0; i < s.scan.size(); ++i)
        if (s.scan.labels[i] == organ::soil) {
          ++soil_all;
          soil_reachable += s.scan.points[i].head<2>().norm() < eta_true;
        }
      std::size_t ipp_true = 0;
      for (auto i : seg.in_pot_plant) ipp_true += is_plant_label(plant.labels[i]);
      const double precision = double(soil_true) / std::max<std::size_t>(1, seg.soil.size());
      std::printf("[pot_cone] %s trim %.0f: C1 %zu/%zu pts r1 err %+.2f mm rms %.2f mm, C2 %zu/%zu r2 err %+.2f mm, "
                  "apex z %.4f m (true %.4f), axis off %.2f mm; soil %zu pts precision %.4f recall %.4f (of all %zu), "
                  "%.4f (of %zu inside 0.9 R); in-pot plant %zu pts precision %.4f\n",
                  s.id.c_str(), trim, c.circle1.kept, c.circle1.points, 1e3 * r1_err, 1e3 * c.circle1.rms,
                  c.circle2.kept, c.circle2.points, 1e3 * r2_err, c.apex.z(), true_apex,
                  1e3 * c.circle1.centre.norm(), seg.soil.size(), precision, double(soil_true) / soil_all, soil_all,
                  double(soil_true) / std::max<std::size_t>(1, soil_reachable), soil_reachable, seg.in_pot_plant.size(),
                  double(ipp_true) / std::max<std::size_t>(1, seg.in_pot_plant.size()));
      if (trim > 0) {
        // Measured: radii within 0.03 mm, apex within 1.3 mm.
        EXPECT_LT(std::abs(r1_err), 2e-4) << s.id;
        EXPECT_LT(std::abs(r2_err), 2e-4) << s.id;
        EXPECT_NEAR(c.apex.z(), true_apex, 0.005) << s.id;
        EXPECT_LT(c.circle1.centre.norm(), 2e-4) << s.id;
        // All but 1.5 % of the soil points inside the true adjusted cone
        // found. Precision is what a raw scan allows (a finding, not a
        // tolerance): the false soil points are mixed pixels between the
        // rim or a leaf edge and the soil (labelled pot or leaf, coloured
        // as soil or pot, 1-13 mm above the soil), measured 8 % of the soil
        // at day 28 and 35 % at day 70, where leaves hide most of the soil.
        // The paper removed flying pixels first (2.2).
        EXPECT_GT(double(soil_true) / soil_reachable, 0.98) << s.id;
        EXPECT_GT(precision, index == 0 ? 0.9 : 0.6) << s.id;
        EXPECT_GT(double(ipp_true) / seg.in_pot_plant.size(), 0.99) << s.id;
      } else {
        // Without trimming the flying pixels behind the pot's silhouette
        // pull the circles out by 5-26 mm (measured): why trimming is on.
        EXPECT_GT(std::max(std::abs(r1_err), std::abs(r2_err)), 0.003) << s.id;
      }
    }
  }
}

namespace {

// A coloured, labelled pot scene: grey cone wall (outer radius 0.06 m at
// z = 0, 0.085 m at 0.17 m), brown soil at 0.14 m, a green plant whose top
// is at 0.25 m and whose in-pot bottom is at 0.146 m (beyond the colour
// smoothing's 4 mm from the soil, so that no colour mixes).
Sample coloured_pot_scene() {
  Sample s;
  s.id = "constructed";
  s.level = Level::Plant;
  auto add = [&](const Vec3& p, Rgb c, int label) {
    s.cloud.points.push_back(p);
    s.cloud.colors.push_back(c);
    s.cloud.labels.push_back(label);
  };
  for (int k = 0; k <= 85; ++k)
    for (int a = 0; a < 180; ++a) {
      const double z = 0.002 * k, r = 0.06 + 0.025 / 0.17 * z, th = 2 * kPi * a / 180;
      add(Vec3(r * std::cos(th), r * std::sin(th), z), {40, 40, 42}, organ::pot);
    }
  for (int j = 0; j <= 30; ++j)
    for (int a = 0; a < 60; ++a) {
      const double r = 0.002 * j, th = 2 * kPi * a / 60;
      add(Vec3(r * std::cos(th), r * std::sin(th), 0.14), {95, 70, 45}, organ::soil);
    }
  for (int k = 0; k <= 104; ++k) add(Vec3(0.002, 0.0, 0.146 + 0.001 * k), {70, 140, 50}, organ::leaf(1));
  for (int a = 0; a < 36; ++a)
    add(Vec3(0.12 * std::cos(a * kPi / 18), 0.12 * std::sin(a * kPi / 18), 0.09), {70, 140, 50}, organ::leaf(2));
  return s;
}

Sample scan_sample(const SyntheticSample& syn) {
  Sample s;
  s.id = syn.id;
  s.level = Level::Plant;
  s.cloud = syn.scan;
  for (auto [t, v] : syn.model.truth) s.truth[t] = v;
  return s;
}

}  // namespace

TEST(StagesLettuce, RegisteredAndCited) {
  for (const char* id : {"filter.hsi_plant", "seg.pot_cone"}) {
    const Stage* s = builtin_stages().find(id);
    ASSERT_NE(s, nullptr) << id;
    EXPECT_EQ(s->citation.paper, "lettuce-kinect");
    EXPECT_TRUE(s->deterministic);
    for (const auto& o : s->options) EXPECT_FALSE(o.source.empty()) << id << "." << o.key;
  }
  EXPECT_EQ(builtin_stages().get("seg.pot_cone").options.size(), 10u);
  const auto& reg = builtin_methods();
  for (auto [id, trait] : {std::pair{"height.relative", Trait::HeightRelative},
                           std::pair{"height.absolute_soil", Trait::HeightAbsolute},
                           std::pair{"height.absolute_plant_bottom", Trait::HeightAbsolute}}) {
    const Method* m = reg.find(id);
    ASSERT_NE(m, nullptr) << id;
    EXPECT_EQ(m->level, Level::Plant);
    EXPECT_EQ(m->traits, std::vector<Trait>{trait});
    EXPECT_EQ(m->citation.paper, "lettuce-kinect");
    EXPECT_TRUE(m->deterministic);
  }
  EXPECT_EQ(reg.get("height.absolute_soil").options.at(0).key, "min_soil_points");
  EXPECT_EQ(reg.get("height.absolute_soil").options.at(0).default_value, 10.0);
}

TEST(StagesLettuce, StagesSetCloudAndPartsOnAConstructedScene) {
  Sample s = coloured_pot_scene();
  const std::size_t wall = 86 * 180, soil = 31 * 60, plant = 105 + 36;
  ASSERT_EQ(s.cloud.size(), wall + soil + plant);
  const auto hsi = apply_stage(builtin_stages().get("filter.hsi_plant"), s, {});
  EXPECT_EQ(s.cloud.size(), plant);
  EXPECT_EQ(s.parts.at(kPartNonPlant).size(), wall + soil);
  EXPECT_EQ(s.parts.at(kPartHsiAmbiguous).size(), 0u);
  EXPECT_EQ(hsi.values.at("plant_points"), double(plant));
  for (int l : s.cloud.labels) EXPECT_TRUE(organ::is_leaf(l));
  ASSERT_EQ(s.parts.at(kPartNonPlant).colors.size(), wall + soil);  // attributes travel

  const auto cone = apply_stage(builtin_stages().get("seg.pot_cone"), s, {});
  EXPECT_NEAR(cone.values.at("apex_z"), -0.408, 1e-10);
  EXPECT_NEAR(cone.values.at("r1"), 0.06 + 0.025 / 0.17 * 0.035, 1e-12);
  EXPECT_EQ(s.cloud.size(), plant);  // seg.pot_cone leaves the cloud
  // Soil inside 0.9 R(0.14) = 0.0725 m: rings out to 0.060 m, all of them.
  EXPECT_EQ(s.parts.at(kPartSoil).size(), soil);
  for (int l : s.parts.at(kPartSoil).labels) EXPECT_EQ(l, organ::soil);
  EXPECT_EQ(s.parts.at(kPartInPotPlant).size(), 105u);  // the hanging leaf is outside
  EXPECT_EQ(s.parts.at(kPartPot).size(), 12u * 180u);
  ASSERT_FALSE(cone.notes.empty());
  EXPECT_NE(cone.notes[0].find("apex z = -0.4080 m"), std::string::npos) << cone.notes[0];

  const auto& reg = builtin_methods();
  EXPECT_NEAR(reg.get("height.relative").measure(s, {}).values.at(Trait::HeightRelative), 0.25, 1e-12);
  EXPECT_NEAR(reg.get("height.absolute_soil").measure(s, {}).values.at(Trait::HeightAbsolute), 0.25 - 0.14, 1e-12);
  EXPECT_NEAR(reg.get("height.absolute_plant_bottom").measure(s, {}).values.at(Trait::HeightAbsolute), 0.25 - 0.146,
              1e-12);
  // The plain scene: the methods run the stages and say so.
  const Sample plain = coloured_pot_scene();
  const Measurement m = reg.get("height.absolute_soil").measure(plain, {});
  EXPECT_NEAR(m.values.at(Trait::HeightAbsolute), 0.11, 1e-12);
  ASSERT_GE(m.notes.size(), 3u);
  EXPECT_EQ(m.notes[0], "no filter.hsi_plant parts: ran filter.hsi_plant with its defaults");
}

TEST(StagesLettuce, RefusalsNameTheStageOrMethodAndTheValue) {
  Sample s = coloured_pot_scene();
  EXPECT_EQ(message_of([&] { (void)apply_stage(builtin_stages().get("seg.pot_cone"), s, {}); }),
            "seg.pot_cone: the sample has no 'non_plant' part: run filter.hsi_plant first");
  StageCall bad;
  bad.settings = {{"shrink", "2"}};
  EXPECT_NE(message_of([&] { (void)apply_stage(builtin_stages().get("seg.pot_cone"), s, bad); }).find("shrink"),
            std::string::npos);
  Sample tilted = s;
  tilted.frame.up = Vec3::UnitY();
  (void)apply_stage(builtin_stages().get("filter.hsi_plant"), tilted, {});
  EXPECT_NE(message_of([&] { (void)apply_stage(builtin_stages().get("seg.pot_cone"), tilted, {}); })
                .find("seg.pot_cone: needs the turntable frame"),
            std::string::npos);

  const auto& reg = builtin_methods();
  // Too few soil points: no value (MinSoilPoints).
  Sample few = s;
  (void)apply_stage(builtin_stages().get("filter.hsi_plant"), few, {});
  (void)apply_stage(builtin_stages().get("seg.pot_cone"), few, {});
  few.parts.at(kPartSoil).points.resize(5);
  EXPECT_EQ(run_one(reg.get("height.absolute_soil"), few, {}).error,
            "height.absolute_soil: 5 soil points, fewer than MinSoilPoints = 10: no soil height (lettuce-kinect 2.6.1)");
  MethodCall one;
  one.settings = {{"min_soil_points", "5"}};
  EXPECT_NEAR(reg.get("height.absolute_soil").measure(few, one).values.at(Trait::HeightAbsolute), 0.11, 1e-12);
  // No colours, no parts: height.relative takes the cloud, the others cannot.
  Sample grey = coloured_pot_scene();
  grey.cloud.colors.clear();
  const auto rel = reg.get("height.relative").measure(grey, {});
  EXPECT_NEAR(rel.values.at(Trait::HeightRelative), 0.25, 1e-12);
  EXPECT_EQ(rel.notes.at(0), "no parts and no colours: the whole cloud taken as the plant");
  EXPECT_EQ(run_one(reg.get("height.absolute_plant_bottom"), grey, {}).error,
            "height.absolute_plant_bottom: the sample has no 'soil' and 'in_pot_plant' parts and its cloud no colours, "
            "so filter.hsi_plant cannot separate the plant from the pot and soil");
  // A stage failing inside a method: the method's id first.
  Sample plant_only;
  plant_only.cloud.points = {Vec3(0, 0, 0.2)};
  plant_only.cloud.colors = {Rgb{70, 140, 50}};
  EXPECT_EQ(run_one(reg.get("height.absolute_soil"), plant_only, {}).error,
            "height.absolute_soil: running seg.pot_cone on the scan: seg.pot_cone: C1 (non-plant points with z in "
            "[0.029, 0.041] m) holds 0 points, fewer than min_circle_points = 10: no pot wall there?");
  MethodCall unknown;
  unknown.settings = {{"radius", "1"}};
  EXPECT_NE(message_of([&] { (void)reg.get("height.relative").measure(s, unknown); }).find("unknown option 'radius'"),
            std::string::npos);
}

// The chain on a synthetic lettuce-kinect scan (day 49): the registered
// stages then the methods, the same numbers as the pure functions, and the
// same again from the plain scan.
TEST(StagesLettuce, PipelineOnASyntheticLettuceScan) {
  const auto& syn = tb::test::lettuce_scan(3);
  Sample s = scan_sample(syn);
  const std::size_t scan_points = s.cloud.size();
  (void)apply_stage(builtin_stages().get("filter.hsi_plant"), s, {});
  (void)apply_stage(builtin_stages().get("seg.pot_cone"), s, {});
  EXPECT_LT(s.cloud.size(), scan_points);
  for (const char* p : {kPartNonPlant, kPartSoil, kPartInPotPlant, kPartPot}) EXPECT_FALSE(s.parts.at(p).empty()) << p;

  const HsiSplit split = hsi_plant_split(syn.scan);
  const PointCloud non_plant = syn.scan.subset(split.non_plant), plant = syn.scan.subset(split.plant);
  const PotSegmentation seg = segment_pot_cone(non_plant.points, plant.points);
  const PointCloud soil = non_plant.subset(seg.soil), in_pot = plant.subset(seg.in_pot_plant);

  const auto& reg = builtin_methods();
  const Sample plain = scan_sample(syn);
  for (const char* id : {"height.relative", "height.absolute_soil", "height.absolute_plant_bottom"}) {
    const Method& m = reg.get(id);
    const Trait t = m.traits.at(0);
    const Measurement from_parts = m.measure(s, {});
    const Measurement from_scan = m.measure(plain, {});
    const double expected = std::string(id) == "height.relative"        ? height_relative(plant.points).height
                            : std::string(id) == "height.absolute_soil" ? height_absolute_soil(plant.points, soil.points).height
                                                                        : height_absolute_plant_bottom(plant.points, in_pot.points).height;
    EXPECT_EQ(from_parts.values.at(t), expected) << id;
    EXPECT_EQ(from_scan.values.at(t), expected) << id;
    EXPECT_EQ(from_parts.notes.at(0), "plant and parts from the sample's stages") << id;
    EXPECT_EQ(from_scan.notes.at(0), "no filter.hsi_plant parts: ran filter.hsi_plant with its defaults") << id;
    // Measured on this scan: -0.5 mm (relative), -2.4 mm (soil), -0.9 mm
    // (plant bottom); see height/synthetic_sweep_test.cpp for the spread.
    EXPECT_NEAR(from_parts.values.at(t), s.truth.at(t), 0.003) << id;
  }
}
