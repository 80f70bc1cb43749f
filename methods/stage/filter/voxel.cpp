#include "methods/stage/filter/voxel.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <nanoflann.hpp>

#include "core/error.hpp"
#include "core/sample.hpp"
#include "methods/common/graph.hpp"
#include "methods/stage.hpp"

namespace tb {

// ---------------------------------------------------------------------------
// Shared checks and the spatial index.

void check_points(std::span<const Vec3> points, const char* stage) {
  if (points.empty()) fail(fmt::format("{}: the cloud is empty", stage));
  if (points.size() >= std::size_t{0xffffffffu})
    fail(fmt::format("{}: {} points, more than the 2^32 - 1 this stage indexes", stage, points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      fail(fmt::format("{}: point {} is not finite ({}, {}, {})", stage, i, points[i].x(), points[i].y(),
                       points[i].z()));
}

void check_cloud(const PointCloud& cloud, const char* stage) {
  cloud.validate(stage);
  check_points(cloud.points, stage);
}

namespace stage_internal {

namespace {
struct SortedAdaptor {
  const std::vector<Vec3>* points;
  [[nodiscard]] std::size_t kdtree_get_point_count() const { return points->size(); }
  [[nodiscard]] double kdtree_get_pt(std::size_t i, std::size_t dim) const {
    return (*points)[i][static_cast<int>(dim)];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using L2 = nanoflann::L2_Simple_Adaptor<double, SortedAdaptor, double, std::uint32_t>;
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<L2, SortedAdaptor, 3, std::uint32_t>;
}  // namespace

struct SpatialIndex::Tree {
  SortedAdaptor adaptor;
  KdTree tree;
  explicit Tree(const std::vector<Vec3>* pts)
      : adaptor{pts}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}  // builds the index
};

SpatialIndex::SpatialIndex(std::span<const Vec3> points) : order_(morton_order(points)) {
  sorted_.resize(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) sorted_[k] = points[order_[k]];
  tree_ = std::make_unique<Tree>(&sorted_);
}

SpatialIndex::~SpatialIndex() = default;

std::size_t SpatialIndex::knn(const Vec3& query, std::size_t k, std::uint32_t* positions,
                              double* squared_distances) const {
  if (sorted_.empty() || k == 0) return 0;
  return tree_->tree.knnSearch(query.data(), k, positions, squared_distances);
}

void SpatialIndex::within(const Vec3& query, double radius_sq,
                          std::vector<std::pair<std::uint32_t, double>>& out) const {
  out.clear();
  if (sorted_.empty()) return;
  tree_->tree.radiusSearch(query.data(), radius_sq, out, nanoflann::SearchParams(32, 0.0f, false));
}

}  // namespace stage_internal

namespace {

using stage_internal::SpatialIndex;

constexpr const char* kBoxId = "filter.box";
constexpr const char* kColourId = "filter.colour";
constexpr const char* kSorId = "filter.statistical_outlier";
constexpr const char* kRorId = "filter.radius_outlier";
constexpr const char* kVoxelId = "filter.voxel";

void report_split(const char* id, const FilterSplit& s, const char* part, StageReport& report) {
  report.values["kept_points"] = static_cast<double>(s.kept.size());
  report.values["removed_points"] = static_cast<double>(s.removed.size());
  report.notes.push_back(fmt::format("{}: kept {} of {} points, {} to part '{}'", id, s.kept.size(),
                                     s.kept.size() + s.removed.size(), s.removed.size(), part));
}

// Replaces the cloud by its kept points, the removed ones into `part`.
void apply_split(Sample& sample, const FilterSplit& s, const char* part) {
  sample.parts[part] = sample.cloud.subset(s.removed);
  sample.cloud = sample.cloud.subset(s.kept);
}

FilterSplit split_by(std::size_t n, const std::vector<char>& keep) {
  FilterSplit s;
  for (std::size_t i = 0; i < n; ++i) (keep[i] ? s.kept : s.removed).push_back(i);
  return s;
}

// --- box ---

void check(const BoxFilterOptions& o) {
  const auto bad = [](double lo, double hi) { return std::isnan(lo) || std::isnan(hi) || !(lo <= hi); };
  if (bad(o.x_min, o.x_max) || bad(o.y_min, o.y_max) || bad(o.z_min, o.z_max))
    fail(fmt::format("{}: empty box: x in [{}, {}], y in [{}, {}], z in [{}, {}] m", kBoxId, o.x_min, o.x_max,
                     o.y_min, o.y_max, o.z_min, o.z_max));
}

const OptionBinder<BoxFilterOptions>& box_binder() {
  static const OptionBinder<BoxFilterOptions> b = [] {
    OptionBinder<BoxFilterOptions> o;
    constexpr double inf = BoxFilterOptions::kInf;
    const std::string src =
        "mvs-ornamentals II-D (a 0.5 m cube, placement not printed); default infinite = keep all (ours)";
    o.option("x_min", &BoxFilterOptions::x_min, -inf, inf, "m", "lowest x kept (closed)", src);
    o.option("x_max", &BoxFilterOptions::x_max, -inf, inf, "m", "highest x kept (closed)", src);
    o.option("y_min", &BoxFilterOptions::y_min, -inf, inf, "m", "lowest y kept (closed)", src);
    o.option("y_max", &BoxFilterOptions::y_max, -inf, inf, "m", "highest y kept (closed)", src);
    o.option("z_min", &BoxFilterOptions::z_min, -inf, inf, "m", "lowest z kept (closed)", src);
    o.option("z_max", &BoxFilterOptions::z_max, -inf, inf, "m", "highest z kept (closed)", src);
    return o;
  }();
  return b;
}

// --- colour ---

void check(const ColourFilterOptions& o) {
  if (o.white_min < 0 || o.white_min > 256)
    fail(fmt::format("{}: white_min must lie in [0, 256], got {}", kColourId, o.white_min));
  if (o.black_max < -1 || o.black_max > 255)
    fail(fmt::format("{}: black_max must lie in [-1, 255], got {}", kColourId, o.black_max));
}

const OptionBinder<ColourFilterOptions>& colour_binder() {
  static const OptionBinder<ColourFilterOptions> b = [] {
    OptionBinder<ColourFilterOptions> o;
    o.option("white_min", &ColourFilterOptions::white_min, 0, 256, "level",
             "near white: min(R, G, B) at or above this is removed; 256 = none",
             "ours: mvs-ornamentals II-D prints no threshold; bright and grey (chroma <= 35), a leaf green stays "
             "up to 4.4x its brightness");
    o.option("black_max", &ColourFilterOptions::black_max, -1, 255, "level",
             "near black: max(R, G, B) at or below this is removed; -1 = none",
             "ours: mvs-ornamentals II-D prints no threshold; 12 % of full scale, a leaf green stays down to "
             "0.22x its brightness");
    return o;
  }();
  return b;
}

// --- statistical outlier ---

void check_sor(int k, double alpha, std::size_t n) {
  if (k < 1 || k > 10000) fail(fmt::format("{}: k must lie in [1, 10000], got {}", kSorId, k));
  if (!(alpha >= -100.0 && alpha <= 1000.0))
    fail(fmt::format("{}: alpha must lie in [-100, 1000], got {}", kSorId, alpha));
  if (n < static_cast<std::size_t>(k) + 1)
    fail(fmt::format("{}: k = {} needs at least {} points (each point's k nearest others), got {}", kSorId, k,
                     k + 1, n));
}

const OptionBinder<StatisticalOutlierOptions>& sor_binder() {
  static const OptionBinder<StatisticalOutlierOptions> b = [] {
    OptionBinder<StatisticalOutlierOptions> o;
    o.option("k", &StatisticalOutlierOptions::k, 1, 10000, "count",
             "nearest neighbours whose mean distance is tested (merged pass: 30)", "corn-tof 2.1.2, 3.1 (per view)");
    o.option("alpha", &StatisticalOutlierOptions::alpha, -100.0, 1000.0, "sd",
             "keep mean distance <= mean + alpha sd over all points (merged pass: 0.05)",
             "corn-tof 2.1.2, 3.1 (per view)");
    o.option("per_view", &StatisticalOutlierOptions::per_view, 0, 1, "",
             "filter each view's cloud instead of the merged cloud",
             "ours: corn-tof 2.1.2 filters every view before merging");
    return o;
  }();
  return b;
}

// --- radius outlier ---

void check_ror(double radius, int min_neighbours) {
  if (!(radius > 0.0 && radius <= 10.0))
    fail(fmt::format("{}: radius must lie in (0, 10] m, got {}", kRorId, radius));
  if (min_neighbours < 0 || min_neighbours > 10000)
    fail(fmt::format("{}: min_neighbours must lie in [0, 10000], got {}", kRorId, min_neighbours));
}

const OptionBinder<RadiusOutlierOptions>& ror_binder() {
  static const OptionBinder<RadiusOutlierOptions> b = [] {
    OptionBinder<RadiusOutlierOptions> o;
    o.option("radius", &RadiusOutlierOptions::radius, 1e-9, 10.0, "m", "neighbourhood radius (closed)",
             "ours: mvs-ornamentals II-D, eggplant-lw 2.1 print none; ~20 neighbours at 2 mm spacing");
    o.option("min_neighbours", &RadiusOutlierOptions::min_neighbours, 0, 10000, "count",
             "other points within radius a point needs to stay",
             "ours: removes clumps of up to 5 points, keeps leaf edges at Kinect spacings");
    return o;
  }();
  return b;
}

// --- voxel ---

void check_spacing(double spacing) {
  if (!(spacing >= 1e-6 && spacing <= 100.0))
    fail(fmt::format("{}: spacing must lie in [1e-6, 100] m, got {}", kVoxelId, spacing));
}

const OptionBinder<VoxelFilterOptions>& voxel_binder() {
  static const OptionBinder<VoxelFilterOptions> b = [] {
    OptionBinder<VoxelFilterOptions> o;
    o.option("spacing", &VoxelFilterOptions::spacing, 1e-6, 100.0, "m", "voxel edge",
             "corn-kinect 2.(2) point cloud simplification, bounding box method");
    return o;
  }();
  return b;
}

}  // namespace

// ---------------------------------------------------------------------------
// The filters.

FilterSplit box_filter(std::span<const Vec3> points, const BoxFilterOptions& o) {
  check(o);
  FilterSplit s;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    const bool inside = p.x() >= o.x_min && p.x() <= o.x_max && p.y() >= o.y_min && p.y() <= o.y_max &&
                        p.z() >= o.z_min && p.z() <= o.z_max;
    (inside ? s.kept : s.removed).push_back(i);
  }
  return s;
}

bool is_near_white(const Rgb& c, const ColourFilterOptions& o) noexcept {
  return std::min({c.r, c.g, c.b}) >= o.white_min;
}

bool is_near_black(const Rgb& c, const ColourFilterOptions& o) noexcept {
  return std::max({c.r, c.g, c.b}) <= o.black_max;
}

FilterSplit colour_filter(const PointCloud& cloud, const ColourFilterOptions& o) {
  check(o);
  if (!cloud.has_colors())
    fail(fmt::format("{}: the cloud has no colours ({} points); near white / near black needs RGB", kColourId,
                     cloud.size()));
  if (cloud.colors.size() != cloud.size())
    fail(fmt::format("{}: the cloud needs one colour per point, got {} colours for {} points", kColourId,
                     cloud.colors.size(), cloud.size()));
  FilterSplit s;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Rgb& c = cloud.colors[i];
    (is_near_white(c, o) || is_near_black(c, o) ? s.removed : s.kept).push_back(i);
  }
  return s;
}

StatisticalOutlierResult statistical_outlier(std::span<const Vec3> points, int k, double alpha) {
  check_sor(k, alpha, points.size());
  check_points(points, kSorId);
  const std::size_t n = points.size(), want = static_cast<std::size_t>(k) + 1;
  const SpatialIndex index(points);
  StatisticalOutlierResult r;
  r.mean_distance.assign(n, 0.0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const tbb::blocked_range<std::size_t>& range) {
    std::vector<std::uint32_t> pos(want);
    std::vector<double> d2(want);
    for (std::size_t p = range.begin(); p != range.end(); ++p) {
      const std::size_t got = index.knn(index.sorted()[p], want, pos.data(), d2.data());
      // The first result is the point itself (or one coincident with it,
      // the same distance 0): PCL's "k = 0 is the query point".
      double sum = 0.0;
      for (std::size_t j = 1; j < got; ++j) sum += std::sqrt(d2[j]);
      r.mean_distance[index.order()[p]] = sum / static_cast<double>(k);
    }
  });
  double sum = 0.0;
  for (double d : r.mean_distance) sum += d;
  r.mean = sum / static_cast<double>(n);
  double sq = 0.0;
  for (double d : r.mean_distance) sq += (d - r.mean) * (d - r.mean);
  r.sd = std::sqrt(sq / static_cast<double>(n - 1));
  r.threshold = r.mean + alpha * r.sd;
  for (std::size_t i = 0; i < n; ++i) (r.mean_distance[i] <= r.threshold ? r.split.kept : r.split.removed).push_back(i);
  return r;
}

std::vector<std::size_t> statistical_outlier_keep(std::span<const Vec3> points, int k, double alpha) {
  return statistical_outlier(points, k, alpha).split.kept;
}

FilterSplit radius_outlier(std::span<const Vec3> points, double radius, int min_neighbours) {
  check_ror(radius, min_neighbours);
  check_points(points, kRorId);
  const std::size_t n = points.size(), want = static_cast<std::size_t>(min_neighbours) + 1;
  const double r2 = radius * radius;
  const SpatialIndex index(points);
  std::vector<char> keep(n, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const tbb::blocked_range<std::size_t>& range) {
    std::vector<std::uint32_t> pos(want);
    std::vector<double> d2(want);
    for (std::size_t p = range.begin(); p != range.end(); ++p) {
      const std::size_t got = index.knn(index.sorted()[p], want, pos.data(), d2.data());
      keep[index.order()[p]] = got == want && d2[want - 1] <= r2;
    }
  });
  return split_by(n, keep);
}

