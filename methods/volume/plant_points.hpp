// Which points of a plant sample the plant-level area and volume methods
// measure (lettuce-kinect 2.4-2.6 measure "the denoised plant": the points
// that its colour segmentation, 2.3, kept as plant, after noise reduction).
//
// The rule (ours, stated in every measurement's notes):
//   - a cloud with labels (synthetic/scene.hpp organ labels, the dataset's
//     plant rows hold the whole scan): the leaves (labels >= 2), the stem (1)
//     and the petioles (-5), i.e. what a colour segmentation keeps as plant;
//     pot, soil, turntable and background are dropped. With blades_only,
//     the leaves alone (the trait definitions count blades only; the stem
//     then no longer adds its ~1 % of a lettuce's surface).
//   - a cloud without labels: every point (the caller has segmented it).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace tb {

struct PlantPoints {
  std::vector<Vec3> points;  // m, in cloud order
  std::string note;          // e.g. "points: leaves (>= 2), stem (1), petioles (-5): 1200 of 5000 (labels)"
};

// Throws tb::Error (Input) naming `method` when the cloud's attributes are
// inconsistent (cloud.validate).
[[nodiscard]] PlantPoints plant_points(const PointCloud& cloud, bool blades_only, const std::string& method);

}  // namespace tb
