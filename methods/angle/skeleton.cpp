#include "methods/angle/skeleton.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <queue>

#include "core/error.hpp"
#include "methods/stage.hpp"
#include "methods/common/graph.hpp"

namespace tb {
namespace {

constexpr const char* kId = "angle.skeleton";

// Single-source Dijkstra over the whole graph.
std::vector<double> distances_from(const NeighbourhoodGraph& g, std::uint32_t start) {
  std::vector<double> d(g.vertex_count(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  d[start] = 0.0;
  heap.emplace(0.0, start);
  while (!heap.empty()) {
    const auto [dv, v] = heap.top();
    heap.pop();
    if (dv > d[v]) continue;
    for (std::size_t a = g.offsets[v]; a < g.offsets[v + 1]; ++a) {
      const double nd = dv + g.weights[a];
      const auto t = g.targets[a];
      if (nd < d[t]) {
        d[t] = nd;
        heap.emplace(nd, t);
      }
    }
  }
  return d;
}

}  // namespace

const OptionTable<SkeletonAngleOptions>& SkeletonAngleOptions::table() {
  using O = SkeletonAngleOptions;
  static const auto t =
      OptionTable<O>()
          .option("neighbours", &O::neighbours, Range::closed(1, 100), "count", "k of the leaf's kNN graph",
                  "ours: the paper's skeleton is Jalba et al. (2013)")
          .option("bin", &O::bin, Range::open_closed(0.0, 1.0), "m", "width of the geodesic level sets (skeleton nodes)",
                  "ours")
          .option("initial_length", &O::initial_length, Range::open_closed(0.0, 10.0), "m",
                  "skeleton length whose direction is the leaf's", "ours: the 0.05 m of corn-tof 3.4's plane fit")
          .include(StemAxisOptions::table());
  return t;
}

SkeletonAngleResult angle_skeleton(std::span<const Vec3> leaf, const Line3& axis, const SkeletonAngleOptions& o) {
  SkeletonAngleOptions::table().check(o);
  if (leaf.size() < 3) fail(fmt::format("need at least 3 leaf points, got {}", leaf.size()));
  SkeletonAngleResult r;
  r.axis = axis;
  const auto start = static_cast<std::uint32_t>(leaf_junction(leaf, axis));
  r.junction = leaf[start];
  NeighbourhoodGraphOptions go;
  go.neighbours = o.neighbours;
  const NeighbourhoodGraph g = neighbourhood_graph(leaf, go, kId);
  const std::vector<double> dist = distances_from(g, start);
  std::map<long, std::pair<Vec3, std::size_t>> bins;  // level set -> (sum, count)
  for (std::size_t i = 0; i < leaf.size(); ++i) {
    if (!std::isfinite(dist[i])) continue;
    auto& b = bins[static_cast<long>(std::floor(dist[i] / o.bin))];
    if (b.second == 0) b.first = Vec3::Zero();
    b.first += leaf[i];
    ++b.second;
  }
  std::vector<Vec3> initial;
  for (const auto& [level, b] : bins) {
    const Vec3 c = b.first / static_cast<double>(b.second);
    r.nodes.push_back(c);
    if ((static_cast<double>(level) + 0.5) * o.bin <= o.initial_length) initial.push_back(c);
  }
  if (initial.size() < 2)
    fail(fmt::format("{} skeleton nodes within initial_length = {} m of the junction, the direction needs 2",
                     initial.size(), o.initial_length));
  Vec3 dir = initial.back() - initial.front();
  if (initial.size() >= 3) {
    const Line3 l = pca_line(initial, Vec3::UnitZ(), kId);
    dir = l.direction.dot(dir) < 0 ? Vec3(-l.direction) : l.direction;
  }
  if (!(dir.norm() > 0.0)) fail("the skeleton's first nodes coincide");
  r.direction = dir.normalized();
  r.leaf_angle = line_angle_deg(r.direction, axis.direction);
  return r;
}

Method angle_skeleton_method() {
  return make_method<SkeletonAngleOptions>(
      {.id = kId,
       .level = Level::Leaf,
       .traits = {Trait::LeafAngle},
       .citation = {"corn-tof", "3.4 (baseline, Table 2)"},
       .summary = "geodesic level-set skeleton of the leaf from its junction; angle of its first 5 cm to the stem axis",
       .needs_parts = {kPartStemAxis, kPartStem}},
      [](const Sample& sample, const SkeletonAngleOptions& o) {
        std::string axis_source;
        const Line3 axis = leaf_stem_axis(sample, o, kId, &axis_source);
        const SkeletonAngleResult r = angle_skeleton(sample.cloud.points, axis, o);
        Measurement out;
        out.values[Trait::LeafAngle] = r.leaf_angle;
        out.details["skeleton_nodes"] = static_cast<double>(r.nodes.size());
        out.details["junction_x_m"] = r.junction.x();
        out.details["junction_y_m"] = r.junction.y();
        out.details["junction_z_m"] = r.junction.z();
        out.notes.push_back("stem axis: " + axis_source);
        return out;
      });
}

}  // namespace tb
