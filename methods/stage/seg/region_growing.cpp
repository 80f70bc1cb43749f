// seg.overlap_curvature and seg.region_growing: mvs-ornamentals' leaf
// segmentation (II-F, III-C) with corn-kinect's region growing rule; see
// leaf_regions.hpp for every step and choice. Ours with nanoflann + TBB,
// PCL's RegionGrowing beside it.
#include "methods/stage/seg/region_growing.hpp"

#include <pcl/features/normal_3d.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <deque>
#include <fmt/format.h>
#include <limits>
#include <nanoflann.hpp>
#include <numbers>
#include <numeric>

#include "core/error.hpp"
#include "methods/common/graph.hpp"
#include "methods/stage.hpp"

namespace tb {
namespace {

constexpr const char* kOverlapId = "seg.overlap_curvature";
constexpr const char* kGrowId = "seg.region_growing";

struct PointsAdaptor {
  std::span<const Vec3> points;
  [[nodiscard]] std::size_t kdtree_get_point_count() const { return points.size(); }
  [[nodiscard]] double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using L2 = nanoflann::L2_Simple_Adaptor<double, PointsAdaptor, double, std::uint32_t>;
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<L2, PointsAdaptor, 3, std::uint32_t>;

void check_finite(std::span<const Vec3> points, const char* who) {
  if (points.size() >= std::numeric_limits<std::uint32_t>::max())
    fail(fmt::format("{}: at most {} points, got {}", who, std::numeric_limits<std::uint32_t>::max() - 1,
                     points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite()) fail(fmt::format("{}: point {} is not finite", who, i));
}

// The k nearest points of every point, itself included (first, or after
// coincident points), row-major n x k.
std::vector<std::uint32_t> knn_with_self(std::span<const Vec3> points, std::size_t k) {
  const std::size_t n = points.size();
  std::vector<std::uint32_t> table(n * k);
  const std::vector<std::uint32_t> order = morton_order(points);
  std::vector<Vec3> sorted(n);
  for (std::size_t i = 0; i < n; ++i) sorted[i] = points[order[i]];
  const PointsAdaptor adaptor{sorted};
  const KdTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 512), [&](const tbb::blocked_range<std::size_t>& r) {
    std::vector<std::uint32_t> idx(k);
    std::vector<double> d2(k);
    for (std::size_t s = r.begin(); s != r.end(); ++s) {
      const std::size_t got = tree.knnSearch(sorted[s].data(), k, idx.data(), d2.data());
      std::uint32_t* row = table.data() + static_cast<std::size_t>(order[s]) * k;
      for (std::size_t c = 0; c < got; ++c) row[c] = order[idx[c]];
    }
  });
  return table;
}

struct PcaFeatures {
  std::vector<Vec3> normals;     // unit, smallest eigenvector
  std::vector<float> curvature;  // raw l3 / (l1 + l2 + l3)
};

// PCA of the first k entries of every row of a table with `width` columns.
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

void check_overlap(std::span<const Vec3> points, const OverlapCurvatureOptions& o) {
  if (o.neighbours < 3 || o.neighbours > 1000)
    fail(fmt::format("{}: neighbours (k) must lie in [3, 1000], got {}", kOverlapId, o.neighbours));
  if (!(o.threshold > 0.0 && o.threshold <= 1.0))
    fail(fmt::format("{}: threshold must lie in (0, 1], got {}", kOverlapId, o.threshold));
  check_finite(points, kOverlapId);
}

void check_growing(std::span<const Vec3> points, const RegionGrowingOptions& o) {
  if (o.normal_neighbours < 3 || o.normal_neighbours > 1000)
    fail(fmt::format("{}: normal_neighbours must lie in [3, 1000], got {}", kGrowId, o.normal_neighbours));
  if (o.neighbours < 1 || o.neighbours > 1000)
    fail(fmt::format("{}: neighbours must lie in [1, 1000], got {}", kGrowId, o.neighbours));
  if (!(o.smoothness_deg > 0.0 && o.smoothness_deg <= 90.0))
    fail(fmt::format("{}: smoothness_deg must lie in (0, 90], got {}", kGrowId, o.smoothness_deg));
  if (!(o.curvature_threshold > 0.0 && o.curvature_threshold <= 1.0))
    fail(fmt::format("{}: curvature_threshold must lie in (0, 1], got {}", kGrowId, o.curvature_threshold));
  if (o.min_region < 1) fail(fmt::format("{}: min_region must be >= 1, got {}", kGrowId, o.min_region));
  if (!(o.assign_radius >= 0.0 && o.assign_radius <= 1.0))
    fail(fmt::format("{}: assign_radius must lie in [0, 1] m, got {}", kGrowId, o.assign_radius));
  check_finite(points, kGrowId);
  const auto need = static_cast<std::size_t>(std::max(o.normal_neighbours, o.neighbours));
  if (points.size() < need)
    fail(fmt::format("{}: {} neighbours need at least {} points, got {}", kGrowId, need, need, points.size()));
}

// Regions from per-point labels (-1 none) and their sizes: kept ones by
// decreasing size, ties by first index.
LeafRegions assemble(const std::vector<int>& label, std::size_t region_count, int min_region) {
  std::vector<std::vector<std::size_t>> all(region_count);
  LeafRegions out;
  for (std::size_t i = 0; i < label.size(); ++i)
    if (label[i] >= 0) all[static_cast<std::size_t>(label[i])].push_back(i);
    else out.unassigned.push_back(i);
  for (auto& r : all) {
    if (r.size() >= static_cast<std::size_t>(min_region)) {
      out.regions.push_back(std::move(r));
    } else {
      out.unassigned.insert(out.unassigned.end(), r.begin(), r.end());
    }
  }
  std::sort(out.unassigned.begin(), out.unassigned.end());
  std::sort(out.regions.begin(), out.regions.end(), [](const auto& a, const auto& b) {
    return a.size() != b.size() ? a.size() > b.size() : a.front() < b.front();
  });
  return out;
}

PointCloud concat(const PointCloud& a, const PointCloud& b) {
  if (b.empty()) return a;
  if (a.empty()) return b;
  PointCloud c = a;
  c.points.insert(c.points.end(), b.points.begin(), b.points.end());
  const auto join = [](auto& dst, const auto& src, bool both) {
    if (both) dst.insert(dst.end(), src.begin(), src.end());
    else dst.clear();
  };
  join(c.colors, b.colors, a.has_colors() && b.has_colors());
  join(c.normals, b.normals, a.has_normals() && b.has_normals());
  join(c.labels, b.labels, a.has_labels() && b.has_labels());
  return c;
}

const OptionBinder<OverlapCurvatureOptions>& overlap_binder() {
  static const OptionBinder<OverlapCurvatureOptions> b = [] {
    OptionBinder<OverlapCurvatureOptions> o;
    o.option("neighbours", &OverlapCurvatureOptions::neighbours, 3, 1000, "count",
             "k nearest points (the point included) of the curvature's PCA", "mvs-ornamentals II-F (k = 20)");
    o.option("threshold", &OverlapCurvatureOptions::threshold, 1e-6, 1.0, "",
             "points with curvature above this are overlap", "mvs-ornamentals III-C (0.3)");
    o.option("normalized", &OverlapCurvatureOptions::normalized, 0, 1, "",
             "compare 3 x l3 / (l1 + l2 + l3) (1) or l3 / (l1 + l2 + l3) itself (0)",
             "ours: III-C's overlap curvatures 0.4-0.6 exceed the raw maximum 1/3, so its 0.3 is on a normalised "
             "scale");
    return o;
  }();
  return b;
}

const OptionBinder<RegionGrowingOptions>& growing_binder() {
  static const OptionBinder<RegionGrowingOptions> b = [] {
    OptionBinder<RegionGrowingOptions> o;
    o.option("normal_neighbours", &RegionGrowingOptions::normal_neighbours, 3, 1000, "count",
             "k nearest points of the normals' and curvature's PCA", "ours: mvs-ornamentals II-F's k = 20");
    o.option("neighbours", &RegionGrowingOptions::neighbours, 1, 1000, "count",
             "nearest points a seed grows over", "ours: PCL RegionGrowing's default 30");
    o.option("smoothness_deg", &RegionGrowingOptions::smoothness_deg, 1e-6, 90.0, "deg",
             "largest angle between the seed's and a neighbour's normal",
             "ours: the papers print none; 10 deg tolerates MVS normal noise");
    o.option("curvature_threshold", &RegionGrowingOptions::curvature_threshold, 1e-6, 1.0, "",
             "a member with l3 / (l1 + l2 + l3) below this seeds further growth",
             "ours: above a noisy flat leaf's, below a crease's");
    o.option("min_region", &RegionGrowingOptions::min_region, 1, 1e9, "count",
             "regions with fewer points are dropped", "ours: papers' leaves hold thousands of points");
    o.option("assign_radius", &RegionGrowingOptions::assign_radius, 0.0, 1.0, "m",
             "overlap points and points of dropped regions join the region of their nearest region point within "
             "this; 0 = dropped, as the papers do",
             "ours");
    return o;
  }();
  return b;
}

}  // namespace

std::vector<float> point_curvature(std::span<const Vec3> points, int k, bool normalized, const std::string& who) {
  if (k < 3) fail(fmt::format("{}: the curvature needs k >= 3 neighbours, got {}", who, k));
  if (points.size() < static_cast<std::size_t>(k))
    fail(fmt::format("{}: k = {} neighbours need at least {} points, got {}", who, k, k, points.size()));
  const auto kk = static_cast<std::size_t>(k);
  const auto table = knn_with_self(points, kk);
  PcaFeatures f = pca_features(points, table, kk, kk);
  if (normalized)
    for (auto& c : f.curvature) c *= 3.0f;
  return std::move(f.curvature);
}

OverlapCurvatureResult remove_overlap_curvature(std::span<const Vec3> points, const OverlapCurvatureOptions& o) {
  check_overlap(points, o);
  OverlapCurvatureResult r;
  r.curvature = point_curvature(points, o.neighbours, o.normalized, kOverlapId);
  for (std::size_t i = 0; i < points.size(); ++i)
    (r.curvature[i] > o.threshold ? r.overlap : r.kept).push_back(i);
  return r;
}

LeafRegions grow_leaf_regions(std::span<const Vec3> points, const RegionGrowingOptions& o) {
  check_growing(points, o);
  const std::size_t n = points.size();
  const auto kn = static_cast<std::size_t>(o.normal_neighbours), kg = static_cast<std::size_t>(o.neighbours);
  const std::size_t width = std::max(kn, kg);
  const auto table = knn_with_self(points, width);
  const PcaFeatures f = pca_features(points, table, width, kn);
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return f.curvature[a] != f.curvature[b] ? f.curvature[a] < f.curvature[b] : a < b;
  });
  const double cos_limit = std::cos(o.smoothness_deg * std::numbers::pi / 180.0);
  std::vector<int> label(n, -1);
  int regions = 0;
  std::deque<std::uint32_t> seeds;
  for (const std::uint32_t start : order) {
    if (label[start] >= 0) continue;
    const int id = regions++;
    label[start] = id;
    seeds.assign(1, start);
    while (!seeds.empty()) {
      const std::uint32_t s = seeds.front();
      seeds.pop_front();
      const std::uint32_t* row = table.data() + static_cast<std::size_t>(s) * width;
      for (std::size_t c = 0; c < kg; ++c) {
        const std::uint32_t nb = row[c];
        if (label[nb] >= 0) continue;
        if (std::abs(f.normals[s].dot(f.normals[nb])) < cos_limit) continue;
        label[nb] = id;
        if (!(f.curvature[nb] > o.curvature_threshold)) seeds.push_back(nb);
      }
    }
  }
  return assemble(label, static_cast<std::size_t>(regions), o.min_region);
}

