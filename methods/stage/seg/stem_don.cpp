// seg.stem_don: difference-of-normals stem removal, Euclidean clusters and
// fill-back (mvs-ornamentals II-E, III-B; see stem_don.hpp for every step
// and choice). Ours with a k-d tree (tb::PointIndex) + TBB, and PCL's
// pipeline beside it.
#include "methods/stage/seg/stem_don.hpp"

#include <pcl/common/io.h>
#include <pcl/features/don.h>
#include <pcl/features/normal_3d.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>

#include "core/error.hpp"
#include "core/pcl_console.hpp"
#include "core/sample.hpp"
#include "methods/common/point_index.hpp"
#include "methods/stage/common/morton_point_index.hpp"

namespace tb {
namespace {

constexpr const char* kId = "seg.stem_don";
constexpr double kDonMax = 0.70710678118654752;  // eq. 1 at 90 degrees: sqrt(2) / 2
constexpr double kDieffenbachiaThreshold = 0.09;  // III-B
constexpr std::size_t kSpacingNeighbours = 10;     // of the spacing estimate (ours)

template <class F>
void parallel_points(std::size_t n, std::size_t grain, F&& f) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) f(i);
  });
}

void check_points(std::span<const Vec3> points, const StemDonOptions& o) {
  if (points.size() < static_cast<std::size_t>(std::max(o.min_cluster, 3)))
    fail(fmt::format("need at least min_cluster = {} points (and 3 for a normal), got {}", o.min_cluster,
                     points.size()));
  if (points.size() >= std::numeric_limits<std::uint32_t>::max())
    fail(fmt::format("at most {} points, got {}", std::numeric_limits<std::uint32_t>::max() - 1, points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite()) fail(fmt::format("point {} is not finite", i));
}

// The radii from the options and the (measured or given) spacing.
void set_radii(std::span<const Vec3> points, const StemDonOptions& o, StemDonResult& r) {
  r.spacing = o.spacing > 0.0 ? o.spacing : mean_point_spacing(points, kId);
  if (!(r.spacing > 0.0))
    fail(fmt::format("the average point distance is {} m (coincident points?): no radius to work at", r.spacing));
  r.r1 = o.r1_factor * r.spacing;
  r.r2 = o.r2_factor * r.r1;
  r.r3 = o.r3_factor * r.r2;
  r.r4 = o.r4_factor * r.r2;
}

// Normal of the smallest eigenvalue of the covariance; zero vector when
// fewer than 3 points.
Vec3 pca_normal(const Vec3& sum, const Eigen::Matrix3d& sum2, std::size_t count) {
  if (count < 3) return Vec3::Zero();
  const double inv = 1.0 / static_cast<double>(count);
  const Vec3 mean = sum * inv;
  const Eigen::Matrix3d cov = sum2 * inv - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  return es.eigenvectors().col(0);
}

float don_of(const Vec3& n1, const Vec3& n2, bool normalized) {
  if (n1.isZero() || n2.isZero()) return std::numeric_limits<float>::quiet_NaN();
  const Vec3 large = n1.dot(n2) < 0.0 ? Vec3(-n2) : n2;  // II-E: same side first
  const double d = 0.5 * (n1 - large).norm();
  return static_cast<float>(normalized ? d / kDonMax : d);
}

bool stem_candidate(float don, double threshold) { return !(don < threshold); }  // NaN: not flat

// Leaf-candidate clusters (radius r3) by a concurrent union-find: roots are
// linked larger index under smaller, so every component's root is its
// smallest index whatever the thread timing.
std::vector<std::uint32_t> euclidean_components(std::span<const Vec3> pts, double r3) {
  const std::size_t n = pts.size();
  std::vector<std::atomic<std::uint32_t>> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i].store(static_cast<std::uint32_t>(i), std::memory_order_relaxed);
  const auto find = [&](std::uint32_t x) {
    for (;;) {
      std::uint32_t p = parent[x].load(std::memory_order_relaxed);
      if (p == x) return x;
      const std::uint32_t g = parent[p].load(std::memory_order_relaxed);
      if (g != p) parent[x].compare_exchange_weak(p, g, std::memory_order_relaxed);  // path halving
      x = g;
    }
  };
  const auto unite = [&](std::uint32_t a, std::uint32_t b) {
    for (;;) {
      a = find(a);
      b = find(b);
      if (a == b) return;
      if (a < b) std::swap(a, b);
      std::uint32_t expected = a;
      if (parent[a].compare_exchange_strong(expected, b, std::memory_order_relaxed)) return;
    }
  };
  if (n > 0) {
    const PointIndex index(pts, 10);
    const double r3_2 = r3 * r3;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 512), [&](const tbb::blocked_range<std::size_t>& r) {
      std::vector<Neighbour> found;
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        index.within(pts[i], r3_2, found);
        const auto ii = static_cast<std::uint32_t>(i);
        for (const auto& [j, d2] : found)
          if (j > ii && find(ii) != find(j)) unite(ii, j);
      }
    });
  }
  std::vector<std::uint32_t> root(n);
  for (std::size_t i = 0; i < n; ++i) root[i] = find(static_cast<std::uint32_t>(i));
  return root;
}

