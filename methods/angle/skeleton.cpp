#include "methods/angle/skeleton.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <queue>

#include "core/error.hpp"
#include "methods/common/graph.hpp"
#include "methods/method.hpp"
#include "methods/stage.hpp"

namespace tb {
namespace {

constexpr const char* kId = "angle.skeleton";

void check(const SkeletonAngleOptions& o) {
  if (o.neighbours < 1 || o.neighbours > 100)
    fail(fmt::format("{}: neighbours must lie in [1, 100], got {}", kId, o.neighbours));
  if (!(o.bin > 0.0 && o.bin <= 1.0)) fail(fmt::format("{}: bin must lie in (0, 1] m, got {}", kId, o.bin));
  if (!(o.initial_length > 0.0 && o.initial_length <= 10.0))
    fail(fmt::format("{}: initial_length must lie in (0, 10] m, got {}", kId, o.initial_length));
  if (!(o.stem_window >= 0.0 && o.stem_window <= 10.0))
    fail(fmt::format("{}: stem_window must lie in [0, 10] m, got {}", kId, o.stem_window));
}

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

SkeletonAngleResult angle_skeleton(std::span<const Vec3> leaf, const Line3& axis, const SkeletonAngleOptions& o) {
  check(o);
  if (leaf.size() < 3) fail(fmt::format("{}: need at least 3 leaf points, got {}", kId, leaf.size()));
  SkeletonAngleResult r;
  r.axis = axis;
  std::uint32_t start = 0;
  double nearest = axis.distance(leaf[0]);
  for (std::size_t i = 1; i < leaf.size(); ++i)
    if (const double d = axis.distance(leaf[i]); d < nearest) nearest = d, start = static_cast<std::uint32_t>(i);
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
    fail(fmt::format("{}: {} skeleton nodes within initial_length = {} m of the junction, the direction needs 2", kId,
                     initial.size(), o.initial_length));
  Vec3 dir = initial.back() - initial.front();
  if (initial.size() >= 3) {
    const Line3 l = pca_line(initial, Vec3::UnitZ(), kId);
    dir = l.direction.dot(dir) < 0 ? Vec3(-l.direction) : l.direction;
  }
  if (!(dir.norm() > 0.0)) fail(fmt::format("{}: the skeleton's first nodes coincide", kId));
  r.direction = dir.normalized();
  r.leaf_angle = line_angle_deg(r.direction, axis.direction);
  return r;
}

namespace {

const OptionBinder<SkeletonAngleOptions>& binder() {
  static const OptionBinder<SkeletonAngleOptions> b = [] {
    OptionBinder<SkeletonAngleOptions> o;
    o.option("neighbours", &SkeletonAngleOptions::neighbours, 1, 100, "count", "k of the leaf's kNN graph",
             "ours: the paper's skeleton is Jalba et al. (2013)");
    o.option("bin", &SkeletonAngleOptions::bin, 1e-6, 1.0, "m", "width of the geodesic level sets (skeleton nodes)",
             "ours");
    o.option("initial_length", &SkeletonAngleOptions::initial_length, 1e-6, 10.0, "m",
             "skeleton length whose direction is the leaf's", "ours: the 0.05 m of corn-tof 3.4's plane fit");
    o.option("stem_window", &SkeletonAngleOptions::stem_window, 0.0, 10.0, "m",
             "stem axis from the stem points this far along it from the junction; 0 = all", "ours: used only without the "
             "centre line");
    o.option("centre_line", &SkeletonAngleOptions::centre_line, 0, 1, "",
             "the stem axis is the slice-ellipse centre line L (part stem_axis) when the sample has it",
             "corn-tof 2.4.3");
    return o;
  }();
  return b;
}

}  // namespace

void register_angle_skeleton(MethodCatalogue& registry) {
  Method m;
  m.id = kId;
  m.level = Level::Leaf;
  m.traits = {Trait::LeafAngle};
  m.citation = {"corn-tof", "3.4 (baseline, Table 2)"};
  m.summary = "geodesic level-set skeleton of the leaf from its junction; angle of its first 5 cm to the stem axis";
  m.options = binder().specs();
  m.measure = [](const Sample& sample, const MethodCall& call) {
    const auto o = binder().apply(kId, call.settings);
    std::string axis_source;
    const Line3 axis = leaf_stem_axis(sample, o.centre_line, o.stem_window, kId, &axis_source);
    const SkeletonAngleResult r = angle_skeleton(sample.cloud.points, axis, o);
    Measurement out;
    out.values[Trait::LeafAngle] = r.leaf_angle;
    out.notes.push_back(fmt::format("skeleton of {} nodes from the junction at ({:.4f}, {:.4f}, {:.4f}) m; stem axis: {}",
                                    r.nodes.size(), r.junction.x(), r.junction.y(), r.junction.z(), axis_source));
    return out;
  };
  registry.add(std::move(m));
}

}  // namespace tb
