// area.facet_delaunay: facet over-segmentation, Rodrigues rotation and
// per-facet CGAL Delaunay triangulation (mvs-ornamentals II-G-1 a-d; see
// facet_delaunay.hpp for every step and choice).
#include "methods/area/facet_delaunay.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>

#include "core/error.hpp"
#include "methods/common/graph.hpp"
#include "methods/common/pca.hpp"
#include "methods/common/point_index.hpp"
#include "methods/common/sampling_spacing.hpp"

namespace tb {
namespace {

constexpr const char* kId = "area.facet_delaunay";
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// The k-d tree leaf size the results were made with (PointIndex: it
// decides which of equidistant points a query meets first).
constexpr int kLeafSize = 10;

struct PlaneFit {
  Vec3 centroid = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  double curvature = 0.0;  // lambda3 / (lambda1 + lambda2 + lambda3)
  bool ok = false;         // at least 3 points with a plane
};

// Least-squares plane of pts[idx[0..m)] (shifted data about the first point).
PlaneFit fit_plane(const std::vector<Vec3>& pts, const std::uint32_t* idx, std::size_t m) {
  PlaneFit f;
  if (m == 0) return f;
  const Vec3 shift = pts[idx[0]];
  Vec3 sum = Vec3::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  for (std::size_t j = 0; j < m; ++j) {
    const Vec3 d = pts[idx[j]] - shift;
    sum += d;
    outer.noalias() += d * d.transpose();
  }
  const double inv = 1.0 / static_cast<double>(m);
  const Vec3 mean = sum * inv;
  f.centroid = shift + mean;
  if (m < 3) return f;
  const Eigen::Matrix3d cov = outer * inv - mean * mean.transpose();
  // The closed-form solver: ~10x faster than the iterative one, accurate
  // for the well-separated least eigenvalue of a surface neighbourhood.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(cov);
  const Vec3 ev = es.eigenvalues().cwiseMax(0.0);  // ascending
  const double total = ev.sum();
  if (!(total > 0.0) || !(ev(1) > 1e-12 * ev(2))) return f;
  f.normal = es.eigenvectors().col(0).normalized();
  f.curvature = ev(0) / total;
  f.ok = true;
  return f;
}

// II-G-1a "iterative principal component analysis" (ours: trimmed, see the
// header): the plane of the neighbourhood, refitted without the neighbours
// farther than twice the RMS distance from it.
PlaneFit iterative_pca(const std::vector<Vec3>& pts, std::vector<std::uint32_t>& idx, int iterations) {
  PlaneFit f = fit_plane(pts, idx.data(), idx.size());
  std::size_t m = idx.size();
  for (int it = 1; it < iterations && f.ok; ++it) {
    double ss = 0.0;
    for (std::size_t j = 0; j < m; ++j) {
      const double d = (pts[idx[j]] - f.centroid).dot(f.normal);
      ss += d * d;
    }
    const double limit2 = 4.0 * ss / static_cast<double>(m);  // (2 RMS)^2
    std::size_t kept = 0;
    for (std::size_t j = 0; j < m; ++j) {
      const double d = (pts[idx[j]] - f.centroid).dot(f.normal);
      if (d * d <= limit2) idx[kept++] = idx[j];
    }
    if (kept == m || kept < 3) break;
    m = kept;
    const PlaneFit g = fit_plane(pts, idx.data(), m);
    if (!g.ok) break;
    f = g;
  }
  return f;
}

struct PointFeatures {
  std::vector<Vec3> normal;
  std::vector<double> curvature;
  std::vector<std::uint32_t> adjacency;  // n x g nearest (self excluded), kNone padded
  std::size_t g = 0;
};

// The K nearest neighbours of every point (the point itself included, so
// K + 1 points) by a ball query whose radius starts from the sampling
// spacing and grows until it holds K + 1 points: nanoflann's k-NN result
// set inserts in O(K) per candidate, which at K = 150 cost several times
// the ball query and a selection.
PointFeatures point_features(const std::vector<Vec3>& pts, const FacetDelaunayOptions& o) {
  const std::size_t n = pts.size();
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(o.neighbours), n - 1);
  PointFeatures out;
  out.g = std::min<std::size_t>(static_cast<std::size_t>(o.growth_neighbours), n - 1);
  out.normal.resize(n);
  out.curvature.resize(n);
  out.adjacency.assign(n * out.g, kNone);
  const bool brute = n <= k + 1 || n < 64;
  const double spacing = brute ? 0.0 : sampling_spacing(pts, kId);
  const PointIndex tree(pts, kLeafSize);
  // Area of a disc holding k + 1 points is (k + 1) s^2; 1.3 x its radius
  // holds them on most points at the first try.
  const double r0 = 1.3 * spacing * std::sqrt(static_cast<double>(k + 1) / std::numbers::pi);

  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& range) {
    std::vector<Neighbour> found;
    std::vector<std::uint32_t> idx;
    // Consecutive points (Morton order) have about the same neighbourhood
    // radius: each query starts from the last one's, scaled to what it
    // found, so that a noisy or thick cloud (where the surface estimate r0
    // is too small) does not pay for the same retries at every point. The
    // neighbours found do not depend on the start radius.
    double hint = r0;
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      found.clear();
      if (brute) {
        for (std::uint32_t j = 0; j < n; ++j) found.emplace_back(j, (pts[j] - pts[i]).squaredNorm());
      } else {
        double r = hint;
        for (;;) {
          tree.within(pts[i], r * r, found);
          if (found.size() >= k + 1) break;
          r *= 1.5;
        }
        hint = r * std::min(1.0, std::sqrt(1.2 * static_cast<double>(k + 1) / static_cast<double>(found.size())));
      }
      // Ties broken by index, so that the result does not depend on the
      // order the tree returns equal distances in.
      const auto closer = [](const Neighbour& a, const Neighbour& b) {
        return a.second != b.second ? a.second < b.second : a.first < b.first;
      };
      if (found.size() > k + 1) {
        std::nth_element(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(k), found.end(), closer);
        found.resize(k + 1);
      }
      const std::size_t g1 = std::min(out.g + 1, found.size());
      std::partial_sort(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(g1), found.end(), closer);
      std::size_t c = 0;
      for (std::size_t j = 0; j < g1 && c < out.g; ++j)
        if (found[j].first != i) out.adjacency[i * out.g + c++] = found[j].first;
      idx.resize(found.size());
      for (std::size_t j = 0; j < found.size(); ++j) idx[j] = found[j].first;
      const PlaneFit f = iterative_pca(pts, idx, o.pca_iterations);
      out.normal[i] = f.ok ? f.normal : Vec3::Zero();  // zero: no plane; matches no seed's normal
      out.curvature[i] = f.ok ? f.curvature : 1.0;     // such points come last as seeds
    }
  });
  return out;
}