// Steps (d)-(g) from the per-point DoN, shared by both implementations'
// callers: `clusters_of` gives the component root of every leaf candidate
// (indices into the candidate list), `fill` the DoN candidates to return.
template <class Clusters, class Fill>
void finish(std::span<const Vec3> points, const StemDonOptions& o, StemDonResult& r, Clusters&& clusters_of,
            Fill&& fill) {
  const std::size_t n = points.size();
  std::vector<std::size_t> candidates, removed;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isnan(r.don[i])) ++r.undefined_normals;
    (stem_candidate(r.don[i], o.threshold) ? removed : candidates).push_back(i);
  }
  r.don_leaf = candidates.size();
  const std::vector<std::uint32_t> root = clusters_of(candidates);
  std::vector<std::size_t> size(candidates.size(), 0);
  for (auto c : root) ++size[c];
  std::vector<char> in_leaf(n, 0);
  std::vector<std::size_t> canopy;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (size[root[k]] >= static_cast<std::size_t>(o.min_cluster)) {
      in_leaf[candidates[k]] = 1;
      canopy.push_back(candidates[k]);
    } else {
      ++r.fragments_removed;
    }
  }
  for (std::size_t c = 0; c < size.size(); ++c)
    if (size[c] > 0) ++(size[c] >= static_cast<std::size_t>(o.min_cluster) ? r.clusters_kept : r.clusters_removed);
  if (r.r4 > 0.0) {
    for (int pass = 0; pass < o.fill_passes && !canopy.empty() && !removed.empty(); ++pass) {
      const std::vector<char> back = fill(canopy, removed);
      std::vector<std::size_t> still;
      std::size_t added = 0;
      for (std::size_t k = 0; k < removed.size(); ++k) {
        if (back[k]) {
          in_leaf[removed[k]] = 1;
          canopy.push_back(removed[k]);
          ++added;
        } else {
          still.push_back(removed[k]);
        }
      }
      r.filled_back += added;
      removed = std::move(still);
      if (added == 0) break;
    }
  }
  for (std::size_t i = 0; i < n; ++i) (in_leaf[i] ? r.leaf : r.stem).push_back(i);
}

std::vector<Vec3> gather(std::span<const Vec3> points, const std::vector<std::size_t>& idx) {
  std::vector<Vec3> out;
  out.reserve(idx.size());
  for (auto i : idx) out.push_back(points[i]);
  return out;
}

bool names_dieffenbachia(std::string species) {
  std::transform(species.begin(), species.end(), species.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return species.find("dieffenbachia") != std::string::npos;
}

}  // namespace

