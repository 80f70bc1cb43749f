// area.mesh_total: the summed triangle areas of the plant's leaf mesh (see
// mesh_total.hpp).
#include "methods/area/mesh_total.hpp"

namespace tb {
namespace {
constexpr const char* kId = "area.mesh_total";
}

const OptionTable<MeshTotalOptions>& MeshTotalOptions::table() {
  static const auto t =
      OptionTable<MeshTotalOptions>().include(PlantMeshOptions::table()).include(PlantPointOptions::table());
  return t;
}

MeshTotalResult area_mesh_total(std::span<const Vec3> points, const MeshTotalOptions& options) {
  MeshTotalOptions::table().check(options);
  MeshTotalResult r;
  r.mesh = plant_mesh(points, options, kId);
  r.total_leaf_area = r.mesh.mesh.area();
  return r;
}

Method area_mesh_total_method() {
  return make_method<MeshTotalOptions>(
      {.id = kId,
       .level = Level::Plant,
       .traits = {Trait::TotalLeafArea},
       .citation = {"lettuce-kinect", "2.4.2, 2.6.2"},
       .summary = "sum of the triangle areas of the leaf mesh (minimum-enclosing-ball triangles, filtered, smoothed)"},
      [](const Sample& s, const MeshTotalOptions& o) {
        const auto pts = plant_points(s.cloud, o.blades_only, kId);
        const auto r = area_mesh_total(pts.points, o);
        Measurement out;
        out.values[Trait::TotalLeafArea] = r.total_leaf_area;
        pts.add_details(out.details);
        r.mesh.stats.add_details(out.details);
        out.notes = {pts.note, "one-sided only where each leaf is one layer of points"};
        return out;
      });
}

}  // namespace tb