double line_cos(const Vec3& a, const Vec3& b) { return std::abs(a.dot(b)); }  // unsigned normals

// Seed growth (II-G-1a, conditions 1-3). Returns the facet of every point.
std::vector<std::uint32_t> grow_facets(const std::vector<Vec3>& pts, const PointFeatures& feat,
                                       const FacetDelaunayOptions& o, std::vector<Vec3>& seed_normal) {
  const std::size_t n = pts.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return feat.curvature[a] != feat.curvature[b] ? feat.curvature[a] < feat.curvature[b] : a < b;
  });
  std::vector<std::uint32_t> label(n, kNone);
  const double r2 = o.facet_radius * o.facet_radius;
  const double cos_theta = std::cos(o.normal_angle_deg * std::numbers::pi / 180.0);
  // The tree holds the points unassigned when it was built; it is rebuilt
  // on the remaining ones whenever half of it has been taken, so that late
  // seeds (the leftovers of the first facets) do not scan the whole ball.
  std::vector<std::uint32_t> all(n);
  std::iota(all.begin(), all.end(), 0u);
  auto tree = std::make_unique<PointIndex>(pts, std::move(all), kLeafSize);
  std::size_t taken_since_build = 0;
  std::vector<Neighbour> found;
  for (const std::uint32_t s : order) {
    if (label[s] != kNone) continue;
    const auto f = static_cast<std::uint32_t>(seed_normal.size());
    const Vec3 ns = feat.normal[s];
    seed_normal.push_back(ns);
    label[s] = f;
    ++taken_since_build;
    if (ns.squaredNorm() > 0.0) {  // a seed with no plane takes nothing but itself
      tree->within(pts[s], r2, found);
      for (const auto& [local, d2] : found) {
        const std::uint32_t j = tree->subset()[local];
        if (label[j] != kNone) continue;
        if (line_cos(feat.normal[j], ns) < cos_theta) continue;             // (2) normal angle < theta
        if (std::abs((pts[j] - pts[s]).dot(ns)) >= o.plane_distance) continue;  // (3) plane distance < sigma1
        label[j] = f;                                                          // (1) |x - seed| < r: the ball
        ++taken_since_build;
      }
    }
    if (2 * taken_since_build > tree->subset().size() && tree->subset().size() > 64) {
      std::vector<std::uint32_t> rest;
      for (const std::uint32_t j : tree->subset())
        if (label[j] == kNone) rest.push_back(j);
      if (rest.empty()) break;
      tree = std::make_unique<PointIndex>(pts, std::move(rest), kLeafSize);
      taken_since_build = 0;
    }
  }
  return label;
}

