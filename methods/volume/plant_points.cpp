// The plant-point selection rule of plant_points.hpp.
#include "methods/volume/plant_points.hpp"

#include <fmt/format.h>

#include "core/organ.hpp"

namespace tb {

PlantPoints plant_points(const PointCloud& cloud, bool blades_only, const std::string& method) {
  cloud.validate(method);
  PlantPoints out;
  if (!cloud.has_labels()) {
    out.points = cloud.points;
    out.note = fmt::format("points: all {} (no labels)", cloud.size());
    return out;
  }
  out.points.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const int l = cloud.labels[i];
    const bool keep = organ::is_leaf(l) || (!blades_only && (l == organ::stem || l == organ::petiole));
    if (keep) out.points.push_back(cloud.points[i]);
  }
  out.note = blades_only ? fmt::format("points: leaves (labels >= 2): {} of {}", out.points.size(), cloud.size())
                         : fmt::format("points: leaves (labels >= 2), stem (1), petioles (-5): {} of {}",
                                       out.points.size(), cloud.size());
  return out;
}

}  // namespace tb
