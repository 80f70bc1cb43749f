// lw.geodesic_dijkstra: leaf length and width as the shortest paths over the
// leaf points between the length key points and between the width key
// points, found by Dijkstra [50] (eggplant-lw 2.2). The graph, the key
// points, what the path measures and its two biases (graph stretch, noise
// zigzag) are in methods/common/geodesic_paths.hpp, shared with
// lw.geodesic_astar and lw.geodesic_dijkstra_smoothed.
//
// Preconditions: at least 3 points, not all coincident, not collinear; the
// key points of each trait connected in the graph. Complexity O(n log n)
// for the graph, O((V + E) log V) per path.
#pragma once

#include "core/sample.hpp"
#include "methods/common/geodesic_paths.hpp"
#include "methods/method.hpp"

namespace tb {

[[nodiscard]] GeodesicResult lw_geodesic_dijkstra(const Sample& leaf, const GeodesicOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method lw_geodesic_dijkstra_method();

}  // namespace tb
