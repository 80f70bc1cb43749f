#include "methods/lw/geodesic_dijkstra_smoothed.hpp"

#include <fmt/format.h>

namespace tb {
namespace {
constexpr const char* kId = "lw.geodesic_dijkstra_smoothed";
}

const OptionTable<SmoothedGeodesicOptions>& SmoothedGeodesicOptions::table() {
  static const auto t = OptionTable<SmoothedGeodesicOptions>()
                            .include(GeodesicOptions::table())
                            .include(GeodesicSmoothing::table());
  return t;
}

GeodesicResult lw_geodesic_dijkstra_smoothed(const Sample& leaf, const SmoothedGeodesicOptions& options) {
  SmoothedGeodesicOptions::table().check(options);
  return geodesic_leaf_paths(leaf, GeodesicSearch::Dijkstra, options, options, kId);
}

Method lw_geodesic_dijkstra_smoothed_method() {
  return make_method<SmoothedGeodesicOptions>(
      {.id = kId,
       .level = Level::Leaf,
       .traits = {Trait::LeafLength, Trait::LeafWidth},
       .citation = {"eggplant-lw", "2.2 (Dijkstra; smoothing ours)"},
       .summary =
           "ours: lw.geodesic_dijkstra, its path smoothed by a moving average (no noise zigzag, no graph stretch)"},
      [](const Sample& s, const SmoothedGeodesicOptions& o) {
        auto out = geodesic_measurement(lw_geodesic_dijkstra_smoothed(s, o), o);
        if (o.path_smoothing_vertices > 0)
          out.notes.push_back(fmt::format("ours: path smoothed by a moving average over {} vertices",
                                          2 * o.path_smoothing_vertices + 1));
        if (o.smoothing_passes > 0)
          out.notes.push_back(fmt::format("ours: cloud projected onto local planes first ({} neighbours, {} pass{})",
                                          o.smoothing_neighbours, o.smoothing_passes,
                                          o.smoothing_passes == 1 ? "" : "es"));
        return out;
      });
}

}  // namespace tb
