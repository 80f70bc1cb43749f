// The plant-point selection rule of plant_point_selection.hpp.
#include "methods/common/plant_point_selection.hpp"

#include "core/organ.hpp"

namespace tb {

const OptionTable<PlantPointOptions>& PlantPointOptions::table() {
  using O = PlantPointOptions;
  static const auto t = OptionTable<O>().flag(
      "blades_only", &O::blades_only, "labelled clouds: leaves only, without stem (1) and petioles (-5)",
      "ours: lettuce-kinect measures the whole segmented plant; the trait definitions count blades only");
  return t;
}

void PlantPoints::add_details(std::map<std::string, double>& details) const {
  details["plant_points"] = static_cast<double>(points.size());
  details["cloud_points"] = static_cast<double>(cloud_points);
}

PlantPoints plant_points(const PointCloud& cloud, bool blades_only, const std::string& method) {
  cloud.validate(method);
  PlantPoints out;
  out.cloud_points = cloud.size();
  if (!cloud.has_labels()) {
    out.points = cloud.points;
    out.note = "points: all (no labels)";
    return out;
  }
  out.points.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const int l = cloud.labels[i];
    const bool keep = organ::is_leaf(l) || (!blades_only && (l == organ::stem || l == organ::petiole));
    if (keep) out.points.push_back(cloud.points[i]);
  }
  out.note = blades_only ? "points: leaves (labels >= 2)" : "points: leaves (labels >= 2), stem (1), petioles (-5)";
  return out;
}

}  // namespace tb
