// lw.geodesic_dijkstra_smoothed (ours, eggplant-lw 2.2's Dijkstra path
// smoothed; never a silent change to the paper's method): lw.geodesic_dijkstra,
// then every vertex of the path replaced by the mean of its 9 path
// neighbours (path_smoothing_vertices = 4), which removes both biases of the
// graph path (methods/common/geodesic_paths.hpp): within ±1.3 % of the
// truth from 0 to 3 mm of noise at 1-4 points/mm² (a half-window of 2
// leaves paths up to 2.5 % too long, 8 up to 1.9 % too short). It can also
// project the cloud onto local planes first (smoothing_passes; off): that
// removes the noise zigzag but not the graph stretch, and from 2 mm of
// noise at 1 point/mm² its tilted plane fits shrink the leaf; 24
// neighbours per fit average 0.5 mm noise down to about 0.1 mm (GeodesicZigzag
// in tests/methods/lw/geodesic_sweep_test.cpp prints all four). The moving
// average would also flatten real surface waves shorter than its window
// (about 9 point spacings).
//
// Preconditions: as lw.geodesic_dijkstra. Complexity likewise, plus O(n k)
// per cloud projection pass and O(path length x window) for the average.
#pragma once

#include "core/sample.hpp"
#include "methods/common/geodesic_paths.hpp"
#include "methods/method.hpp"

namespace tb {

// The graph and key-point options of every geodesic method, and the
// smoothing (methods/common/geodesic_paths.hpp).
struct SmoothedGeodesicOptions : GeodesicOptions, GeodesicSmoothing {
  [[nodiscard]] static const OptionTable<SmoothedGeodesicOptions>& table();
};

[[nodiscard]] GeodesicResult lw_geodesic_dijkstra_smoothed(const Sample& leaf,
                                                           const SmoothedGeodesicOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method lw_geodesic_dijkstra_smoothed_method();

}  // namespace tb
