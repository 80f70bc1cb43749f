// seg.region_growing: mvs-ornamentals' leaf segmentation (II-F, III-C)
// with corn-kinect's region growing rule; see region_growing.hpp for every
// step and choice. Ours with a k-d tree + TBB, PCL's RegionGrowing beside it.
#include "methods/stage/seg/region_growing.hpp"

#include <pcl/features/normal_3d.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <numeric>

#include "core/error.hpp"
#include "core/pcl_console.hpp"
#include "core/sample.hpp"
#include "methods/common/point_index.hpp"
#include "methods/stage/common/neighbourhood_pca.hpp"
#include "methods/stage/seg/overlap_curvature.hpp"

namespace tb {
namespace {

constexpr const char* kId = "seg.region_growing";

void check_growing(std::span<const Vec3> points, const RegionGrowingOptions& o) {
  RegionGrowingOptions::table().check(o);
  check_finite_points(points, kId);
  const auto need = static_cast<std::size_t>(std::max(o.normal_neighbours, o.neighbours));
  if (points.size() < need)
    fail(fmt::format("{} neighbours need at least {} points, got {}", need, need, points.size()));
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

}  // namespace

const OptionTable<RegionGrowingOptions>& RegionGrowingOptions::table() {
  using O = RegionGrowingOptions;
  static const auto t =
      OptionTable<O>()
          .option("normal_neighbours", &O::normal_neighbours, Range::closed(3, 1000), "count",
                  "k nearest points of the normals' and curvature's PCA", "ours: mvs-ornamentals II-F's k = 20")
          .option("neighbours", &O::neighbours, Range::closed(1, 1000), "count", "nearest points a seed grows over",
                  "ours: PCL RegionGrowing's default 30")
          .option("smoothness_deg", &O::smoothness_deg, Range::open_closed(0, 90), "deg",
                  "largest angle between the seed's and a neighbour's normal",
                  "ours: the papers print none; 10 deg tolerates MVS normal noise")
          .option("curvature_threshold", &O::curvature_threshold, Range::open_closed(0, 1), "",
                  "a member with l3 / (l1 + l2 + l3) below this seeds further growth",
                  "ours: above a noisy flat leaf's, below a crease's")
          .option("min_region", &O::min_region, Range::closed(1, 1e9), "count", "regions with fewer points are dropped",
                  "ours: papers' leaves hold thousands of points")
          .option("assign_radius", &O::assign_radius, Range::closed(0, 1), "m",
                  "overlap points and points of dropped regions join the region of their nearest region point within "
                  "this; 0 = dropped, as the papers do",
                  "ours");
  return t;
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
  use_pcl_console();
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
  const PointIndex index(members, 10);
  const double r2 = radius * radius;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t q = range.begin(); q != range.end(); ++q) {
                        std::uint32_t idx = 0;
                        double d2 = std::numeric_limits<double>::infinity();
                        if (index.knn(queries[q], 1, &idx, &d2) == 1 && d2 < r2) out[q] = owner[idx];
                      }
                    });
  return out;
}

Stage seg_region_growing_stage() {
  return make_stage<RegionGrowingOptions>(
      {.id = kId,
       .citation = {"mvs-ornamentals", "II-F, III-C; corn-kinect, region growing segmentation"},
       .summary = "region growing (PCL semantics) of the canopy into leaves leaf_001.. by decreasing size; overlap "
                  "and small-region points join the nearest leaf within assign_radius"},
      [](Sample& sample, const RegionGrowingOptions& o, StageReport& report) {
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
            kId, regions, o.min_region, o.smoothness_deg, o.curvature_threshold, joined, o.assign_radius,
            unsegmented_points));
      });
}

}  // namespace tb
