#include "methods/lw/geodesic_dijkstra.hpp"

namespace tb {
namespace {
constexpr const char* kId = "lw.geodesic_dijkstra";
}

GeodesicResult lw_geodesic_dijkstra(const Sample& leaf, const GeodesicOptions& options) {
  GeodesicOptions::table().check(options);
  return geodesic_leaf_paths(leaf, GeodesicSearch::Dijkstra, options, GeodesicSmoothing::none(), kId);
}

Method lw_geodesic_dijkstra_method() {
  return make_method<GeodesicOptions>(
      {.id = kId,
       .level = Level::Leaf,
       .traits = {Trait::LeafLength, Trait::LeafWidth},
       .citation = {"eggplant-lw", "2.2"},
       .summary =
           "shortest path between the key points over a kNN graph of the points, Dijkstra (zigzags through noise)"},
      [](const Sample& s, const GeodesicOptions& o) { return geodesic_measurement(lw_geodesic_dijkstra(s, o), o); });
}

}  // namespace tb
