#include "methods/stage/filter/voxel.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/sample.hpp"
#include "methods/stage/common/cloud_checks.hpp"

namespace tb {
namespace {

constexpr const char* kId = "filter.voxel";

// From a voxel key to its id, ids given in the order keys are first
// inserted: open addressing with linear probing, kept at most half full.
// Boost 1.74 (Debian 12) has no flat hash map; std::unordered_map's node per
// key and pointer chase per lookup cost more than the sort this replaces.
class VoxelKeyTable {
 public:
  // Room for `expected` keys without growing.
  explicit VoxelKeyTable(std::size_t expected) {
    rehash(std::max(10, static_cast<int>(std::bit_width(2 * expected - 1))));
    keys_.reserve(expected);
  }

  // The key's id, and whether the key is new.
  std::pair<std::uint32_t, bool> insert(std::uint64_t key) {
    for (std::size_t s = slot_of(key);; s = (s + 1) & mask_) {
      Slot& slot = slots_[s];
      if (slot.key == key) return {slot.id, false};
      if (slot.key == kEmpty) {
        const auto id = static_cast<std::uint32_t>(keys_.size());
        slot = {key, id};
        keys_.push_back(key);
        if (2 * keys_.size() > slots_.size()) rehash(bits_ + 1);
        return {id, true};
      }
    }
  }
  [[nodiscard]] std::size_t size() const { return keys_.size(); }
  [[nodiscard]] const std::vector<std::uint64_t>& keys() const { return keys_; }  // by id

