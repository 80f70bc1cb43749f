#include "methods/stage/common/neighbourhood_pca.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <limits>

#include "core/error.hpp"
#include "methods/stage/common/morton_point_index.hpp"

namespace tb {

void check_finite_points(std::span<const Vec3> points, const char* who) {
  if (points.size() >= std::numeric_limits<std::uint32_t>::max())
    fail(fmt::format("{}: at most {} points, got {}", who, std::numeric_limits<std::uint32_t>::max() - 1,
                     points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite()) fail(fmt::format("{}: point {} is not finite", who, i));
}

std::vector<std::uint32_t> knn_with_self(std::span<const Vec3> points, std::size_t k) {
  const std::size_t n = points.size();
  std::vector<std::uint32_t> table(n * k);
  const MortonPointIndex index(points, 10);
  const auto& order = index.order();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 512), [&](const tbb::blocked_range<std::size_t>& r) {
    std::vector<std::uint32_t> idx(k);
    std::vector<double> d2(k);
    for (std::size_t s = r.begin(); s != r.end(); ++s) {
      const std::size_t got = index.knn(index.sorted()[s], k, idx.data(), d2.data());
      std::uint32_t* row = table.data() + static_cast<std::size_t>(order[s]) * k;
      for (std::size_t c = 0; c < got; ++c) row[c] = order[idx[c]];
    }
  });
  return table;
}

PcaFeatures pca_features(std::span<const Vec3> points, const std::vector<std::uint32_t>& table, std::size_t width,
                         std::size_t k) {
  const std::size_t n = points.size();
  PcaFeatures f;
  f.normals.assign(n, Vec3::UnitZ());
  f.curvature.assign(n, 0.0f);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const std::uint32_t* row = table.data() + i * width;
      Vec3 s = Vec3::Zero();
      Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
      for (std::size_t c = 0; c < k; ++c) {
        const Vec3 d = points[row[c]] - points[i];
        s += d;
        m += d * d.transpose();
      }
      const double inv = 1.0 / static_cast<double>(k);
      const Vec3 mean = s * inv;
      const Eigen::Matrix3d cov = m * inv - mean * mean.transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
      const Vec3 ev = es.eigenvalues().cwiseMax(0.0);  // ascending
      const double sum = ev.sum();
      f.curvature[i] = sum > 0.0 ? static_cast<float>(ev[0] / sum) : 0.0f;
      f.normals[i] = es.eigenvectors().col(0);
    }
  });
  return f;
}

}  // namespace tb
