// The plant-point selection rule of plant_points.hpp.
#include "methods/volume/plant_points.hpp"

#include <fmt/format.h>

namespace tb {
namespace {
// The dataset label convention (synthetic/scene.hpp, namespace organ, which
// follows the labelled real maize scans). Repeated here so that methods do
// not depend on the synthetic layer; the tests select from a labelled
// synthetic lettuce with organ:: and compare counts.
constexpr int kStem = 1;
constexpr int kPetiole = -5;
constexpr bool is_leaf(int label) { return label >= 2; }
}  // namespace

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
    const bool keep = is_leaf(l) || (!blades_only && (l == kStem || l == kPetiole));
    if (keep) out.points.push_back(cloud.points[i]);
  }
  out.note = blades_only ? fmt::format("points: leaves (labels >= 2): {} of {}", out.points.size(), cloud.size())
                         : fmt::format("points: leaves (labels >= 2), stem (1), petioles (-5): {} of {}",
                                       out.points.size(), cloud.size());
  return out;
}

}  // namespace tb