LeafRegions grow_leaf_regions_pcl(std::span<const Vec3> points, const RegionGrowingOptions& o) {
  check_growing(points, o);
  Vec3 centre = Vec3::Zero();
  for (const auto& p : points) centre += p;
  centre /= static_cast<double>(points.size());
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const auto& p : points) {
    const Vec3 q = p - centre;
    cloud->push_back(pcl::PointXYZ(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z())));
  }
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>(false));
  tree->setInputCloud(cloud);
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(cloud);
  ne.setSearchMethod(tree);
  ne.setKSearch(o.normal_neighbours);
  ne.compute(*normals);
  pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> rg;
  rg.setMinClusterSize(o.min_region);
  rg.setMaxClusterSize(std::numeric_limits<int>::max());
  rg.setSearchMethod(tree);
  rg.setNumberOfNeighbours(o.neighbours);
  rg.setInputCloud(cloud);
  rg.setInputNormals(normals);
  rg.setSmoothnessThreshold(static_cast<float>(o.smoothness_deg * std::numbers::pi / 180.0));
  rg.setCurvatureThreshold(static_cast<float>(o.curvature_threshold));
  std::vector<pcl::PointIndices> clusters;
  rg.extract(clusters);
  std::vector<int> label(points.size(), -1);
  for (std::size_t c = 0; c < clusters.size(); ++c)
    for (auto i : clusters[c].indices) label[static_cast<std::size_t>(i)] = static_cast<int>(c);
  return assemble(label, clusters.size(), o.min_region);
}

