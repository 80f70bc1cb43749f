#include "methods/lw/geodesic_astar.hpp"

namespace tb {
namespace {
constexpr const char* kId = "lw.geodesic_astar";
}

GeodesicResult lw_geodesic_astar(const Sample& leaf, const GeodesicOptions& options) {
  GeodesicOptions::table().check(options);
  return geodesic_leaf_paths(leaf, GeodesicSearch::AStar, options, GeodesicSmoothing::none(), kId);
}

Method lw_geodesic_astar_method() {
  return make_method<GeodesicOptions>(
      {.id = kId,
       .level = Level::Leaf,
       .traits = {Trait::LeafLength, Trait::LeafWidth},
       .citation = {"eggplant-lw", "2.2"},
       .summary = "the same path by A* with the Euclidean heuristic: Dijkstra's length, fewer vertices expanded"},
      [](const Sample& s, const GeodesicOptions& o) { return geodesic_measurement(lw_geodesic_astar(s, o), o); });
}

}  // namespace tb
