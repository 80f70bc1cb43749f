#pragma once
// Plants whose truth is known in closed form, shared by the plant tests.
#include "synthetic/plant.hpp"

namespace tb::test {

// One flat, horizontal elliptic blade (L = 0.2, W = 0.1) leaving a straight
// vertical stem (semi-axes 6 and 4 mm) at its top (0.1 m), in a pot, no
// backdrop: every truth in closed form.
inline PlantSpec one_leaf_plant() {
  PlantSpec p;
  p.crop = Crop::Maize;
  p.pot = PotSpec{};
  p.stem.base = Vec3(0, 0, p.pot->soil_height);
  p.stem.length = 0.1;
  p.stem.semi_major_base = p.stem.semi_major_top = 0.006;
  p.stem.semi_minor_base = p.stem.semi_minor_top = 0.004;
  LeafSpec leaf;
  leaf.shape.length = 0.2;
  leaf.shape.width = 0.1;
  leaf.pose.elevation_deg = 0.0;
  p.leaves.push_back(leaf);
  p.placements.push_back({0.1, 0.0});
  p.backdrop = false;
  return p;
}

}  // namespace tb::test