std::vector<int> nearest_region(std::span<const Vec3> points, const LeafRegions& regions,
                                std::span<const Vec3> queries, double radius) {
  std::vector<int> out(queries.size(), -1);
  std::vector<Vec3> members;
  std::vector<int> owner;
  for (std::size_t r = 0; r < regions.regions.size(); ++r)
    for (auto i : regions.regions[r]) {
      members.push_back(points[i]);
      owner.push_back(static_cast<int>(r));
    }
  if (members.empty() || queries.empty() || !(radius > 0.0)) return out;
  const PointsAdaptor adaptor{members};
  const KdTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  const double r2 = radius * radius;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t q = range.begin(); q != range.end(); ++q) {
                        std::uint32_t idx = 0;
                        double d2 = std::numeric_limits<double>::infinity();
                        if (tree.knnSearch(queries[q].data(), 1, &idx, &d2) == 1 && d2 < r2) out[q] = owner[idx];
                      }
                    });
  return out;
}

void register_seg_overlap_curvature(StageCatalogue& registry) {
  Stage s;
  s.id = kOverlapId;
  s.citation = {"mvs-ornamentals", "II-F, III-C"};
  s.summary = "overlap removal: points whose k = 20 neighbourhood curvature l3 / (l1 + l2 + l3) (normalised) exceeds "
              "0.3 move to part overlap";
  s.options = overlap_binder().specs();
  s.apply = [](Sample& sample, const StageCall& call, StageReport& report) {
    const OverlapCurvatureOptions o = overlap_binder().apply(kOverlapId, call.settings);
    const OverlapCurvatureResult r = remove_overlap_curvature(sample.cloud.points, o);
    sample.parts[kPartOverlap] = sample.cloud.subset(r.overlap);
    sample.cloud = sample.cloud.subset(r.kept);
    report.values["overlap_points"] = static_cast<double>(r.overlap.size());
    report.values["kept_points"] = static_cast<double>(r.kept.size());
    report.notes.push_back(fmt::format("{}: {} of {} points above curvature {} ({}, k = {}) moved to part '{}'",
                                       kOverlapId, r.overlap.size(), r.overlap.size() + r.kept.size(), o.threshold,
                                       o.normalized ? "normalised" : "raw", o.neighbours, kPartOverlap));
  };
  registry.add(std::move(s));
}

