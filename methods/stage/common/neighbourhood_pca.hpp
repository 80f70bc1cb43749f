// The per-point PCA of the k nearest points that seg.overlap_curvature and
// seg.region_growing share (mvs-ornamentals II-F: curvature l3 / (l1 + l2 +
// l3) of the k = 20 nearest, and the normal of the same PCA): a table of
// every point's k nearest (itself included, PCL's k search) from a
// MortonPointIndex (leaf size 10), queries in parallel (TBB), then the PCA of
// each row. Deterministic whatever the thread count. O(n log n + n k).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry.hpp"

namespace tb {

// Throws tb::Error naming `who` when a point is not finite or there are
// 2^32 - 1 points or more.
void check_finite_points(std::span<const Vec3> points, const char* who);

// The k nearest points of every point, itself included (first, or after
// coincident points), row-major n x k.
[[nodiscard]] std::vector<std::uint32_t> knn_with_self(std::span<const Vec3> points, std::size_t k);

struct PcaFeatures {
  std::vector<Vec3> normals;     // unit, smallest eigenvector
  std::vector<float> curvature;  // raw l3 / (l1 + l2 + l3)
};

// PCA of the first k entries of every row of a table with `width` columns.
[[nodiscard]] PcaFeatures pca_features(std::span<const Vec3> points, const std::vector<std::uint32_t>& table,
                                       std::size_t width, std::size_t k);

}  // namespace tb