const OptionTable<StemDonOptions>& StemDonOptions::table() {
  using O = StemDonOptions;
  static const auto t = [] {
    const std::string paper = "mvs-ornamentals III-B";
    return OptionTable<O>()
        .option("spacing", &O::spacing, Range::closed(0, 1), "m",
                "average point distance the radii scale with; 0 = measured (sampling step: r10 sqrt(pi / 10), mean)",
                "ours: the paper gives the measured value per sample (0.002 m Maranta, 0.0005 m Dieffenbachia)")
        .option("r1_factor", &O::r1_factor, Range::closed(0.5, 100), "", "r1 = r1_factor x spacing (small DoN scale)",
                paper)
        .option("r2_factor", &O::r2_factor, Range::open_closed(1, 100), "", "r2 = r2_factor x r1 (large DoN scale)",
                paper)
        .option("threshold", &O::threshold, Range::open_closed(0, 1), "",
                "DoN at or above this is a stem candidate; unset, 0.09 for a Dieffenbachia sample (species), else 0.03",
                paper + " (0.03 Maranta, 0.09 Dieffenbachia)")
        .flag("normalized", &O::normalized,
              "threshold the DoN divided by its maximum sqrt(2)/2 (1) or eq. 1's value (0)", paper)
        .option("min_cluster", &O::min_cluster, Range::closed(1, 1e9), "count",
                "leaf-candidate Euclidean clusters with fewer points are stem fragments", "mvs-ornamentals II-E")
        .option("r3_factor", &O::r3_factor, Range::open_closed(0, 100), "", "r3 = r3_factor x r2 (cluster radius)",
                paper + " (r3 = r2)")
        .option("r4_factor", &O::r4_factor, Range::closed(0, 100), "",
                "r4 = r4_factor x r2 (fill-back radius); 0 = no fill-back", paper + " (r4 = r2)")
        .option("fill_passes", &O::fill_passes, Range::closed(1, 100), "count", "fill-back traversals",
                "ours: the paper's single traversal by default; more grow the canopy into the DoN-removed points");
  }();
  return t;
}

double mean_point_spacing(std::span<const Vec3> points, const std::string& who) {
  constexpr std::size_t k = kSpacingNeighbours;
  if (points.size() < k + 1)
    fail(fmt::format("{}: the average point distance needs {} points, got {}", who, k + 1, points.size()));
  const PointIndex index(points, 10);
  std::vector<double> spacing(points.size(), 0.0);
  parallel_points(points.size(), 2048, [&](std::size_t i) {
    std::uint32_t idx[k + 1];
    double d2[k + 1];
    const std::size_t got = index.knn(points[i], k + 1, idx, d2);
    // The point itself (or a coincident one) is among them: the (k+1)-th
    // is the k-th other point. k points in a disc of radius r_k: one per
    // pi r_k^2 / k of surface.
    spacing[i] = got < k + 1 ? 0.0 : std::sqrt(d2[k] * std::numbers::pi / static_cast<double>(k));
  });
  return std::accumulate(spacing.begin(), spacing.end(), 0.0) / static_cast<double>(points.size());
}

std::vector<float> difference_of_normals(std::span<const Vec3> points, double r1, double r2, bool normalized) {
  if (!(r1 > 0.0 && r2 > r1) || !std::isfinite(r2))
    fail(fmt::format("the DoN radii must satisfy 0 < r1 < r2, got r1 = {} m, r2 = {} m", r1, r2));
  const std::size_t n = points.size();
  std::vector<float> don(n, std::numeric_limits<float>::quiet_NaN());
  if (n == 0) return don;
  // Morton order: the searches of neighbouring points touch nearby memory.
  const MortonPointIndex index(points, 10);
  const std::span<const Vec3> sorted = index.sorted();
  const std::vector<std::uint32_t>& order = index.order();
  const double r1_2 = r1 * r1, r2_2 = r2 * r2;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& range) {
    std::vector<Neighbour> found;
    for (std::size_t k = range.begin(); k != range.end(); ++k) {
      const Vec3& q = sorted[k];
      index.within(q, r2_2, found);
      // Sums about the query point (conditioning); both scales at once.
      Vec3 s1 = Vec3::Zero(), s2 = Vec3::Zero();
      Eigen::Matrix3d m1 = Eigen::Matrix3d::Zero(), m2 = Eigen::Matrix3d::Zero();
      std::size_t c1 = 0;
      for (const auto& [j, d2] : found) {
        const Vec3 d = sorted[j] - q;
        const Eigen::Matrix3d dd = d * d.transpose();
        s2 += d;
        m2 += dd;
        if (d2 < r1_2) {
          s1 += d;
          m1 += dd;
          ++c1;
        }
      }
      don[order[k]] = don_of(pca_normal(s1, m1, c1), pca_normal(s2, m2, found.size()), normalized);
    }
  });
  return don;
}

