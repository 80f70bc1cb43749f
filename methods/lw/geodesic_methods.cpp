// Registration of the geodesic length and width methods (eggplant-lw 2.2):
// lw.geodesic_dijkstra and lw.geodesic_astar as in the paper, and our
// lw.geodesic_dijkstra_smoothed. The methods are in geodesic.{hpp,cpp}.
#include <fmt/format.h>

#include "methods/lw/geodesic.hpp"

namespace tb {
namespace {

// The graph and key-point options every geodesic method shares, bound once
// for each Options struct (the defaults live in GeodesicOptions only).
template <class Opts>
void bind_graph_options(OptionBinder<Opts>& b) {
  b.option("neighbours", static_cast<int Opts::*>(&GeodesicOptions::neighbours), 2, 64, "count",
           "k of the symmetrised k-nearest-neighbour graph the path runs on",
           "ours: the paper names no graph; 8 is the largest k that never jumped a fold 4 point spacings wide; "
           "its paths are about 4 % too long (tests/methods/geodesic_zigzag_test.cpp, GeodesicSensitivity)")
      .option("graph_radius", static_cast<double Opts::*>(&GeodesicOptions::graph_radius), 0.0, 1.0, "m",
              "> 0: join every pair of points closer than this instead of the kNN graph",
              "ours: the radius graph is the common alternative")
      .option("fragment_share", static_cast<double Opts::*>(&GeodesicOptions::fragment_share), 0.0, 0.5, "",
              "largest share of points outside the graph's largest component that is ignored as fragments "
              "(key points snapped into the largest component)",
              "ours: the paper's leaves were cleaned by hand; real scans carry stray clusters (1 % on a real "
              "soybean leaf)")
      .option("use_sample_key_points", static_cast<bool Opts::*>(&GeodesicOptions::use_sample_key_points), 0, 1, "",
              "key points from the sample when it has them, else the automatic PCA box rule",
              "eggplant-lw 2.2 (p_lstart picked by hand)");
}

Measurement to_measurement(const GeodesicResult& r, std::string graph_note) {
  Measurement out;
  out.values[Trait::LeafLength] = r.leaf_length;
  out.values[Trait::LeafWidth] = r.leaf_width;
  out.notes.push_back(r.key_points.note());
  out.notes.push_back(std::move(graph_note));
  if (r.moved_off_fragment) out.notes.push_back("key points: snapped into the largest graph component (fragments ignored)");
  return out;
}

std::string graph_note(const GeodesicOptions& o) {
  return o.graph_radius > 0.0 ? fmt::format("graph: radius {:g} mm", o.graph_radius * 1e3)
                              : fmt::format("graph: symmetric {}-NN", o.neighbours);
}

void add_plain(MethodCatalogue& registry, const char* id, const char* summary,
               GeodesicResult (*fn)(const Sample&, const GeodesicOptions&)) {
  static const OptionBinder<GeodesicOptions> binder = [] {
    OptionBinder<GeodesicOptions> b;
    bind_graph_options(b);
    return b;
  }();
  Method m;
  m.id = id;
  m.level = Level::Leaf;
  m.traits = {Trait::LeafLength, Trait::LeafWidth};
  m.citation = {"eggplant-lw", "2.2"};
  m.summary = summary;
  m.options = binder.specs();
  m.measure = [id = std::string(id), fn](const Sample& s, const MethodCall& call) {
    const auto o = binder.apply(id, call.settings);
    return to_measurement(fn(s, o), graph_note(o));
  };
  registry.add(std::move(m));
}

}  // namespace

void register_lw_geodesic_methods(MethodCatalogue& registry) {
  add_plain(registry, "lw.geodesic_dijkstra",
            "shortest path between the key points over a kNN graph of the points, Dijkstra (zigzags through noise)",
            &lw_geodesic_dijkstra);
  add_plain(registry, "lw.geodesic_astar",
            "the same path by A* with the Euclidean heuristic: Dijkstra's length, fewer vertices expanded",
            &lw_geodesic_astar);

  static const OptionBinder<SmoothedGeodesicOptions> smoothed = [] {
    OptionBinder<SmoothedGeodesicOptions> b;
    bind_graph_options(b);
    b.option("path_smoothing_vertices", &SmoothedGeodesicOptions::path_smoothing_vertices, 0, 50, "count",
             "half-window of the moving average over the path's vertices (0: none)",
             "ours: 4 leaves ±1.3 % from 0 to 3 mm of noise at 1-4 points/mm² (tests/methods/geodesic_zigzag_test.cpp, "
             "GeodesicZigzag)")
        .option("smoothing_passes", &SmoothedGeodesicOptions::smoothing_passes, 0, 10, "count",
                "passes projecting every point onto its neighbourhood's plane before the search (0: none)",
                "ours: off; removes the noise zigzag but not the graph stretch, and shrinks the leaf at >= 2 mm noise")
        .option("smoothing_neighbours", &SmoothedGeodesicOptions::smoothing_neighbours, 3, 100, "count",
                "neighbours of each local plane fit", "ours: 24 averages the normal noise down about fivefold");
    return b;
  }();
  constexpr const char* kSmoothed = "lw.geodesic_dijkstra_smoothed";
  Method m;
  m.id = kSmoothed;
  m.level = Level::Leaf;
  m.traits = {Trait::LeafLength, Trait::LeafWidth};
  m.citation = {"eggplant-lw", "2.2 (Dijkstra; smoothing ours)"};
  m.summary = "ours: lw.geodesic_dijkstra, its path smoothed by a moving average (no noise zigzag, no graph stretch)";
  m.options = smoothed.specs();
  m.measure = [](const Sample& s, const MethodCall& call) {
    const auto o = smoothed.apply(kSmoothed, call.settings);
    auto out = to_measurement(lw_geodesic_dijkstra_smoothed(s, o), graph_note(o));
    if (o.path_smoothing_vertices > 0)
      out.notes.push_back(fmt::format("ours: path smoothed by a moving average over {} vertices",
                                      2 * o.path_smoothing_vertices + 1));
    if (o.smoothing_passes > 0)
      out.notes.push_back(fmt::format("ours: cloud projected onto local planes first ({} neighbours, {} pass{})",
                                      o.smoothing_neighbours, o.smoothing_passes, o.smoothing_passes == 1 ? "" : "es"));
    return out;
  };
  registry.add(std::move(m));
}

}  // namespace tb
