// Fixtures the corn stem, leaf-cut, height and angle tests share (defined
// in corn_plants.cpp beside this file).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/sample.hpp"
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

// A leaf blade: the plane through the stem axis point (0, 0, z0) spanned by
// t = (sin a, 0, cos a) (a from the vertical axis) and w = (0, 1, 0), for
// s in [s0, s1] along t and |v| <= half_width, on a grid of `step`. Its
// angle with the axis z is a.
std::vector<Vec3> leaf_strip(double angle_deg, double z0, double s0, double s1, double half_width, double step);

// The leaves of a corn plant that have a leaf_angle truth, each as a leaf
// sample: its points by their true label, the plant's stem points (true
// labels) as the part "stem".
struct CornLeaf {
  Sample sample;
  std::size_t index = 0;  // 0-based, into the model's leaves
  double truth = 0.0;     // deg, leaf_angle
};
std::vector<CornLeaf> corn_leaves(const CornPlant& plant);

}  // namespace tb::test