std::vector<std::size_t> radius_outlier_keep(std::span<const Vec3> points, double radius, int min_neighbours) {
  return radius_outlier(points, radius, min_neighbours).kept;
}

VoxelResult voxel_filter(const PointCloud& cloud, double spacing) {
  check_spacing(spacing);
  check_cloud(cloud, kVoxelId);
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
    fail(fmt::format("{}: spacing {} m is too small for the cloud's extent ({} to {} m): voxel index overflows",
                     kVoxelId, spacing, bmin.minCoeff(), bmax.maxCoeff()));
  std::array<std::int64_t, 3> lo{}, extent{};
  for (int a = 0; a < 3; ++a)
    lo[a] = static_cast<std::int64_t>(vmin[a]), extent[a] = static_cast<std::int64_t>(vmax[a]) - lo[a] + 1;
  const double span = static_cast<double>(extent[0]) * static_cast<double>(extent[1]) * static_cast<double>(extent[2]);
  if (!(span < 1.8e19))
    fail(fmt::format("{}: spacing {} m is too small for the cloud's extent: {:.3g} voxels in its box", kVoxelId,
                     spacing, span));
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

// ---------------------------------------------------------------------------
// Registration.

void register_filter_box(StageCatalogue& registry) {
  Stage s;
  s.id = kBoxId;
  s.citation = {"mvs-ornamentals", "II-D (spatial region filter, 0.5 m cube); corn-kinect (direct filtering)"};
  s.summary = "pass-through box: keeps points with x, y, z in closed bounds (default: all); the rest to part "
              "outside_box";
  s.options = box_binder().specs();
  s.apply = [](Sample& sample, const StageCall& call, StageReport& report) {
    const BoxFilterOptions o = box_binder().apply(kBoxId, call.settings);
    check(o);
    sample.cloud.validate(kBoxId);
    const FilterSplit split = box_filter(sample.cloud.points, o);
    report_split(kBoxId, split, kPartOutsideBox, report);
    apply_split(sample, split, kPartOutsideBox);
  };
  registry.add(std::move(s));
}

void register_filter_colour(StageCatalogue& registry) {
  Stage s;
  s.id = kColourId;
  s.citation = {"mvs-ornamentals", "II-D (colour filter: near bright white or pure black removed)"};
  s.summary = "removes near-white (min RGB >= white_min) and near-black (max RGB <= black_max) points to part "
              "colour_removed";
  s.options = colour_binder().specs();
  s.apply = [](Sample& sample, const StageCall& call, StageReport& report) {
    const ColourFilterOptions o = colour_binder().apply(kColourId, call.settings);
    sample.cloud.validate(kColourId);
    const FilterSplit split = colour_filter(sample.cloud, o);
    std::size_t white = 0;
    for (auto i : split.removed) white += is_near_white(sample.cloud.colors[i], o);
    report.values["white_points"] = static_cast<double>(white);
    report.values["black_points"] = static_cast<double>(split.removed.size() - white);
    report_split(kColourId, split, kPartColourRemoved, report);
    apply_split(sample, split, kPartColourRemoved);
  };
  registry.add(std::move(s));
}

void register_filter_statistical_outlier(StageCatalogue& registry) {
  Stage s;
  s.id = kSorId;
  s.citation = {"corn-tof", "2.1.2, 2.1.5, 3.1 (Rusu et al. 2008); corn-kinect (statistical filtering)"};
  s.summary = "statistical outlier removal (PCL's semantics): keeps mean kNN distance <= mu + alpha sd; removed to "
              "part outliers";
  s.options = sor_binder().specs();
  s.apply = [](Sample& sample, const StageCall& call, StageReport& report) {
    const StatisticalOutlierOptions o = sor_binder().apply(kSorId, call.settings);
    if (o.per_view) {
      if (sample.views.empty()) fail(fmt::format("{}: per_view = 1 but the sample has no views", kSorId));
      std::size_t kept = 0, removed = 0;
      for (std::size_t v = 0; v < sample.views.size(); ++v) {
        PointCloud& c = sample.views[v].cloud;
        c.validate(fmt::format("{} (view {})", kSorId, v));
        const auto r = statistical_outlier(c.points, o.k, o.alpha);
        kept += r.split.kept.size(), removed += r.split.removed.size();
        c = c.subset(r.split.kept);
      }
      report.values["kept_points"] = static_cast<double>(kept);
      report.values["removed_points"] = static_cast<double>(removed);
      report.notes.push_back(fmt::format("{}: per view (k = {}, alpha = {}): kept {} of {} points in {} views", kSorId,
                                         o.k, o.alpha, kept, kept + removed, sample.views.size()));
      return;
    }
    sample.cloud.validate(kSorId);
    const auto r = statistical_outlier(sample.cloud.points, o.k, o.alpha);
    report.values["mean_distance"] = r.mean;
    report.values["sd_distance"] = r.sd;
    report.values["threshold"] = r.threshold;
    report_split(kSorId, r.split, kPartOutliers, report);
    apply_split(sample, r.split, kPartOutliers);
  };
  registry.add(std::move(s));
}

void register_filter_radius_outlier(StageCatalogue& registry) {
  Stage s;
  s.id = kRorId;
  s.citation = {"mvs-ornamentals", "II-D (radius-based outlier filter, ref. 45); eggplant-lw 2.1 (ref. 43)"};
  s.summary = "radius outlier removal (PCL's semantics): keeps points with >= min_neighbours others within radius; "
              "removed to part outliers";
  s.options = ror_binder().specs();
  s.apply = [](Sample& sample, const StageCall& call, StageReport& report) {
    const RadiusOutlierOptions o = ror_binder().apply(kRorId, call.settings);
    sample.cloud.validate(kRorId);
    const FilterSplit split = radius_outlier(sample.cloud.points, o.radius, o.min_neighbours);
    report_split(kRorId, split, kPartOutliers, report);
    apply_split(sample, split, kPartOutliers);
  };
  registry.add(std::move(s));
}

void register_filter_voxel(StageCatalogue& registry) {
  Stage s;
  s.id = kVoxelId;
  s.citation = {"corn-kinect", "2.(2) point cloud simplification (bounding box method, spacing 0.0078)"};
  s.summary = "voxel grid simplification (PCL's VoxelGrid): one centroid per occupied voxel; colours averaged, "
              "normals renormalised, labels by majority";
  s.options = voxel_binder().specs();
  s.apply = [](Sample& sample, const StageCall& call, StageReport& report) {
    const VoxelFilterOptions o = voxel_binder().apply(kVoxelId, call.settings);
    VoxelResult r = voxel_filter(sample.cloud, o.spacing);
    const std::size_t in = sample.cloud.size();
    sample.cloud = std::move(r.cloud);
    report.values["input_points"] = static_cast<double>(in);
    report.values["kept_points"] = static_cast<double>(sample.cloud.size());
    report.values["removed_points"] = static_cast<double>(in - sample.cloud.size());
    report.notes.push_back(fmt::format("{}: {} points into {} voxels of {} m", kVoxelId, in, sample.cloud.size(),
                                       o.spacing));
  };
  registry.add(std::move(s));
}

}  // namespace tb
