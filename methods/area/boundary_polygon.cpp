#include "methods/area/boundary_polygon.hpp"

namespace tb {
namespace {
constexpr const char* kId = "area.boundary_polygon";
}

BoundaryPolygonResult area_boundary_polygon(const PointCloud& leaf, const BoundaryPolygonOptions& options) {
  BoundaryPolygonOptions::table().check(options);
  return boundary_polygon(leaf.points, options, kId);
}

Method area_boundary_polygon_method() {
  return make_method<BoundaryPolygonOptions>(
      {.id = kId,
       .level = Level::Leaf,
       .traits = {Trait::LeafArea},
       .citation = {"corn-tof", "2.4.2, Alg. 4 (area of the boundary polygon's tessellation)"},
       .summary = "area of the strip boundary polygon (t_x = 2 mm): follows a bend along the length, takes the "
                  "chord across a cupped leaf; one-sided on two-layer scans"},
      [](const Sample& s, const BoundaryPolygonOptions& o) {
        const auto r = area_boundary_polygon(s.cloud, o);
        Measurement out;
        out.values[Trait::LeafArea] = r.leaf_area;
        out.details["strip_width_m"] = r.strip_width;
        out.details["strips"] = static_cast<double>(r.strips);
        if (r.widened(o)) out.notes.push_back("strips widened beyond t_x (sparse cloud)");
        return out;
      });
}

}  // namespace tb
