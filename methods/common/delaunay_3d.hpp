// The 3-D Delaunay triangulation of a point set (CGAL, exact predicates),
// as plain index arrays, so that the mesh and volume methods of
// lettuce-kinect 2.4.2 and 2.6.3 need no CGAL header (performance.md: a CGAL
// Delaunay unit costs ~20 s and 0.9 GiB to compile; only delaunay_3d.cpp pays).
//
// Thread safety: pure; concurrent calls are safe.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry.hpp"

namespace tb {

struct Delaunay3 {
  // Affine dimension of the points: 3 (cells filled), 2 (coplanar: faces
  // filled, the 2-D Delaunay triangulation in their plane), 1 or 0 (nothing).
  int dimension = -1;
  std::vector<std::array<std::uint32_t, 4>> cells;  // finite tetrahedra, indices into the input
  std::vector<std::array<std::uint32_t, 3>> faces;  // dimension 2 only: finite triangles
};

// Duplicate points are inserted once; cells then use the first index of
// each position. Spatially sorted insertion: O(n log n) on surface samples.
[[nodiscard]] Delaunay3 delaunay_3(std::span<const Vec3> points);

}  // namespace tb
