// A k-d tree over a span of points (nanoflann, L2) with the one query the
// plant-level mesh and volume methods need: visit every point strictly
// closer than a radius to a centre, stopping early when the visitor says so
// (an emptiness test stops at the first point found). Internal to
// methods/volume: included only by its .cpp files and its tests, which link
// nanoflann.
#pragma once

#include <cstdint>
#include <memory>
#include <nanoflann.hpp>
#include <span>

#include "core/geometry.hpp"

namespace tb::volume_internal {

class PointIndex {
 public:
  explicit PointIndex(std::span<const Vec3> points)
      : adaptor_{points}, tree_(3, adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    tree_.buildIndex();
  }
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  // Calls visit(index, squared distance) for every point with squared
  // distance < radius_sq from `centre`, in no particular order, until visit
  // returns false. Thread safe for concurrent queries.
  template <class Visit>
  void for_each_within(const Vec3& centre, double radius_sq, Visit&& visit) const {
    Callback<Visit> cb{radius_sq, visit};
    const double q[3] = {centre.x(), centre.y(), centre.z()};
    tree_.findNeighbors(cb, q, nanoflann::SearchParams(32, 0.0f, false));
  }

 private:
  struct Adaptor {
    std::span<const Vec3> points;
    [[nodiscard]] std::size_t kdtree_get_point_count() const { return points.size(); }
    [[nodiscard]] double kdtree_get_pt(std::size_t i, std::size_t dim) const {
      return points[i][static_cast<int>(dim)];
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  template <class Visit>
  struct Callback {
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
  Tree tree_;
};

}  // namespace tb::volume_internal
