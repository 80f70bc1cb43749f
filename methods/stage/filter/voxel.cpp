#include "methods/stage/filter/voxel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/sample.hpp"
#include "methods/stage/common/cloud_checks.hpp"

namespace tb {
namespace {

constexpr const char* kId = "filter.voxel";

}  // namespace

const OptionTable<VoxelFilterOptions>& VoxelFilterOptions::table() {
  using O = VoxelFilterOptions;
  static const auto t = OptionTable<O>().option("spacing", &O::spacing, Range::closed(1e-6, 100), "m", "voxel edge",
                                                "corn-kinect 2.(2) point cloud simplification, bounding box method");
  return t;
}

VoxelResult voxel_filter(const PointCloud& cloud, double spacing) {
  VoxelFilterOptions o;
  o.spacing = spacing;
  VoxelFilterOptions::table().check(o);
  check_cloud(cloud, kId);
  const std::size_t n = cloud.size();
  const double inv = 1.0 / spacing;  // PCL multiplies by the inverse leaf size
  constexpr double kLimit = 1.0e18;
  // One integer key per point ordered as PCL orders its voxels (z slowest,
  // then y, then x), relative to the lowest voxel, sorted with the point's
  // index: a total order, so the result does not depend on the sort. The
  // lowest and highest voxel come from the bounding box (floor is
  // monotonic), so each point is floored once. When the voxel box holds
  // fewer than 2^32 voxels (PCL's own limit is 2^31), key and index pack
  // into one 64-bit word and the sort compares integers.
  Vec3 bmin = cloud.points[0], bmax = bmin;
  for (const auto& p : cloud.points) bmin = bmin.cwiseMin(p), bmax = bmax.cwiseMax(p);
  const Vec3 vmin = (bmin * inv).array().floor().matrix(), vmax = (bmax * inv).array().floor().matrix();
  if (!(vmin.cwiseAbs().maxCoeff() < kLimit && vmax.cwiseAbs().maxCoeff() < kLimit))
    fail(fmt::format("spacing {} m is too small for the cloud's extent ({} to {} m): voxel index overflows", spacing,
                     bmin.minCoeff(), bmax.maxCoeff()));
  std::array<std::int64_t, 3> lo{}, extent{};
  for (int a = 0; a < 3; ++a)
    lo[a] = static_cast<std::int64_t>(vmin[a]), extent[a] = static_cast<std::int64_t>(vmax[a]) - lo[a] + 1;
  const double span = static_cast<double>(extent[0]) * static_cast<double>(extent[1]) * static_cast<double>(extent[2]);
  if (!(span < 1.8e19))
    fail(fmt::format("spacing {} m is too small for the cloud's extent: {:.3g} voxels in its box", spacing, span));
  const auto nx = static_cast<std::uint64_t>(extent[0]), ny = static_cast<std::uint64_t>(extent[1]);
  const auto key_of = [&](std::size_t i) {
    // floor by truncation (|x / spacing| < 1e18 here): std::floor is a libm
    // call per coordinate at -O2 without SSE4.1. Clamped: rounding cannot
    // put a point outside the box's voxels, but be sure.
    const auto at = [&](int a) {
      const double t = cloud.points[i][a] * inv;
      auto f = static_cast<std::int64_t>(t);
      f -= static_cast<double>(f) > t;
      return static_cast<std::uint64_t>(std::clamp<std::int64_t>(f - lo[a], 0, extent[a] - 1));
    };
    return (at(2) * ny + at(1)) * nx + at(0);
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(n);
  if (span < 4294967296.0) {
    std::vector<std::uint64_t> packed(n);
    for (std::size_t i = 0; i < n; ++i) packed[i] = key_of(i) << 32 | static_cast<std::uint64_t>(i);
    std::sort(packed.begin(), packed.end());
    for (std::size_t k = 0; k < n; ++k)
      keys[k] = {packed[k] >> 32, static_cast<std::uint32_t>(packed[k] & 0xffffffffu)};
  } else {
    for (std::size_t i = 0; i < n; ++i) keys[i] = {key_of(i), static_cast<std::uint32_t>(i)};
    std::sort(keys.begin(), keys.end());
  }
  VoxelResult r;
  r.voxel_of.assign(n, 0);
  std::vector<std::size_t> starts;
  for (std::size_t k = 0; k < n; ++k)
    if (k == 0 || keys[k].first != keys[k - 1].first) starts.push_back(k);
  starts.push_back(n);
  const std::size_t voxels = starts.size() - 1;
  PointCloud& out = r.cloud;
  out.points.resize(voxels);
  r.counts.resize(voxels);
  if (cloud.has_colors()) out.colors.resize(voxels);
  if (cloud.has_normals()) out.normals.resize(voxels);
  if (cloud.has_labels()) out.labels.resize(voxels);
  {
    std::vector<int> labels;
    for (std::size_t v = 0; v < voxels; ++v) {
      const std::size_t first = starts[v], last = starts[v + 1], count = last - first;
      const double w = 1.0 / static_cast<double>(count);
      r.counts[v] = count;
      Vec3 sum = Vec3::Zero();
      for (std::size_t k = first; k < last; ++k) {
        sum += cloud.points[keys[k].second];
        r.voxel_of[keys[k].second] = v;
      }
      out.points[v] = sum * w;
      if (cloud.has_colors()) {
        std::array<double, 3> c{0, 0, 0};
        for (std::size_t k = first; k < last; ++k) {
          const Rgb& x = cloud.colors[keys[k].second];
          c[0] += x.r, c[1] += x.g, c[2] += x.b;
        }
        const auto q = [&](double s) { return static_cast<std::uint8_t>(std::clamp(std::lround(s * w), 0L, 255L)); };
        out.colors[v] = {q(c[0]), q(c[1]), q(c[2])};
      }
      if (cloud.has_normals()) {
        Vec3 m = Vec3::Zero();
        for (std::size_t k = first; k < last; ++k) m += cloud.normals[keys[k].second];
        const double len = m.norm();
        out.normals[v] = len > 1e-12 ? Vec3(m / len) : cloud.normals[keys[first].second];
      }
      if (cloud.has_labels()) {
        labels.clear();
        for (std::size_t k = first; k < last; ++k) labels.push_back(cloud.labels[keys[k].second]);
        std::sort(labels.begin(), labels.end());
        int best = labels[0];
        std::size_t best_count = 0;
        for (std::size_t a = 0; a < labels.size();) {
          std::size_t b = a;
          while (b < labels.size() && labels[b] == labels[a]) ++b;
          if (b - a > best_count) best = labels[a], best_count = b - a;  // strict: ties keep the smaller label
          a = b;
        }
        out.labels[v] = best;
      }
    }
  }
  return r;
}


Stage filter_voxel_stage() {
  return make_stage<VoxelFilterOptions>(
      {.id = kId,
       .citation = {"corn-kinect", "2.(2) point cloud simplification (bounding box method, spacing 0.0078)"},
       .summary = "voxel grid simplification (PCL's VoxelGrid): one centroid per occupied voxel; colours averaged, "
                  "normals renormalised, labels by majority"},
      [](Sample& sample, const VoxelFilterOptions& o, StageReport& report) {
        VoxelResult r = voxel_filter(sample.cloud, o.spacing);
        const std::size_t in = sample.cloud.size();
        sample.cloud = std::move(r.cloud);
        report.values["input_points"] = static_cast<double>(in);
        report.values["kept_points"] = static_cast<double>(sample.cloud.size());
        report.values["removed_points"] = static_cast<double>(in - sample.cloud.size());
        report.notes.push_back(fmt::format("{}: {} points into {} voxels of {} m", kId, in, sample.cloud.size(),
                                           o.spacing));
      });
}

}  // namespace tb
