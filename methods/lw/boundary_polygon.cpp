#include "methods/lw/boundary_polygon.hpp"

namespace tb {
namespace {
constexpr const char* kId = "lw.boundary_polygon";
}

BoundaryPolygonResult lw_boundary_polygon(const PointCloud& leaf, const BoundaryPolygonOptions& options) {
  BoundaryPolygonOptions::table().check(options);
  return boundary_polygon(leaf.points, options, kId);
}

Method lw_boundary_polygon_method() {
  return make_method<BoundaryPolygonOptions>(
      {.id = kId,
       .level = Level::Leaf,
       .traits = {Trait::LeafLength, Trait::LeafArea},
       .citation = {"corn-tof", "2.4.2, Alg. 4"},
       .summary = "half the perimeter of the strip boundary polygon (a strap-leaf length) and its area"},
      [](const Sample& s, const BoundaryPolygonOptions& o) {
        const auto r = lw_boundary_polygon(s.cloud, o);
        Measurement out;
        out.values[Trait::LeafLength] = r.leaf_length;
        out.values[Trait::LeafArea] = r.leaf_area;
        out.details["strip_width_m"] = r.strip_width;
        out.details["strips"] = static_cast<double>(r.strips);
        if (r.widened(o))
          out.notes.push_back("strips widened beyond t_x to min_strip_spacings point spacings (sparse cloud)");
        return out;
      });
}

}  // namespace tb
