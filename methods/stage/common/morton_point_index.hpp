// The spatial index of the stages whose every point queries its
// neighbourhood: tb::PointIndex over a copy of the points ordered along a
// Morton (Z-order) curve, so that neighbouring queries touch neighbouring
// memory (performance.md: kNN on Morton-sorted points). Positions
// are in the sorted order; `order()[pos]` is the input index of position
// pos. Built the same way from the same points, so its results are
// deterministic; queries are const and safe to run concurrently.
//
// The leaf size is the callers' (it decides which of several equidistant
// points comes first): 16 in the filters and smoothing (filter.* and
// smooth.mls), 10 in the mvs-ornamentals segmentation (seg.stem_don,
// seg.overlap_curvature, seg.region_growing).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "methods/common/point_index.hpp"

namespace tb {

class MortonPointIndex {
 public:
  MortonPointIndex(std::span<const Vec3> points, int leaf_size);
  MortonPointIndex(const MortonPointIndex&) = delete;
  MortonPointIndex& operator=(const MortonPointIndex&) = delete;

  [[nodiscard]] std::size_t size() const noexcept { return sorted_.size(); }
  [[nodiscard]] const std::vector<std::uint32_t>& order() const noexcept { return order_; }
  [[nodiscard]] std::span<const Vec3> sorted() const noexcept { return sorted_; }

  // The k nearest (the query's own point among them when it is one of the
  // points), nearest first, as positions; returns how many (min(k, n)).
  std::size_t knn(const Vec3& query, std::size_t k, std::uint32_t* positions, double* squared_distances) const {
    return index_.knn(query, k, positions, squared_distances);
  }
  // Every point strictly closer than sqrt(radius_sq) (nanoflann's radius
  // search), in the tree's fixed traversal order, not sorted: (position,
  // squared distance).
  void within(const Vec3& query, double radius_sq, std::vector<Neighbour>& out) const {
    index_.within(query, radius_sq, out, false);
  }

 private:
  std::vector<std::uint32_t> order_;
  std::vector<Vec3> sorted_;
  PointIndex index_;  // over sorted_
};

}  // namespace tb