StemDonResult remove_stems_don(std::span<const Vec3> points, const StemDonOptions& options) {
  StemDonOptions::table().check(options);
  check_points(points, options);
  StemDonResult r;
  set_radii(points, options, r);
  r.don = difference_of_normals(points, r.r1, r.r2, options.normalized);
  finish(
      points, options, r,
      [&](const std::vector<std::size_t>& candidates) {
        const std::vector<Vec3> pts = gather(points, candidates);
        return euclidean_components(pts, r.r3);
      },
      [&](const std::vector<std::size_t>& canopy, const std::vector<std::size_t>& removed) {
        const std::vector<Vec3> kept = gather(points, canopy);
        const PointIndex index(kept, 10);
        std::vector<char> back(removed.size(), 0);
        const double r4_2 = r.r4 * r.r4;
        parallel_points(removed.size(), 1024,
                        [&](std::size_t k) { back[k] = index.nearest_squared_distance(points[removed[k]]) < r4_2; });
        return back;
      });
  return r;
}

StemDonResult remove_stems_don_pcl(std::span<const Vec3> points, const StemDonOptions& options) {
  use_pcl_console();
  StemDonOptions::table().check(options);
  check_points(points, options);
  StemDonResult r;
  set_radii(points, options, r);
  Vec3 centre = Vec3::Zero();
  for (const auto& p : points) centre += p;
  centre /= static_cast<double>(points.size());
  const auto to_pcl = [&](const std::vector<std::size_t>* idx) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
    const std::size_t m = idx ? idx->size() : points.size();
    c->reserve(m);
    for (std::size_t k = 0; k < m; ++k) {
      const Vec3 p = points[idx ? (*idx)[k] : k] - centre;
      c->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
    }
    return c;
  };
  const auto cloud = to_pcl(nullptr);
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>(false));
  tree->setInputCloud(cloud);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::PointNormal> ne;
  ne.setInputCloud(cloud);
  ne.setSearchMethod(tree);
  pcl::PointCloud<pcl::PointNormal>::Ptr small(new pcl::PointCloud<pcl::PointNormal>);
  pcl::PointCloud<pcl::PointNormal>::Ptr large(new pcl::PointCloud<pcl::PointNormal>);
  ne.setRadiusSearch(r.r1);
  ne.compute(*small);
  ne.setRadiusSearch(r.r2);
  ne.compute(*large);
  // II-E: the large-scale normal on the small one's side. PCL's DoN turns
  // an undefined normal into a zero difference (flat); ours marks it.
  std::vector<char> undefined(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    auto& s = (*small)[i];
    auto& l = (*large)[i];
    if (!std::isfinite(s.normal_x) || !std::isfinite(l.normal_x)) {
      undefined[i] = 1;
      continue;
    }
    if (s.getNormalVector3fMap().dot(l.getNormalVector3fMap()) < 0.0f)
      l.getNormalVector3fMap() = -l.getNormalVector3fMap();
  }
  pcl::DifferenceOfNormalsEstimation<pcl::PointXYZ, pcl::PointNormal, pcl::PointNormal> don;
  don.setInputCloud(cloud);
  don.setNormalScaleSmall(small);
  don.setNormalScaleLarge(large);
  if (!don.initCompute()) fail("PCL's DifferenceOfNormalsEstimation refused its input");
  pcl::PointCloud<pcl::PointNormal> out;
  pcl::copyPointCloud(*cloud, out);
  don.computeFeature(out);
  r.don.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    r.don[i] = undefined[i] ? std::numeric_limits<float>::quiet_NaN()
                            : static_cast<float>(options.normalized ? out[i].curvature / kDonMax : out[i].curvature);
  finish(
      points, options, r,
      [&](const std::vector<std::size_t>& candidates) {
        std::vector<std::uint32_t> root(candidates.size());
        std::iota(root.begin(), root.end(), 0u);
        if (candidates.empty()) return root;
        const auto cand = to_pcl(&candidates);
        pcl::search::KdTree<pcl::PointXYZ>::Ptr ctree(new pcl::search::KdTree<pcl::PointXYZ>(false));
        ctree->setInputCloud(cand);
        pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
        ec.setClusterTolerance(r.r3);
        ec.setMinClusterSize(1);
        ec.setMaxClusterSize(std::numeric_limits<int>::max());
        ec.setSearchMethod(ctree);
        ec.setInputCloud(cand);
        std::vector<pcl::PointIndices> clusters;
        ec.extract(clusters);
        for (const auto& c : clusters) {
          std::uint32_t first = std::numeric_limits<std::uint32_t>::max();
          for (auto i : c.indices) first = std::min(first, static_cast<std::uint32_t>(i));
          for (auto i : c.indices) root[static_cast<std::size_t>(i)] = first;
        }
        return root;
      },
      [&](const std::vector<std::size_t>& canopy, const std::vector<std::size_t>& removed) {
        const auto kept = to_pcl(&canopy);
        pcl::KdTreeFLANN<pcl::PointXYZ> kd(false);
        kd.setInputCloud(kept);
        std::vector<char> back(removed.size(), 0);
        pcl::Indices idx(1);
        std::vector<float> d2(1);
        const double r4_2 = r.r4 * r.r4;
        for (std::size_t k = 0; k < removed.size(); ++k) {
          const Vec3 p = points[removed[k]] - centre;
          const pcl::PointXYZ q(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
          back[k] = kd.nearestKSearch(q, 1, idx, d2) > 0 && d2[0] < r4_2;
        }
        return back;
      });
  return r;
}

