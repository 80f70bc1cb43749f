// lw.geodesic_astar: lw.geodesic_dijkstra's shortest paths found by A* [49]
// with the Euclidean distance to the goal as heuristic (eggplant-lw 2.2).
// On edges weighted by the Euclidean distance the heuristic is admissible
// and consistent: the same path and length as Dijkstra's to the last bit,
// with no more vertices expanded (methods/common/graph.hpp; eggplant-lw
// reports a different R² for the two, which with this heuristic cannot
// come from the search). The graph, the key points and the biases are in
// methods/common/geodesic_paths.hpp.
//
// Preconditions: as lw.geodesic_dijkstra. Complexity likewise.
#pragma once

#include "core/sample.hpp"
#include "methods/common/geodesic_paths.hpp"
#include "methods/method.hpp"

namespace tb {

[[nodiscard]] GeodesicResult lw_geodesic_astar(const Sample& leaf, const GeodesicOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method lw_geodesic_astar_method();

}  // namespace tb
