// Which points of a plant sample the plant-level area and volume methods
// measure (lettuce-kinect 2.4-2.6 measure "the denoised plant": the points
// that its colour segmentation, 2.3, kept as plant, after noise reduction).
//
// The rule (ours, stated in every measurement's notes):
//   - a cloud with labels (core/organ.hpp organ labels, the dataset's plant
//     rows hold the whole scan): the leaves (labels >= 2), the stem (1) and
//     the petioles (-5), i.e. what a colour segmentation keeps as plant;
//     pot, soil, turntable and background are dropped. With blades_only,
//     the leaves alone (the trait definitions count blades only; the stem
//     then no longer adds its ~1 % of a lettuce's surface).
//   - a cloud without labels: every point (the caller has segmented it).
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "methods/options.hpp"

namespace tb {

// The option every plant-level area and volume method shares.
struct PlantPointOptions {
  bool blades_only = false;
  [[nodiscard]] static const OptionTable<PlantPointOptions>& table();
};

struct PlantPoints {
  std::vector<Vec3> points;    // m, in cloud order
  std::size_t cloud_points = 0;  // points of the cloud they were taken from
  std::string note;            // the rule applied, e.g. "points: leaves (labels >= 2), stem (1), petioles (-5)"
  // "plant_points" (kept) and "cloud_points" into a measurement's details.
  void add_details(std::map<std::string, double>& details) const;
};

// Throws tb::Error (Input) naming `method` when the cloud's attributes are
// inconsistent (cloud.validate).
[[nodiscard]] PlantPoints plant_points(const PointCloud& cloud, bool blades_only, const std::string& method);

}  // namespace tb
