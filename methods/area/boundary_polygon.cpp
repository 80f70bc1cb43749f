// area.boundary_polygon: lw.boundary_polygon's polygon area under the area
// family's id (see boundary_polygon.hpp).
#include "methods/area/boundary_polygon.hpp"

#include <cmath>
#include <fmt/format.h>
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace tb {
namespace {

constexpr const char* kId = "area.boundary_polygon";
constexpr std::string_view kLwId = "lw.boundary_polygon";

const OptionBinder<BoundaryPolygonOptions>& binder() {
  static const OptionBinder<BoundaryPolygonOptions> b = [] {
    OptionBinder<BoundaryPolygonOptions> o;
    o.option("strip_width", &BoundaryPolygonOptions::strip_width, 1e-5, 1.0, "m",
             "t_x: width of the strips along the leaf's length", "corn-tof 2.4.2, Alg. 4; t_x = 0.002 m in 3.4");
    o.option("min_strip_spacings", &BoundaryPolygonOptions::min_strip_spacings, 0.0, 100.0, "",
             "strips at least this many median nearest-neighbour spacings wide (sparse clouds); 0 = t_x always",
             "ours (lw.boundary_polygon): corn-tof's clouds were MLS-resampled and dense");
    return o;
  }();
  return b;
}

}  // namespace

AreaBoundaryPolygonResult area_boundary_polygon(const PointCloud& leaf, const BoundaryPolygonOptions& options) {
  if (!(options.min_strip_spacings >= 0.0) || !std::isfinite(options.min_strip_spacings))
    fail(fmt::format("{}: min_strip_spacings must be >= 0, got {}", kId, options.min_strip_spacings));
  BoundaryPolygonResult r;
  try {
    r = lw_boundary_polygon(leaf, options);
  } catch (const Error& e) {
    // The shared computation names itself; the caller asked for this id.
    std::string message = e.what();
    if (message.starts_with(kLwId)) message.replace(0, kLwId.size(), kId);
    throw Error(e.kind(), message);
  }
  return {r.leaf_area, r.strip_width, r.strips};
}

void register_area_boundary_polygon(MethodCatalogue& registry) {
  Method m;
  m.id = kId;
  m.level = Level::Leaf;
  m.traits = {Trait::LeafArea};
  m.citation = {"corn-tof", "2.4.2, Alg. 4 (area of the boundary polygon's tessellation)"};
  m.summary = "area of the strip boundary polygon (t_x = 2 mm): follows a bend along the length, takes the chord "
              "across a cupped leaf; one-sided on two-layer scans";
  m.options = binder().specs();
  m.measure = [](const Sample& s, const MethodCall& call) {
    const auto o = binder().apply(kId, call.settings);
    const auto r = area_boundary_polygon(s.cloud, o);
    Measurement out;
    out.values[Trait::LeafArea] = r.leaf_area;
    if (r.strip_width > o.strip_width)
      out.notes.push_back(fmt::format("strips widened beyond t_x to {:.3g} mm (sparse cloud)", r.strip_width * 1e3));
    return out;
  };
  registry.add(std::move(m));
}

}  // namespace tb
