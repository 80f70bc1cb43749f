// Fixtures the corn stem, leaf-cut, height and angle tests share (defined
// in tests/methods/stem/slice_ellipse_test.cpp).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"

namespace tb::test {

// A synthetic plant of `preset` scanned by `sensor`, cached; and its
// plant-only cloud (stem, leaves, petioles: no pot, soil, turntable, wall).
struct CornPlant {
  SyntheticSample sample;
  PointCloud plant;
};
const CornPlant& corn_plant(const std::string& preset, int index, SensorKind sensor, double density);

// Points on the lateral surface of a vertical elliptic cylinder: semi-axes
// a >= b, major axis at `angle` rad, centre (cx, cy), z in [z0, z1],
// rings every `dz`, `around` points per ring, optional isotropic noise.
std::vector<Vec3> elliptic_cylinder(double a, double b, double angle, Eigen::Vector2d centre, double z0, double z1,
                                    double dz, int around, double noise = 0.0, std::uint64_t seed = 1);

}  // namespace tb::test