 private:
  // Never a key: keys are below the voxel box's size, < 1.8e19 < 2^64 - 1.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  struct Slot {
    std::uint64_t key = kEmpty;
    std::uint32_t id = 0;
  };
  [[nodiscard]] std::size_t slot_of(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> (64 - bits_));  // Fibonacci hashing
  }
  void rehash(int bits) {
    bits_ = bits;
    slots_.assign(std::size_t{1} << bits, Slot{});
    mask_ = slots_.size() - 1;
    for (std::uint32_t id = 0; id < keys_.size(); ++id) {
      std::size_t s = slot_of(keys_[id]);
      while (slots_[s].key != kEmpty) s = (s + 1) & mask_;
      slots_[s] = {keys_[id], id};
    }
  }
  int bits_ = 0;
  std::size_t mask_ = 0;
  std::vector<Slot> slots_;
  std::vector<std::uint64_t> keys_;
};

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
  // then y, then x), relative to the lowest voxel. The lowest and highest
  // voxel come from the bounding box (floor is monotonic), so each point is
  // floored once.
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
  const auto key_of = [&](const Vec3& p) {
    // floor by truncation (|x / spacing| < 1e18 here): std::floor is a libm
    // call per coordinate at -O2 without SSE4.1. Clamped: rounding cannot
    // put a point outside the box's voxels, but be sure.
    const auto at = [&](int a) {
      const double t = p[a] * inv;
      auto f = static_cast<std::int64_t>(t);
      f -= static_cast<double>(f) > t;
      return static_cast<std::uint64_t>(std::clamp<std::int64_t>(f - lo[a], 0, extent[a] - 1));
    };
    return (at(2) * ny + at(1)) * nx + at(0);
  };

  // One pass in index order: each point's voxel gets a provisional id in
  // the order voxels are first met, and its sums grow in index order, the
  // order a sort by (key, index) would visit them, so the centroids are the
  // same to the last bit. Only the occupied voxels' keys are sorted
  // afterwards (PCL sorts one entry per point).
  const bool colors = cloud.has_colors(), normals = cloud.has_normals();
  // Sized for the voxels the points or the box can hold, at most 2^15: a
  // larger table, cleared on every call, would cost clouds of few voxels
  // more than growing costs clouds of many.
  const std::size_t expected = static_cast<std::size_t>(std::min({static_cast<double>(n), span, 32768.0}));
  VoxelKeyTable table(expected);
  struct Voxel {
    Vec3 sum = Vec3::Zero();
    std::size_t count = 0;
  };
  std::vector<Voxel> acc;  // by id: one cache line holds what each point adds to
  std::vector<Vec3> normal_sum;
  std::vector<std::array<std::uint64_t, 3>> color_sum;  // exact: < 2^32 points of at most 255
  std::vector<std::size_t> first;  // by id: the voxel's first point (normals only)
  acc.reserve(expected);
  VoxelResult r;
  r.voxel_of.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto [id, added] = table.insert(key_of(cloud.points[i]));
    if (added) {
      acc.emplace_back();
      if (normals) normal_sum.push_back(Vec3::Zero()), first.push_back(i);
      if (colors) color_sum.push_back({0, 0, 0});
    }
    r.voxel_of[i] = id;
    acc[id].sum += cloud.points[i];
    ++acc[id].count;
    if (normals) normal_sum[id] += cloud.normals[i];
    if (colors) {
      const Rgb& x = cloud.colors[i];
      color_sum[id][0] += x.r, color_sum[id][1] += x.g, color_sum[id][2] += x.b;
    }
  }
  const std::size_t voxels = table.size();
  // PCL's order: by key; rank[id] is the voxel's place in the output.
  std::vector<std::uint32_t> order(voxels), rank(voxels);
  std::iota(order.begin(), order.end(), 0u);
  const auto& keys = table.keys();
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
  for (std::size_t v = 0; v < voxels; ++v) rank[order[v]] = static_cast<std::uint32_t>(v);
  for (auto& v : r.voxel_of) v = rank[v];

  PointCloud& out = r.cloud;
  out.points.resize(voxels);
  r.counts.resize(voxels);
  if (colors) out.colors.resize(voxels);
  if (normals) out.normals.resize(voxels);
  for (std::size_t v = 0; v < voxels; ++v) {
    const std::uint32_t id = order[v];
    const double w = 1.0 / static_cast<double>(acc[id].count);
    r.counts[v] = acc[id].count;
    out.points[v] = acc[id].sum * w;
    if (colors) {
      // Integer sums are exact, so their double is the double the per-point
      // sum in double gave.
      const auto q = [&](std::uint64_t s) {
        return static_cast<std::uint8_t>(std::clamp(std::lround(static_cast<double>(s) * w), 0L, 255L));
      };
      out.colors[v] = {q(color_sum[id][0]), q(color_sum[id][1]), q(color_sum[id][2])};
    }
    if (normals) {
      const Vec3& m = normal_sum[id];
      const double len = m.norm();
      out.normals[v] = len > 1e-12 ? Vec3(m / len) : cloud.normals[first[id]];
    }
  }
  if (cloud.has_labels()) {
    // The points of each voxel together (a counting sort by output voxel),
    // then the most frequent label of each.
    std::vector<std::size_t> start(voxels + 1, 0);
    for (std::size_t v = 0; v < voxels; ++v) start[v + 1] = start[v] + r.counts[v];
    std::vector<int> grouped(n);
    {
      std::vector<std::size_t> next(start.begin(), start.end() - 1);
      for (std::size_t i = 0; i < n; ++i) grouped[next[r.voxel_of[i]]++] = cloud.labels[i];
    }
    out.labels.resize(voxels);
    for (std::size_t v = 0; v < voxels; ++v) {
      const auto b = grouped.begin() + static_cast<std::ptrdiff_t>(start[v]);
      const auto e = grouped.begin() + static_cast<std::ptrdiff_t>(start[v + 1]);
      std::sort(b, e);
      int best = *b;
      std::ptrdiff_t best_count = 0;
      for (auto a = b; a != e;) {
        const auto z = std::upper_bound(a, e, *a);
        if (z - a > best_count) best = *a, best_count = z - a;  // strict: ties keep the smaller label
        a = z;
      }
      out.labels[v] = best;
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
