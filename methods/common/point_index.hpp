// The one spatial index of the methods and stages: a k-d tree (nanoflann,
// L2, double) over a span of points, or over a subset of them, with the
// queries the project needs: k nearest, every point within a radius (sorted
// or not), the nearest distance, a visitor over the ball that may stop
// early, and any nanoflann result set. Every neighbour query of methods/
// goes through it (issue 12: seven copies of the adaptor before).
//
// The points are viewed, not copied: they must outlive the index. The
// index is built in the constructor; queries are const and safe to run
// concurrently. Indices returned are positions in the span (or in `subset`
// when one is given). `leaf_size` is nanoflann's leaf_max_size: it changes
// which of several equidistant points a query returns first, so callers
// keep the value their results were made with (10 by default, 16 in the
// volume, registration and filter code).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <nanoflann.hpp>
#include <span>
#include <utility>
#include <vector>

#include "core/geometry.hpp"

namespace tb {

// (index, squared distance)
using Neighbour = std::pair<std::uint32_t, double>;

class PointIndex {
 public:
  explicit PointIndex(std::span<const Vec3> points, int leaf_size = 10)
      : adaptor_{points, {}}, tree_(std::make_unique<Tree>(3, adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(leaf_size))) {}
  // Over the points points[subset[0]], points[subset[1]], ...; indices
  // returned are positions in `subset`.
  PointIndex(std::span<const Vec3> points, std::vector<std::uint32_t> subset, int leaf_size = 10)
      : adaptor_{points, std::move(subset)},
        tree_(std::make_unique<Tree>(3, adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(leaf_size))) {}
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  [[nodiscard]] std::size_t size() const noexcept { return adaptor_.kdtree_get_point_count(); }
  // The subset's ids (empty when the index holds every point).
  [[nodiscard]] const std::vector<std::uint32_t>& subset() const noexcept { return adaptor_.subset; }

  // The k nearest, nearest first; returns how many were found (min(k, size)).
  std::size_t knn(const Vec3& query, std::size_t k, std::uint32_t* indices, double* squared_distances) const {
    if (size() == 0 || k == 0) return 0;
    return tree_->knnSearch(query.data(), k, indices, squared_distances);
  }

  // Every point with squared distance <= radius_sq (nanoflann's radius
  // search), into `out` (cleared first); nearest first when `sorted`.
  void within(const Vec3& query, double radius_sq, std::vector<Neighbour>& out, bool sorted = false) const {
    out.clear();
    if (size() == 0) return;
    nanoflann::SearchParams params(32, 0.0f, sorted);
    tree_->radiusSearch(query.data(), radius_sq, out, params);
  }

  // Squared distance to the nearest point (infinity when empty).
  [[nodiscard]] double nearest_squared_distance(const Vec3& query) const {
    std::uint32_t idx = 0;
    double d2 = std::numeric_limits<double>::infinity();
    if (size() > 0) tree_->knnSearch(query.data(), 1, &idx, &d2);
    return d2;
  }

  // Calls visit(index, squared distance) for every point strictly closer
  // than sqrt(radius_sq), in no particular order, until visit returns false.
  template <class Visit>
  void for_each_within(const Vec3& query, double radius_sq, Visit&& visit) const {
    Visitor<Visit> cb{radius_sq, visit};
    search(cb, query);
  }

  // Any nanoflann result set (size(), full(), worstDist(), addPoint(d, i)).
  template <class ResultSet>
  void search(ResultSet& result, const Vec3& query) const {
    if (size() == 0) return;
    const double q[3] = {query.x(), query.y(), query.z()};
    tree_->findNeighbors(result, q, nanoflann::SearchParams(32, 0.0f, false));
  }

 private:
  struct Adaptor {
    std::span<const Vec3> points;
    std::vector<std::uint32_t> subset;
    [[nodiscard]] std::size_t kdtree_get_point_count() const { return subset.empty() ? points.size() : subset.size(); }
    [[nodiscard]] double kdtree_get_pt(std::size_t i, std::size_t dim) const {
      return points[subset.empty() ? i : subset[i]][static_cast<int>(dim)];
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  template <class Visit>
  struct Visitor {
    double radius_sq;
    Visit& visit;
    std::size_t found = 0;
    [[nodiscard]] std::size_t size() const { return found; }
    [[nodiscard]] bool full() const { return true; }
    [[nodiscard]] double worstDist() const { return radius_sq; }
    bool addPoint(double d, std::uint32_t i) {
      if (!(d < radius_sq)) return true;
      ++found;
      return visit(i, d);
    }
  };
  using L2 = nanoflann::L2_Simple_Adaptor<double, Adaptor, double, std::uint32_t>;
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<L2, Adaptor, 3, std::uint32_t>;
  Adaptor adaptor_;
  std::unique_ptr<Tree> tree_;  // holds a reference to adaptor_: the index is not movable
};

}  // namespace tb