void register_seg_region_growing(StageCatalogue& registry) {
  Stage s;
  s.id = kGrowId;
  s.citation = {"mvs-ornamentals", "II-F, III-C; corn-kinect, region growing segmentation"};
  s.summary = "region growing (PCL semantics) of the canopy into leaves leaf_001.. by decreasing size; overlap and "
              "small-region points join the nearest leaf within assign_radius";
  s.options = growing_binder().specs();
  s.apply = [](Sample& sample, const StageCall& call, StageReport& report) {
    const RegionGrowingOptions o = growing_binder().apply(kGrowId, call.settings);
    const PointCloud& canopy = sample.cloud;
    const LeafRegions lr = grow_leaf_regions(canopy.points, o);
    const bool assign = o.assign_radius > 0.0;
    PointCloud overlap;
    if (const auto it = sample.parts.find(kPartOverlap); assign && it != sample.parts.end()) overlap = it->second;
    std::vector<Vec3> queries;
    for (auto i : lr.unassigned) queries.push_back(canopy.points[i]);
    queries.insert(queries.end(), overlap.points.begin(), overlap.points.end());
    const std::vector<int> owner =
        assign ? nearest_region(canopy.points, lr, queries, o.assign_radius) : std::vector<int>(queries.size(), -1);
    const std::size_t regions = lr.regions.size();
    std::vector<std::vector<std::size_t>> from_canopy(lr.regions), from_overlap(regions);
    std::vector<std::size_t> rest_canopy, rest_overlap;
    std::size_t joined = 0;
    for (std::size_t q = 0; q < queries.size(); ++q) {
      const bool own = q < lr.unassigned.size();
      const std::size_t idx = own ? lr.unassigned[q] : q - lr.unassigned.size();
      if (owner[q] >= 0) {
        ++joined;
        (own ? from_canopy : from_overlap)[static_cast<std::size_t>(owner[q])].push_back(idx);
      } else {
        (own ? rest_canopy : rest_overlap).push_back(idx);
      }
    }
    clear_leaf_parts(sample);
    for (std::size_t r = 0; r < regions; ++r) {
      std::sort(from_canopy[r].begin(), from_canopy[r].end());
      sample.parts[leaf_part_name(static_cast<int>(r) + 1)] =
          concat(canopy.subset(from_canopy[r]), overlap.subset(from_overlap[r]));
    }
    PointCloud unsegmented = concat(canopy.subset(rest_canopy), overlap.subset(rest_overlap));
    const std::size_t unsegmented_points = unsegmented.size();
    if (unsegmented.empty()) sample.parts.erase(kPartUnsegmented);
    else sample.parts[kPartUnsegmented] = std::move(unsegmented);
    if (!overlap.empty()) {
      sample.cloud = concat(sample.cloud, overlap);
      sample.parts.erase(kPartOverlap);
    }
    report.values["leaves"] = static_cast<double>(regions);
    report.values["assigned_points"] = static_cast<double>(joined);
    report.values["unsegmented_points"] = static_cast<double>(unsegmented_points);
    report.notes.push_back(fmt::format(
        "{}: {} leaves (regions of >= {} points, smoothness {} deg, seed curvature {}); {} overlap or small-region "
        "points joined a leaf within {} m, {} unsegmented",
        kGrowId, regions, o.min_region, o.smoothness_deg, o.curvature_threshold, joined, o.assign_radius,
        unsegmented_points));
  };
  registry.add(std::move(s));
}

}  // namespace tb
