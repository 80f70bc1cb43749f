#include "methods/volume/mesh_total.hpp"

#include "methods/volume/plant_points.hpp"

namespace tb {
namespace {
constexpr const char* kId = "area.mesh_total";
}

MeshTotalResult area_mesh_total(std::span<const Vec3> points, const MeshTotalOptions& options) {
  MeshTotalResult r;
  r.mesh = plant_mesh(points, options, kId);
  r.total_leaf_area = r.mesh.mesh.area();
  return r;
}

void register_area_mesh_total(MethodCatalogue& registry) {
  static const OptionBinder<MeshTotalOptions> binder = [] {
    OptionBinder<MeshTotalOptions> b;
    bind_plant_mesh_options(b);
    b.option("blades_only", &MeshTotalOptions::blades_only, 0, 1, "",
             "labelled clouds: leaves only, without stem (1) and petioles (-5)", "ours");
    return b;
  }();
  Method m;
  m.id = kId;
  m.level = Level::Plant;
  m.traits = {Trait::TotalLeafArea};
  m.citation = {"lettuce-kinect", "2.4.2, 2.6.2"};
  m.summary = "sum of the triangle areas of the leaf mesh (minimum-enclosing-ball triangles, filtered, smoothed)";
  m.options = binder.specs();
  m.measure = [](const Sample& s, const MethodCall& call) {
    const auto o = binder.apply(kId, call.settings);
    const auto pts = plant_points(s.cloud, o.blades_only, kId);
    const auto r = area_mesh_total(pts.points, o);
    Measurement out;
    out.values[Trait::TotalLeafArea] = r.total_leaf_area;
    out.notes = {pts.note, r.mesh.stats.text(), "one-sided only where each leaf is one layer of points"};
    return out;
  };
  registry.add(std::move(m));
}

}  // namespace tb