struct FacetStats {
  Vec3 centroid = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  std::size_t points = 0;
};

// Centroid and PCA normal of every facet from per-facet sums about `shift`.
std::vector<FacetStats> facet_stats(const std::vector<Vec3>& pts, const std::vector<std::uint32_t>& label,
                                    std::size_t facets, const std::vector<FacetStats>& previous, const Vec3& shift) {
  std::vector<Vec3> sum(facets, Vec3::Zero());
  std::vector<Eigen::Matrix3d> outer(facets, Eigen::Matrix3d::Zero());
  std::vector<std::size_t> count(facets, 0);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3 d = pts[i] - shift;
    sum[label[i]] += d;
    outer[label[i]].noalias() += d * d.transpose();
    ++count[label[i]];
  }
  std::vector<FacetStats> out(facets);
  for (std::size_t f = 0; f < facets; ++f) {
    out[f].points = count[f];
    out[f].normal = previous[f].normal;
    if (count[f] == 0) continue;
    const double inv = 1.0 / static_cast<double>(count[f]);
    const Vec3 mean = sum[f] * inv;
    out[f].centroid = shift + mean;
    if (count[f] < 3) continue;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(outer[f] * inv - mean * mean.transpose());
    if (es.info() == Eigen::Success && es.eigenvalues()(1) > 1e-12 * es.eigenvalues()(2))
      out[f].normal = es.eigenvectors().col(0).normalized();
  }
  return out;
}

// Local k-means (II-G-1a, ours in detail: see the header). Returns rounds run.
int refine_facets(const std::vector<Vec3>& pts, const PointFeatures& feat, const FacetDelaunayOptions& o,
                  std::vector<std::uint32_t>& label, std::vector<FacetStats>& stats, const Vec3& shift) {
  const std::size_t n = pts.size();
  const double theta = o.normal_angle_deg * std::numbers::pi / 180.0;
  int rounds = 0;
  std::vector<std::uint32_t> next(n);
  for (; rounds < o.kmeans_iterations; ++rounds) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const tbb::blocked_range<std::size_t>& range) {
      for (std::size_t i = range.begin(); i != range.end(); ++i) {
        const Vec3& x = pts[i];
        const Vec3& ni = feat.normal[i];
        const auto cost = [&](std::uint32_t f) {
          const FacetStats& s = stats[f];
          const Vec3 d = x - s.centroid;
          const double angle = ni.squaredNorm() > 0.0 ? std::acos(std::min(1.0, line_cos(ni, s.normal))) : theta;
          const double a = d.norm() / o.facet_radius, b = angle / theta, c = d.dot(s.normal) / o.plane_distance;
          return a * a + b * b + c * c;
        };
        std::uint32_t best = label[i];
        double best_cost = cost(best);
        for (std::size_t c = 0; c < feat.g; ++c) {
          const std::uint32_t j = feat.adjacency[i * feat.g + c];
          if (j == kNone) continue;
          const std::uint32_t f = label[j];
          if (f == best) continue;
          const double v = cost(f);
          if (v < best_cost || (v == best_cost && f < best)) best = f, best_cost = v;
        }
        next[i] = best;
      }
    });
    std::size_t moved = 0;
    for (std::size_t i = 0; i < n; ++i) moved += next[i] != label[i];
    label.swap(next);
    stats = facet_stats(pts, label, stats.size(), stats, shift);
    if (moved == 0) {
      ++rounds;
      break;
    }
  }
  return rounds;
}

using K2 = CGAL::Exact_predicates_inexact_constructions_kernel;
using Delaunay = CGAL::Delaunay_triangulation_2<K2>;

