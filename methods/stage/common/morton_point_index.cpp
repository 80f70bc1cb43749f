#include "methods/stage/common/morton_point_index.hpp"

#include "methods/common/graph.hpp"

namespace tb {
namespace {

std::vector<Vec3> gathered(std::span<const Vec3> points, const std::vector<std::uint32_t>& order) {
  std::vector<Vec3> out(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) out[k] = points[order[k]];
  return out;
}

}  // namespace

MortonPointIndex::MortonPointIndex(std::span<const Vec3> points, int leaf_size)
    : order_(morton_order(points)), sorted_(gathered(points, order_)), index_(sorted_, leaf_size) {}

}  // namespace tb