Stage seg_stem_don_stage() {
  // Not make_stage's typed function: the threshold's default depends on the
  // sample's species unless the call sets it, which the filled-in options
  // cannot tell.
  Stage s;
  static_cast<StageInfo&>(s) = {
      .id = kId,
      .citation = {"mvs-ornamentals", "II-E, eq. 1, Fig. 4; III-B"},
      .summary = "stem removal: difference of normals at r1 = 2 x spacing and r2 = 2 r1, Euclidean clusters < 200 "
                 "points removed, fill-back within r4 = r2; the cloud becomes the canopy, part stem the rest"};
  s.options = StemDonOptions::table().specs();
  s.apply = [](Sample& sample, const StageCall& call, StageReport& report) {
    StemDonOptions o = StemDonOptions::table().apply(call.settings);
    const bool by_species = !call.settings.count("threshold") && names_dieffenbachia(sample.species);
    if (by_species) o.threshold = kDieffenbachiaThreshold;
    const StemDonResult r = remove_stems_don(sample.cloud.points, o);
    sample.parts[kPartStem] = sample.cloud.subset(r.stem);
    sample.cloud = sample.cloud.subset(r.leaf);
    auto& v = report.values;
    v["spacing"] = r.spacing, v["r1"] = r.r1, v["r2"] = r.r2, v["r3"] = r.r3, v["r4"] = r.r4;
    v["threshold"] = o.threshold;
    v["don_leaf_points"] = static_cast<double>(r.don_leaf);
    v["undefined_normals"] = static_cast<double>(r.undefined_normals);
    v["fragment_points"] = static_cast<double>(r.fragments_removed);
    v["clusters_kept"] = static_cast<double>(r.clusters_kept);
    v["clusters_removed"] = static_cast<double>(r.clusters_removed);
    v["filled_back"] = static_cast<double>(r.filled_back);
    v["leaf_points"] = static_cast<double>(r.leaf.size());
    v["stem_points"] = static_cast<double>(r.stem.size());
    report.notes.push_back(fmt::format(
        "{}: spacing {:.5f} m, r1 = {:.5f} m, r2 = {:.5f} m, threshold {}{}; {} of {} points flat after DoN, {} in "
        "{} clusters < {} points removed, {} filled back: {} canopy, {} stem points",
        kId, r.spacing, r.r1, r.r2, o.threshold, by_species ? " (Dieffenbachia, III-B)" : "", r.don_leaf,
        r.leaf.size() + r.stem.size(), r.fragments_removed, r.clusters_removed, o.min_cluster, r.filled_back,
        r.leaf.size(), r.stem.size()));
  };
  return s;
}

}  // namespace tb