// Steps b-d for one facet.
FacetInfo triangulate_facet(const std::vector<Vec3>& pts, const std::uint32_t* members, std::size_t m, double lambda) {
  FacetInfo info;
  info.points = m;
  const PlaneFit plane = fit_plane(pts, members, m);
  info.centroid = plane.centroid;
  if (!plane.ok) return info;  // fewer than 3 points, or collinear: no area
  Vec3 p = plane.normal;
  if (p.z() < 0.0) p = -p;  // unsigned normal: the smaller rotation onto +z
  info.normal = p;
  const Eigen::Matrix3d R = rodrigues_rotation(p, Vec3::UnitZ());
  std::vector<K2::Point_2> flat;
  flat.reserve(m);
  for (std::size_t j = 0; j < m; ++j) {
    const Vec3 q = R * (pts[members[j]] - plane.centroid);
    flat.emplace_back(q.x(), q.y());  // z := 0 (II-G-1b)
  }
  Delaunay dt(flat.begin(), flat.end());
  if (dt.dimension() < 2) return info;
  struct Tri {
    std::array<double, 3> side;
    double area;
  };
  std::vector<Tri> tris;
  tris.reserve(2 * m);
  std::vector<double> sides;
  sides.reserve(6 * m);
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    const auto &a = f->vertex(0)->point(), &b = f->vertex(1)->point(), &c = f->vertex(2)->point();
    Tri t{};
    t.side = {std::sqrt(CGAL::squared_distance(a, b)), std::sqrt(CGAL::squared_distance(b, c)),
              std::sqrt(CGAL::squared_distance(c, a))};
    t.area = 0.5 * std::abs((b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y()));
    tris.push_back(t);
    sides.insert(sides.end(), t.side.begin(), t.side.end());
  }
  info.triangles = tris.size();
  // II-G-1d: the median of all side lengths (upper median when even).
  auto mid = sides.begin() + static_cast<std::ptrdiff_t>(sides.size() / 2);
  std::nth_element(sides.begin(), mid, sides.end());
  info.median_side = *mid;
  const double limit = lambda * info.median_side;
  for (const auto& t : tris) {
    if (t.side[0] < limit && t.side[1] < limit && t.side[2] < limit)
      info.area += t.area;
    else
      ++info.dropped;
  }
  return info;
}

}  // namespace

Eigen::Matrix3d rodrigues_rotation(const Vec3& p, const Vec3& q) {
  // eq. 3: the axis p x q / (|p| |q|), made unit (the paper calls it "the
  // unit vector of the rotation axis"); theta the angle between p and q.
  const Vec3 axis = p.cross(q);
  const double s = axis.norm() / (p.norm() * q.norm());  // sin theta
  const double c = p.dot(q) / (p.norm() * q.norm());     // cos theta
  if (s < 1e-15) {
    if (c > 0.0) return Eigen::Matrix3d::Identity();
    // p = -q: any half turn about an axis perpendicular to p.
    Vec3 w = p.unitOrthogonal();
    return 2.0 * w * w.transpose() - Eigen::Matrix3d::Identity();
  }
  const Vec3 w = axis.normalized();
  Eigen::Matrix3d omega;  // eq. 4
  omega << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return Eigen::Matrix3d::Identity() + omega * s + omega * omega * (1.0 - c);  // eq. 2
}

const OptionTable<FacetDelaunayOptions>& FacetDelaunayOptions::table() {
  using O = FacetDelaunayOptions;
  static const auto t = OptionTable<O>()
      .option("neighbours", &O::neighbours, Range::closed(3, 1000), "count",
              "K: nearest neighbours of each point's PCA features", "mvs-ornamentals III-D-3: K = 150")
      .option("facet_radius", &O::facet_radius, Range::closed(1e-5, 10.0), "m",
              "r: points join a seed's facet within this distance of the seed",
              "mvs-ornamentals III-D-3: 0.067 m (Maranta), 0.060 m (Dieffenbachia)")
      .option("normal_angle_deg", &O::normal_angle_deg, Range::open_closed(0.0, 90.0), "deg",
              "theta: largest angle between a point's normal and the seed's",
              "mvs-ornamentals III-D-3 (after its ref. [51]): 23 deg")
      .option("plane_distance", &O::plane_distance, Range::closed(1e-6, 10.0), "m",
              "sigma1: largest distance of a point from the seed's plane",
              "mvs-ornamentals III-D-3 (after its ref. [51]): 0.025 m")
      .option("lambda", &O::lambda, Range::closed(1.0, 1000.0), "",
              "triangles with a side >= lambda x the facet's median side are dropped",
              "mvs-ornamentals II-G-1d, III-D-3 (Fig. 18): 3.0")
      .option("pca_iterations", &O::pca_iterations, Range::closed(1, 10), "count",
              "passes of the trimmed PCA of each neighbourhood", "ours: the paper says 'iterative PCA' without a count")
      .option("kmeans_iterations", &O::kmeans_iterations, Range::closed(0, 100), "count",
              "rounds of local k-means refinement of the facets' edges",
              "ours: the paper gives no count; AreaFacetSweep shows 0 vs 5")
      .option("growth_neighbours", &O::growth_neighbours, Range::closed(1, 100), "count",
              "nearest neighbours whose facets a point may move to in the k-means",
              "ours: 'local' is not quantified in the paper");
  return t;
}

