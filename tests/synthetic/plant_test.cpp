// Synthetic plants: assembly, labels and the plant truth, first on a plant
// whose truth is known in closed form, then on every kind the presets draw.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "core/error.hpp"
#include "support/simple_plants.hpp"
#include "synthetic/plant.hpp"

using namespace tb;

using tb::test::one_leaf_plant;

TEST(Plant, OneFlatLeafHasClosedFormTruth) {
  const auto spec = one_leaf_plant();
  const PlantModel plant = build_plant(spec);
  ASSERT_EQ(plant.leaves.size(), 1u);
  const auto& t = plant.truth;
  const double area = std::numbers::pi * 0.1 * 0.05;
  EXPECT_NEAR(t.at(Trait::TotalLeafArea), area, 1e-9);
  // Horizontal and flat: the projection is the blade's mesh, whose area is
  // within the mesher's 1e-4 of the exact ellipse.
  EXPECT_NEAR(t.at(Trait::ProjectedLeafArea), area, 1e-4 * area);
  const double soil = spec.pot->soil_height;
  EXPECT_NEAR(t.at(Trait::StemHeight), 0.1, 1e-12);
  EXPECT_NEAR(t.at(Trait::HeightAbsolute), 0.1, 1e-9);  // the blade lies at the stem top, the stem cap on it
  EXPECT_NEAR(t.at(Trait::HeightRelative), soil + 0.1, 1e-9);
  EXPECT_NEAR(t.at(Trait::HeightExtent), 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(t.at(Trait::StemMajorAxis), 0.012);
  EXPECT_DOUBLE_EQ(t.at(Trait::StemMinorAxis), 0.008);
  // The leaf leaves the stem surface on the major axis (azimuth 0 = +x).
  EXPECT_NEAR(plant.leaves[0].key_points.base->x(), 0.006, 1e-12);
  // leaf_angle: a horizontal blade is at 90 degrees to a vertical stem.
  EXPECT_NEAR(plant.leaves[0].truth.at(Trait::LeafAngle), 90.0, 1e-6);
  EXPECT_NEAR(plant.leaves[0].truth.at(Trait::LeafInclination), 0.0, 1e-9);
}

TEST(Plant, TissueVolumeIsBladeAreaTimesThicknessPlusPetioles) {
  auto spec = one_leaf_plant();
  spec.leaves[0].thickness = 0.0003;
  const auto flat = build_plant(spec);
  const double area = std::numbers::pi * 0.1 * 0.05;
  EXPECT_NEAR(flat.truth.at(Trait::VolumeTissue), area * 0.0003, 1e-9 * area * 0.0003);  // developable: exact
  // A petiole adds its closed tube's volume.
  spec.leaves[0].petiole = PetioleSpec{Vec3(0, 0, 0), 0.002, 0.0015, 16};
  spec.leaves[0].petiole->insertion = spec.leaves[0].pose.base - Vec3(0.03, 0, 0.01);
  const auto with = build_plant(spec);
  ASSERT_TRUE(with.leaves[0].petiole.has_value());
  EXPECT_NEAR(with.truth.at(Trait::VolumeTissue), area * 0.0003 + enclosed_volume(*with.leaves[0].petiole), 1e-12);
  EXPECT_GT(enclosed_volume(*with.leaves[0].petiole), 0.0);
}

TEST(Plant, SceneLabelsEveryOrgan) {
  auto spec = one_leaf_plant();
  spec.backdrop = true;
  const PlantModel plant = build_plant(spec);
  std::set<int> labels(plant.scene.face_label.begin(), plant.scene.face_label.end());
  for (int l : {organ::stem, organ::leaf(1), organ::pot, organ::soil, organ::turntable, organ::background})
    EXPECT_TRUE(labels.count(l)) << l;
  EXPECT_NO_THROW(plant.scene.validate());
}

TEST(Plant, RefusesInconsistentSpecs) {
  auto spec = one_leaf_plant();
  spec.placements[0].height = 0.5;  // above the stem
  EXPECT_THROW((void)build_plant(spec), Error);
  spec = one_leaf_plant();
  spec.stem.base.z() += 0.01;  // floating above the soil
  EXPECT_THROW((void)build_plant(spec), Error);
  spec = one_leaf_plant();
  spec.placements.clear();
  EXPECT_THROW((void)build_plant(spec), Error);
}

TEST(Plant, EveryKindBuildsWithTruthInItsPapersRanges) {
  struct Case {
    PlantDraw draw;
    int min_leaves, max_leaves;
  };
  const std::vector<Case> cases{{{PlantKind::Maize, 50, 0}, 4, 6},
                                {{PlantKind::MaizeTall, 50, 0}, 8, 12},
                                {{PlantKind::Lettuce, 28, 0}, 7, 9},
                                {{PlantKind::Lettuce, 71, 0}, 17, 20},
                                {{PlantKind::Maranta, 50, 23}, 23, 23},
                                {{PlantKind::Dieffenbachia, 50, 8}, 8, 8}};
  for (const auto& c : cases) {
    Rng rng(11);
    for (int i = 0; i < 2; ++i) {
      const PlantModel plant = build_plant(random_plant_spec(c.draw, rng));
      const auto n = static_cast<int>(plant.leaves.size());
      EXPECT_GE(n, c.min_leaves);
      EXPECT_LE(n, c.max_leaves);
      const auto& t = plant.truth;
      for (Trait trait : {Trait::HeightRelative, Trait::HeightAbsolute, Trait::TotalLeafArea,
                          Trait::ProjectedLeafArea, Trait::VolumeEnvelope, Trait::StemMajorAxis})
        EXPECT_GT(t.at(trait), 0.0) << trait_id(trait);
      // The projection of the leaves never exceeds their one-sided area.
      EXPECT_LE(t.at(Trait::ProjectedLeafArea), t.at(Trait::TotalLeafArea) * (1 + 1e-4));
      EXPECT_GE(t.at(Trait::HeightRelative), t.at(Trait::HeightAbsolute));
      if (c.draw.kind == PlantKind::Maize) {  // corn-tof Table 1 ranges
        EXPECT_GE(t.at(Trait::StemHeight), 0.09);
        EXPECT_LE(t.at(Trait::StemHeight), 0.14);
        EXPECT_GE(t.at(Trait::StemMajorAxis), 0.008);
        EXPECT_LE(t.at(Trait::StemMajorAxis), 0.015);
      }
      if (c.draw.kind == PlantKind::MaizeTall) {  // corn-kinect Table 1 ranges
        EXPECT_GE(t.at(Trait::StemMajorAxis), 0.025);
        EXPECT_LE(t.at(Trait::StemMajorAxis), 0.041);
      }
    }
  }
}

TEST(Plant, LettuceGrowsWithAge) {
  double young = 0, old = 0;
  for (int i = 0; i < 3; ++i) {
    Rng a(100 + i), b(100 + i);
    young += build_plant(random_plant_spec({PlantKind::Lettuce, 28, 0}, a)).truth.at(Trait::TotalLeafArea);
    old += build_plant(random_plant_spec({PlantKind::Lettuce, 71, 0}, b)).truth.at(Trait::TotalLeafArea);
  }
  EXPECT_GT(old, 3 * young);
}

TEST(Plant, SameSeedSamePlant) {
  Rng a(5), b(5);
  const auto p = build_plant(random_plant_spec({PlantKind::Maranta, 50, 21}, a));
  const auto q = build_plant(random_plant_spec({PlantKind::Maranta, 50, 21}, b));
  ASSERT_EQ(p.scene.mesh.vertices.size(), q.scene.mesh.vertices.size());
  for (std::size_t i = 0; i < p.scene.mesh.vertices.size(); ++i) ASSERT_EQ(p.scene.mesh.vertices[i], q.scene.mesh.vertices[i]);
  for (const auto& [trait, value] : p.truth) EXPECT_EQ(value, q.truth.at(trait)) << trait_id(trait);
}
