// Leaves that cross: the contact test on meshes with exact answers, then a
// plant whose second leaf is drawn through its first.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "support/simple_plants.hpp"
#include "synthetic/leaf_contact.hpp"
#include "synthetic/plant.hpp"

using namespace tb;

namespace {

// The unit square [0, 1]^2 at height z, two triangles (or, rotated, the
// square x = 0.5 standing in the xz plane across it).
TriangleMesh square(double z) {
  TriangleMesh m;
  m.vertices = {Vec3(0, 0, z), Vec3(1, 0, z), Vec3(1, 1, z), Vec3(0, 1, z)};
  m.faces = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TriangleMesh upright_square_across() {
  TriangleMesh m;
  m.vertices = {Vec3(0.5, 0, -0.5), Vec3(0.5, 1, -0.5), Vec3(0.5, 1, 0.5), Vec3(0.5, 0, 0.5)};
  m.faces = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

}  // namespace

TEST(LeafContact, NothingPlacedMeetsNothing) {
  const OrganObstacles none;
  const MeshContact c = none.contact(square(0.0), 1.0);
  EXPECT_EQ(c.crossing_faces, 0u);
  EXPECT_FALSE(c.interpenetrates);
  EXPECT_TRUE(std::isinf(c.min_distance));
}

TEST(LeafContact, ParallelSheetsAreTheirGapApart) {
  OrganObstacles placed;
  placed.add(square(0.0));
  const MeshContact apart = placed.contact(square(0.001), 0.0005);
  EXPECT_EQ(apart.crossing_faces, 0u);
  EXPECT_NEAR(apart.min_distance, 0.001, 1e-12);
  EXPECT_FALSE(apart.interpenetrates);
  // Closer than the clearance (a blade's thickness): inside one another.
  EXPECT_TRUE(placed.contact(square(0.001), 0.002).interpenetrates);
}

TEST(LeafContact, CrossingSheetsCountTheirCrossingFaces) {
  OrganObstacles placed;
  placed.add(square(0.0));
  const MeshContact c = placed.contact(upright_square_across(), 0.0);
  EXPECT_EQ(c.crossing_faces, 2u);  // both of the upright square's triangles pass through the plane's
  EXPECT_TRUE(c.interpenetrates);
  // Lifted clear of the plane (its lowest edge 0.1 above): no crossing, and
  // the least vertex distance is that lift.
  TriangleMesh lifted = upright_square_across();
  for (auto& v : lifted.vertices) v.z() += 0.6;
  const MeshContact d = placed.contact(lifted, 0.0);
  EXPECT_EQ(d.crossing_faces, 0u);
  EXPECT_NEAR(d.min_distance, 0.1, 1e-12);
}

namespace {

// tests/support's one-leaf plant (a flat elliptic blade, L = 0.2, W = 0.1,
// on a straight stem), the stem round (6 mm radius), both blades 0.3 mm
// thick, leaving the stem at 0.08 m: the first horizontal at azimuth 0, the
// second at `azimuth_deg`, `elevation_deg` above horizontal.
PlantSpec two_leaf_plant(double azimuth_deg, double elevation_deg, bool separate) {
  PlantSpec p = tb::test::one_leaf_plant();
  p.stem.semi_minor_base = p.stem.semi_minor_top = p.stem.semi_major_base;
  p.leaves[0].thickness = 0.0003;
  p.placements[0].height = 0.08;
  LeafSpec second = p.leaves[0];
  second.pose.elevation_deg = elevation_deg;
  p.leaves.push_back(second);
  p.placements.push_back({0.08, azimuth_deg});
  p.separate_leaves = separate;
  return p;
}

double base_azimuth_deg(const LeafModel& m) {
  const Vec3 b = *m.key_points.base;
  return std::atan2(b.y(), b.x()) * 180.0 / std::numbers::pi;
}

// b's blade through a's, or (clearance > 0) closer to it than `clearance`.
bool blades_cross(const LeafModel& a, const LeafModel& b, double clearance = 0.0) {
  OrganObstacles placed;
  placed.add(a.blade);
  return placed.contact(b.blade, clearance).interpenetrates;
}

}  // namespace

TEST(LeafContact, ALeafDrawnThroughAnotherIsCountedWhenOff) {
  const PlantModel plant = build_plant(two_leaf_plant(0.0, 20.0, false));
  EXPECT_EQ(plant.leaves_crossing, 1);
  EXPECT_EQ(plant.leaves_turned, 0);
  EXPECT_TRUE(blades_cross(plant.leaves[0], plant.leaves[1]));
  EXPECT_NEAR(base_azimuth_deg(plant.leaves[1]), 0.0, 1e-9);
}

TEST(LeafContact, ALeafDrawnThroughAnotherIsTurnedToTheFirstClearAzimuth) {
  const PlantModel plant = build_plant(two_leaf_plant(0.0, 20.0, true));
  EXPECT_EQ(plant.leaves_crossing, 0);
  EXPECT_EQ(plant.leaves_turned, 1);
  EXPECT_FALSE(blades_cross(plant.leaves[0], plant.leaves[1], 0.0003));
  // Turned by a whole number of 5-degree steps, at most 90 degrees; the
  // same leaf one step less far round still crosses the first or lies
  // closer to it than its thickness.
  const double turn = base_azimuth_deg(plant.leaves[1]);
  const double steps = std::abs(turn) / 5.0;
  EXPECT_NEAR(steps, std::round(steps), 1e-6);
  EXPECT_GE(std::abs(turn), 5.0 - 1e-6);
  EXPECT_LE(std::abs(turn), 90.0 + 1e-6);
  const double back = turn - std::copysign(5.0, turn);
  const PlantModel closer = build_plant(two_leaf_plant(back, 20.0, false));
  EXPECT_TRUE(blades_cross(closer.leaves[0], closer.leaves[1], 0.0003)) << "a turn of " << back << " deg already clears";
  // The truth follows the leaf where it stands: its own blade is unchanged.
  EXPECT_NEAR(plant.leaves[1].truth.at(Trait::LeafArea), plant.leaves[0].truth.at(Trait::LeafArea), 1e-12);
}

TEST(LeafContact, LeavesClearOfOneAnotherStandAsDrawn) {
  const PlantModel off = build_plant(two_leaf_plant(180.0, 20.0, false));
  const PlantModel on = build_plant(two_leaf_plant(180.0, 20.0, true));
  EXPECT_EQ(on.leaves_turned, 0);
  EXPECT_EQ(on.leaves_crossing, 0);
  EXPECT_EQ(off.leaves_crossing, 0);
  EXPECT_EQ(on.scene.mesh.vertices, off.scene.mesh.vertices);
  EXPECT_EQ(on.truth, off.truth);
}

TEST(LeafContact, SeparatedOrnamentalsCrossNowhere) {
  // The presets' potted ornamentals drawn with separate_leaves on: every
  // leaf checked against every other leaf, in both orders, afterwards.
  for (auto kind : {PlantKind::Maranta, PlantKind::Dieffenbachia}) {
    Rng rng(7);
    PlantDraw draw{kind, 50, kind == PlantKind::Maranta ? 23 : 10};
    draw.separate_leaves = true;
    const PlantModel plant = build_plant(random_plant_spec(draw, rng));
    EXPECT_EQ(plant.leaves_crossing, 0) << plant_kind_name(kind);
    for (std::size_t i = 0; i < plant.leaves.size(); ++i)
      for (std::size_t j = 0; j < plant.leaves.size(); ++j) {
        if (i == j) continue;
        EXPECT_FALSE(blades_cross(plant.leaves[i], plant.leaves[j]))
            << plant_kind_name(kind) << ": leaves " << i + 1 << " and " << j + 1 << " cross";
      }
  }
}