FacetDelaunayResult area_facet_delaunay(const PointCloud& leaf, const FacetDelaunayOptions& o) {
  FacetDelaunayOptions::table().check(o);
  const PcaFrame frame = pca_frame(leaf.points, kId);  // 3 points, not coincident, not collinear
  const std::size_t n = leaf.size();
  // Work in Morton order: the ball queries then touch nearby memory
  // (graph.hpp: 3x faster kNN at 1M points).
  const auto order = morton_order(leaf.points);
  std::vector<Vec3> pts(n);
  for (std::size_t i = 0; i < n; ++i) pts[i] = leaf.points[order[i]];

  const PointFeatures feat = point_features(pts, o);
  std::vector<Vec3> seed_normal;
  std::vector<std::uint32_t> label = grow_facets(pts, feat, o, seed_normal);
  std::vector<FacetStats> stats(seed_normal.size());
  for (std::size_t f = 0; f < stats.size(); ++f) stats[f].normal = seed_normal[f].squaredNorm() > 0 ? seed_normal[f] : Vec3::UnitZ();
  stats = facet_stats(pts, label, stats.size(), stats, frame.centroid);

  FacetDelaunayResult result;
  result.kmeans_rounds = refine_facets(pts, feat, o, label, stats, frame.centroid);

  // Facets that kept points, renumbered in seed order; members grouped.
  std::vector<std::uint32_t> renumber(stats.size(), kNone);
  std::uint32_t facets = 0;
  for (std::size_t f = 0; f < stats.size(); ++f)
    if (stats[f].points > 0) renumber[f] = facets++;
  std::vector<std::size_t> start(facets + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++start[renumber[label[i]] + 1];
  for (std::size_t f = 0; f < facets; ++f) start[f + 1] += start[f];
  std::vector<std::uint32_t> members(n);
  {
    auto cursor = start;
    for (std::size_t i = 0; i < n; ++i) members[cursor[renumber[label[i]]]++] = static_cast<std::uint32_t>(i);
  }
  result.facets.resize(facets);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, facets, 1), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t f = range.begin(); f != range.end(); ++f)
      result.facets[f] = triangulate_facet(pts, members.data() + start[f], start[f + 1] - start[f], o.lambda);
  });
  for (const auto& f : result.facets) {
    result.leaf_area += f.area;
    result.triangles += f.triangles;
    result.dropped += f.dropped;
  }
  result.facet_of_point.resize(n);
  for (std::size_t i = 0; i < n; ++i) result.facet_of_point[order[i]] = renumber[label[i]];
  if (!(result.leaf_area > 0.0))
    fail(fmt::format("no facet kept a triangle ({} facets from {} points)", facets, n));
  return result;
}

Method area_facet_delaunay_method() {
  return make_method<FacetDelaunayOptions>(
      {.id = kId,
       .level = Level::Leaf,
       .traits = {Trait::LeafArea},
       .citation = {"mvs-ornamentals", "II-G-1 a-d, eq. 2-4; III-D-3"},
       .summary = "facet over-segmentation, Rodrigues rotation of each facet onto XOY, 2-D Delaunay per facet "
                  "without triangles of a side >= lambda x median; sum over facets"},
      [](const Sample& s, const FacetDelaunayOptions& o) {
        const auto r = area_facet_delaunay(s.cloud, o);
        Measurement out;
        out.values[Trait::LeafArea] = r.leaf_area;
        out.details["facets"] = static_cast<double>(r.facets.size());
        out.details["triangles"] = static_cast<double>(r.triangles);
        out.details["dropped_triangles"] = static_cast<double>(r.dropped);
        out.details["kmeans_rounds"] = static_cast<double>(r.kmeans_rounds);
        return out;
      });
}

}  // namespace tb
