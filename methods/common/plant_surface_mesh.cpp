// lettuce-kinect 2.4.2 triangulation: down-sampling, minimum-enclosing-ball
// triangles, abnormal-triangle filters, small components, three-edge holes,
// boundary smoothing (plant_surface_mesh.hpp says what each step is and why).
#include "methods/common/plant_surface_mesh.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <unordered_map>
#include <unordered_set>

#include "core/error.hpp"
#include "methods/common/graph.hpp"
#include "methods/common/delaunay_3d.hpp"
#include "methods/common/point_index.hpp"

namespace tb {
namespace {

// The k-d tree leaf size the meshes were made with (PointIndex: it decides
// which of equidistant points a query meets first).
constexpr int kLeafSize = 16;
using Tri = std::array<std::uint32_t, 3>;

constexpr double kDeg = std::numbers::pi / 180.0;
// A point counts as inside a ball when its squared distance is below
// radius² (1 - kInside): points on the sphere (cocircular samples) are not
// inside, whatever the rounding of the centre.
constexpr double kInside = 1e-9;

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

// 21 bits per index: at most 2^21 - 1 down-sampled points (a square metre of
// leaf at 1.4 mm spacing); checked by the caller.
constexpr std::uint32_t kMaxMeshPoints = (1u << 21) - 1;
std::uint64_t tri_key(Tri t) {
  std::sort(t.begin(), t.end());
  return (static_cast<std::uint64_t>(t[0]) << 42) | (static_cast<std::uint64_t>(t[1]) << 21) | t[2];
}
Tri tri_from_key(std::uint64_t k) {
  const std::uint64_t m = (1u << 21) - 1;
  return {static_cast<std::uint32_t>(k >> 42), static_cast<std::uint32_t>((k >> 21) & m),
          static_cast<std::uint32_t>(k & m)};
}

double tri_area(const std::vector<Vec3>& v, const Tri& t) {
  return 0.5 * (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).norm();
}

// Centre and squared radius of the minimum enclosing ball of a triangle.
struct Ball {
  Vec3 centre;
  double radius_sq;
};
Ball min_enclosing_ball(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, v = c - a, w = u.cross(v);
  const double ww = w.squaredNorm();
  // Obtuse (or right) at a vertex: the diametral ball of the opposite edge.
  if (u.dot(v) <= 0) return {0.5 * (b + c), 0.25 * (b - c).squaredNorm()};
  if ((a - b).dot(c - b) <= 0) return {0.5 * (a + c), 0.25 * (a - c).squaredNorm()};
  if ((a - c).dot(b - c) <= 0) return {0.5 * (a + b), 0.25 * (a - b).squaredNorm()};
  const Vec3 o = a + (u.squaredNorm() * v - v.squaredNorm() * u).cross(w) / (2.0 * ww);
  return {o, (o - a).squaredNorm()};
}

// Opening angle (rad) between two triangles on edge ab with third vertices
// c and d: 0 when they lie on top of each other, pi when they continue flat.
double opening(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 e = (b - a).normalized();
  Vec3 p = c - a, q = d - a;
  p -= p.dot(e) * e;
  q -= q.dot(e) * e;
  const double n = p.norm() * q.norm();
  if (!(n > 0)) return 0.0;
  return std::acos(std::clamp(p.dot(q) / n, -1.0, 1.0));
}

std::uint32_t third(const Tri& t, std::uint64_t edge) {
  const auto a = static_cast<std::uint32_t>(edge >> 32), b = static_cast<std::uint32_t>(edge & 0xffffffffu);
  for (auto x : t)
    if (x != a && x != b) return x;
  return t[0];
}

// Edge -> alive triangles, rebuilt after each filter (sorting 3 T entries).
struct EdgeFaces {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> entries;  // sorted by edge, then triangle
  void build(const std::vector<Tri>& tris, const std::vector<char>& alive) {
    entries.clear();
    for (std::uint32_t t = 0; t < tris.size(); ++t) {
      if (!alive[t]) continue;
      const auto& f = tris[t];
      for (int k = 0; k < 3; ++k) entries.emplace_back(edge_key(f[k], f[(k + 1) % 3]), t);
    }
    std::sort(entries.begin(), entries.end());
  }
  // Calls fn(edge, first, last) for each edge's run of entries.
  template <class Fn>
  void for_each_edge(Fn&& fn) const {
    for (std::size_t i = 0; i < entries.size();) {
      std::size_t j = i;
      while (j < entries.size() && entries[j].first == entries[i].first) ++j;
      fn(entries[i].first, i, j);
      i = j;
    }
  }
  [[nodiscard]] std::size_t count(std::uint64_t edge) const {
    auto r = std::equal_range(entries.begin(), entries.end(), std::make_pair(edge, 0u),
                              [](const auto& x, const auto& y) { return x.first < y.first; });
    return static_cast<std::size_t>(r.second - r.first);
  }
};

// Step 2: every triangle with edges < max_edge whose minimum enclosing ball
// holds no other point strictly inside (plant_surface_mesh.hpp: the non-obtuse ones
// are Delaunay facets; the obtuse ones come from the pair test).
struct Candidates {
  std::vector<Tri> tris;          // vertices sorted ascending
  std::vector<double> ball_r2;    // squared radius of each one's minimum enclosing ball
  std::vector<char> delaunay;     // whether it is a facet of the Delaunay triangulation
  std::size_t nonobtuse = 0;      // the first `nonobtuse` are the non-obtuse ones
  int dimension = -1;             // of the Delaunay triangulation
};

Candidates find_candidates(std::span<const Vec3> v, double max_edge, const std::string& method) {
  Candidates out;
  const double max_e2 = max_edge * max_edge;
  const PointIndex index(v, kLeafSize);
  const auto dt = delaunay_3(v);
  out.dimension = dt.dimension;
  std::vector<std::uint64_t> keys;
  if (dt.dimension == 3) {
    keys.reserve(4 * dt.cells.size());
    for (const auto& c : dt.cells)
      for (int k = 0; k < 4; ++k) keys.push_back(tri_key({c[(k + 1) % 4], c[(k + 2) % 4], c[(k + 3) % 4]}));
  } else if (dt.dimension == 2) {
    for (const auto& f : dt.faces) keys.push_back(tri_key(f));
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  auto add = [&](Tri t, double r2, bool delaunay) {
    std::sort(t.begin(), t.end());  // the filters expect sorted vertices
    out.tris.push_back(t);
    out.ball_r2.push_back(r2);
    out.delaunay.push_back(delaunay ? 1 : 0);
  };
  for (const auto key : keys) {
    const Tri t = tri_from_key(key);
    const Vec3 &a = v[t[0]], &b = v[t[1]], &c = v[t[2]];
    if ((a - b).squaredNorm() >= max_e2 || (b - c).squaredNorm() >= max_e2 || (a - c).squaredNorm() >= max_e2)
      continue;
    if ((b - a).dot(c - a) < 0 || (a - b).dot(c - b) < 0 || (a - c).dot(b - c) < 0) continue;  // obtuse: below
    if (!((b - a).cross(c - a).squaredNorm() > 0)) continue;
    const Ball ball = min_enclosing_ball(a, b, c);
    bool empty = true;
    index.for_each_within(ball.centre, ball.radius_sq * (1 - kInside), [&](std::uint32_t j, double) {
      if (j == t[0] || j == t[1] || j == t[2]) return true;
      empty = false;
      return false;
    });
    if (empty) add(t, ball.radius_sq, true);
  }
  out.nonobtuse = out.tris.size();

  // Obtuse: for each pair a < b closer than max_edge, the points strictly
  // inside the diametral ball; exactly one, c, makes abc a triangle whose
  // minimum enclosing ball (that ball) holds no other point. Such a c is
  // closer to a than b is, so a's neighbours suffice.
  const auto near = radius_graph(v, max_edge, method);
  for (std::uint32_t a = 0; a < v.size(); ++a) {
    const std::size_t first = near.offsets[a], last = near.offsets[a + 1];
    for (std::size_t i = first; i < last; ++i) {
      const std::uint32_t b = near.targets[i];
      if (b <= a) continue;
      const Vec3 m = 0.5 * (v[a] + v[b]);
      const double r2 = 0.25 * (v[a] - v[b]).squaredNorm() * (1 - kInside);
      std::uint32_t inside = 0, found = 0;
      for (std::size_t j = first; j < last && found < 2; ++j) {
        const std::uint32_t c = near.targets[j];
        if (c != b && (v[c] - m).squaredNorm() < r2) inside = c, ++found;
      }
      if (found != 1) continue;
      if (!((v[b] - v[a]).cross(v[inside] - v[a]).squaredNorm() > 0)) continue;
      add({a, b, inside}, 0.25 * (v[a] - v[b]).squaredNorm(),
          std::binary_search(keys.begin(), keys.end(), tri_key({a, b, inside})));
    }
  }
  return out;
}

// --- step 1: down-sampling -------------------------------------------------

}  // namespace

std::vector<Vec3> merge_close_points(std::span<const Vec3> points, double spacing, std::size_t* rounds) {
  if (!(spacing > 0) || !std::isfinite(spacing))
    fail_usage(fmt::format("merge_close_points: spacing must be > 0 m, got {}", spacing));
  if (rounds) *rounds = 0;
  if (points.empty()) return {};
  // Morton order: clusters grow in space order, so the result does not depend
  // on the order the scan lists its points in (up to ties in the order).
  const auto order = morton_order(points);
  std::vector<Vec3> sorted(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = points[order[i]];
  const double s2 = spacing * spacing;

  std::vector<Vec3> reps;
  std::vector<double> weight;
  // A first greedy pass (ours, for speed: a 1M-point scan would need about
  // five pairwise rounds): a seed takes every unclaimed point within half the
  // spacing, so that no merge joins points further apart than the pairwise
  // rounds would; their weighted centroid stands for them.
  {
    const PointIndex index(sorted, kLeafSize);
    std::vector<char> taken(sorted.size(), 0);
    for (std::size_t i = 0; i < sorted.size(); ++i) {
      if (taken[i]) continue;
      Vec3 sum = Vec3::Zero();
      double n = 0;
      index.for_each_within(sorted[i], 0.25 * s2, [&](std::uint32_t j, double) {
        if (!taken[j]) taken[j] = 1, sum += sorted[j], n += 1;
        return true;
      });
      if (!taken[i]) taken[i] = 1, sum += sorted[i], n += 1;  // distance 0 is found; kept for clarity
      reps.push_back(sum / n);
      weight.push_back(n);
    }
  }
  // Centroids may end up closer than `spacing`: merge pairs until none is.
  // Each round, an untouched point takes its nearest untouched neighbour
  // closer than `spacing` (their weighted centroid replaces both); merged
  // points wait for the next round, whose index sees their new positions.
  for (std::size_t round = 1;; ++round) {
    enum : char { kUntouched, kAbsorber, kAbsorbed };
    std::vector<char> state(reps.size(), kUntouched);
    std::vector<Vec3> moved = reps;
    std::size_t merges = 0;
    {
      const PointIndex index(reps, kLeafSize);
      for (std::uint32_t i = 0; i < reps.size(); ++i) {
        if (state[i] != kUntouched) continue;
        std::uint32_t best = i;
        double best_d = s2;
        index.for_each_within(reps[i], s2, [&](std::uint32_t j, double d) {
          if (j != i && state[j] == kUntouched && (d < best_d || (d == best_d && j < best))) best = j, best_d = d;
          return true;
        });
        if (best == i) continue;
        const double w = weight[i] + weight[best];
        moved[i] = (weight[i] * reps[i] + weight[best] * reps[best]) / w;
        weight[i] = w;
        state[i] = kAbsorber;
        state[best] = kAbsorbed;
        ++merges;
      }
    }
    if (merges == 0) break;
    if (rounds) *rounds = round;
    std::size_t k = 0;
    for (std::size_t i = 0; i < reps.size(); ++i)
      if (state[i] != kAbsorbed) moved[k] = moved[i], weight[k] = weight[i], ++k;
    moved.resize(k);
    weight.resize(k);
    reps.swap(moved);
  }
  return reps;
}

namespace {

// Union-find over triangle indices (components, vertex fans).
struct Dsu {
  std::vector<std::uint32_t> parent;
  explicit Dsu(std::size_t n) : parent(n) {
    for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<std::uint32_t>(i);
  }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// The steps 2-6 on the down-sampled points `v`.
class Builder {
 public:
  Builder(std::vector<Vec3> points, const PlantMeshOptions& o, const std::string& method, PlantMeshStats& st)
      : v_(std::move(points)), o_(o), method_(method), st_(st) {}

  TriangleMesh run() {
    candidates();
    if (tris_.empty())
      fail(fmt::format("{}: no triangle with edges shorter than tri_edge_length {} m and an empty enclosing ball "
                       "among {} down-sampled points (points too sparse, or collinear)",
                       method_, o_.tri_edge_length, v_.size()));
    alive_.assign(tris_.size(), 1);
    remove_perpendicular();
    remove_redundant_pairs();
    remove_overlapping();
    remove_multi_edges();
    remove_suspended();
    for (int pass = 0; pass < 10 && remove_multi_vertices(); ++pass) {
    }
    remove_small_components();
    orient();
    const auto loops = fill_holes_and_trace_boundary();
    st_.area_before_smoothing = area();
    smooth_boundary(loops);
    return output();
  }

 private:
  std::vector<Vec3> v_;
  const PlantMeshOptions& o_;
  const std::string& method_;
  PlantMeshStats& st_;
  std::vector<Tri> tris_;
  std::vector<double> ball_r2_;  // squared radius of each triangle's minimum enclosing ball
  std::vector<char> delaunay_;   // whether it is a facet of the 3-D (or 2-D) Delaunay triangulation
  std::vector<char> alive_;
  EdgeFaces ef_;

  [[nodiscard]] double area() const {
    double a = 0;
    for (std::size_t t = 0; t < tris_.size(); ++t)
      if (alive_[t]) a += tri_area(v_, tris_[t]);
    return a;
  }

  // Step 2 (find_candidates, above).
  void candidates() {
    auto c = find_candidates(v_, o_.tri_edge_length, method_);
    st_.delaunay_dimension = c.dimension;
    st_.candidates_nonobtuse = c.nonobtuse;
    st_.candidates_obtuse = c.tris.size() - c.nonobtuse;
    tris_ = std::move(c.tris);
    ball_r2_ = std::move(c.ball_r2);
    delaunay_ = std::move(c.delaunay);
  }

  // Unit normal of the local surface at every point: PCA of the point and
  // its normal_neighbours nearest.
  [[nodiscard]] std::vector<Vec3> surface_normals() const {
    const int k = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(o_.normal_neighbours), v_.size() - 1));
    const auto table = nearest_neighbours(v_, k, method_);
    std::vector<Vec3> n(v_.size());
    for (std::size_t i = 0; i < v_.size(); ++i) {
      Vec3 mean = v_[i];
      for (auto j : table.row(i)) mean += v_[j];
      mean /= static_cast<double>(table.k + 1);
      Eigen::Matrix3d cov = (v_[i] - mean) * (v_[i] - mean).transpose();
      for (auto j : table.row(i)) cov += (v_[j] - mean) * (v_[j] - mean).transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
      eig.computeDirect(cov);
      n[i] = eig.eigenvectors().col(0);  // ascending: the least variance
    }
    return n;
  }

  void remove_perpendicular() {
    if (o_.perpendicular_deg >= 90.0) return;
    const auto normals = surface_normals();
    const double min_cos = std::cos(o_.perpendicular_deg * kDeg);
    for (std::size_t t = 0; t < tris_.size(); ++t) {
      const auto& f = tris_[t];
      const Vec3 nt = (v_[f[1]] - v_[f[0]]).cross(v_[f[2]] - v_[f[0]]).normalized();
      const double c = (std::abs(nt.dot(normals[f[0]])) + std::abs(nt.dot(normals[f[1]])) +
                        std::abs(nt.dot(normals[f[2]]))) / 3.0;
      if (c < min_cos) alive_[t] = 0, ++st_.removed_perpendicular;
    }
  }

  // All four faces of a tetrahedron kept: the two on the longer diagonal go.
  void remove_redundant_pairs() {
    std::unordered_map<std::uint64_t, std::uint32_t> by_key;
    by_key.reserve(tris_.size() * 2);
    for (std::uint32_t t = 0; t < tris_.size(); ++t)
      if (alive_[t]) by_key.emplace(tri_key(tris_[t]), t);
    auto alive_face = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) -> std::int64_t {
      const auto it = by_key.find(tri_key({a, b, c}));
      return it != by_key.end() && alive_[it->second] ? static_cast<std::int64_t>(it->second) : -1;
    };
    ef_.build(tris_, alive_);
    std::vector<std::array<std::uint32_t, 4>> tets;
    ef_.for_each_edge([&](std::uint64_t e, std::size_t i, std::size_t j) {
      const auto a = static_cast<std::uint32_t>(e >> 32), b = static_cast<std::uint32_t>(e & 0xffffffffu);
      for (std::size_t x = i; x < j; ++x)
        for (std::size_t y = x + 1; y < j; ++y) {
          const auto c = third(tris_[ef_.entries[x].second], e), d = third(tris_[ef_.entries[y].second], e);
          if (alive_face(a, c, d) >= 0 && alive_face(b, c, d) >= 0) {
            std::array<std::uint32_t, 4> q{a, b, c, d};
            std::sort(q.begin(), q.end());
            tets.push_back(q);
          }
        }
    });
    std::sort(tets.begin(), tets.end());
    tets.erase(std::unique(tets.begin(), tets.end()), tets.end());
    for (const auto& q : tets) {
      std::array<std::int64_t, 4> face{};  // face k omits vertex k
      bool all = true;
      for (int k = 0; k < 4; ++k) {
        face[k] = alive_face(q[(k + 1) % 4], q[(k + 2) % 4], q[(k + 3) % 4]);
        all = all && face[k] >= 0;
      }
      if (!all) continue;
      // The diagonals of a flat quadrilateral are the pair of opposite edges
      // with the largest sum (triangle inequality in a convex quadrilateral).
      const std::array<std::array<int, 4>, 3> opposite{{{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}}};
      auto len = [&](int i, int j) { return (v_[q[i]] - v_[q[j]]).norm(); };
      int best = 0;
      double best_sum = -1;
      for (int p = 0; p < 3; ++p) {
        const double sum = len(opposite[p][0], opposite[p][1]) + len(opposite[p][2], opposite[p][3]);
        if (sum > best_sum) best_sum = sum, best = p;
      }
      const auto& pr = opposite[best];
      const bool first_longer = len(pr[0], pr[1]) >= len(pr[2], pr[3]);
      const int x = first_longer ? pr[0] : pr[2], y = first_longer ? pr[1] : pr[3];
      // The faces holding both x and y omit one of the other two vertices.
      for (int k = 0; k < 4; ++k)
        if (k != x && k != y) alive_[static_cast<std::size_t>(face[k])] = 0, ++st_.removed_redundant_pairs;
    }
  }

  void remove_overlapping() {
    if (o_.overlap_fold_deg <= 0) return;
    const double limit = o_.overlap_fold_deg * kDeg;
    ef_.build(tris_, alive_);
    std::vector<std::vector<std::uint32_t>> partners(tris_.size());
    ef_.for_each_edge([&](std::uint64_t e, std::size_t i, std::size_t j) {
      const auto a = static_cast<std::uint32_t>(e >> 32), b = static_cast<std::uint32_t>(e & 0xffffffffu);
      for (std::size_t x = i; x < j; ++x)
        for (std::size_t y = x + 1; y < j; ++y) {
          const auto t = ef_.entries[x].second, u = ef_.entries[y].second;
          if (opening(v_[a], v_[b], v_[third(tris_[t], e)], v_[third(tris_[u], e)]) < limit) {
            partners[t].push_back(u);
            partners[u].push_back(t);
          }
        }
    });
    // A greedy maximal independent set of the conflict graph, best first:
    // a triangle stays unless a partner that stays is better. Best: a
    // Delaunay facet before a non-Delaunay triangle (the paper's criterion is
    // "similar to the Delaunay triangulation"), then the smaller enclosing
    // ball. (Removing every triangle that has a live partner, largest ball
    // first, cascades along chains of conflicts and left holes: -9.7 % on a
    // flat disk against -4.4 % now, -4.1 % being the down-sampling's.)
    std::vector<std::uint32_t> order;
    for (std::uint32_t t = 0; t < tris_.size(); ++t)
      if (alive_[t] && !partners[t].empty()) order.push_back(t);
    std::sort(order.begin(), order.end(), [&](auto x, auto y) {
      if (delaunay_[x] != delaunay_[y]) return delaunay_[x] > delaunay_[y];
      return ball_r2_[x] != ball_r2_[y] ? ball_r2_[x] < ball_r2_[y] : x < y;
    });
    std::vector<char> stays(tris_.size(), 0);
    for (const auto t : order) {
      bool beaten = false;
      for (const auto u : partners[t]) beaten = beaten || stays[u];
      if (beaten) {
        alive_[t] = 0, ++st_.removed_overlapping;
      } else {
        stays[t] = 1;
      }
    }
  }

  void remove_multi_edges() {
    ef_.build(tris_, alive_);
    ef_.for_each_edge([&](std::uint64_t e, std::size_t i, std::size_t j) {
      std::vector<std::uint32_t> on;
      for (std::size_t x = i; x < j; ++x)
        if (alive_[ef_.entries[x].second]) on.push_back(ef_.entries[x].second);
      if (on.size() <= 2) return;
      const auto a = static_cast<std::uint32_t>(e >> 32), b = static_cast<std::uint32_t>(e & 0xffffffffu);
      std::size_t keep0 = 0, keep1 = 1;
      double best = -1;
      for (std::size_t x = 0; x < on.size(); ++x)
        for (std::size_t y = x + 1; y < on.size(); ++y) {
          const double open = opening(v_[a], v_[b], v_[third(tris_[on[x]], e)], v_[third(tris_[on[y]], e)]);
          if (open > best) best = open, keep0 = x, keep1 = y;
        }
      for (std::size_t x = 0; x < on.size(); ++x)
        if (x != keep0 && x != keep1) alive_[on[x]] = 0, ++st_.removed_multi_edge;
    });
  }

  void remove_suspended() {
    ef_.build(tris_, alive_);
    std::vector<char> drop(tris_.size(), 0);
    std::vector<std::uint32_t> neighbours;
    for (std::uint32_t t = 0; t < tris_.size(); ++t) {
      if (!alive_[t]) continue;
      neighbours.clear();
      std::uint64_t via = 0;
      for (int k = 0; k < 3; ++k) {
        const auto e = edge_key(tris_[t][k], tris_[t][(k + 1) % 3]);
        auto r = std::equal_range(ef_.entries.begin(), ef_.entries.end(), std::make_pair(e, 0u),
                                  [](const auto& x, const auto& y) { return x.first < y.first; });
        for (auto it = r.first; it != r.second; ++it)
          if (it->second != t) neighbours.push_back(it->second), via = e;
      }
      if (neighbours.empty()) {
        drop[t] = 1;
      } else if (neighbours.size() == 1) {
        const auto a = static_cast<std::uint32_t>(via >> 32), b = static_cast<std::uint32_t>(via & 0xffffffffu);
        const double open = opening(v_[a], v_[b], v_[third(tris_[t], via)], v_[third(tris_[neighbours[0]], via)]);
        if (open < 0.5 * std::numbers::pi) drop[t] = 1;  // a fin folded back from the only triangle it hangs on
      }
    }
    for (std::size_t t = 0; t < tris_.size(); ++t)
      if (drop[t]) alive_[t] = 0, ++st_.removed_suspended;
  }

  // A vertex whose triangles form several edge-connected fans keeps the fan
  // of largest area. Returns whether anything was removed.
  bool remove_multi_vertices() {
    std::vector<std::vector<std::uint32_t>> around(v_.size());
    for (std::uint32_t t = 0; t < tris_.size(); ++t)
      if (alive_[t])
        for (auto x : tris_[t]) around[x].push_back(t);
    bool any = false;
    for (std::uint32_t p = 0; p < v_.size(); ++p) {
      auto& ts = around[p];
      ts.erase(std::remove_if(ts.begin(), ts.end(), [&](auto t) { return !alive_[t]; }), ts.end());
      if (ts.size() < 2) continue;
      Dsu dsu(ts.size());
      for (std::size_t x = 0; x < ts.size(); ++x)
        for (std::size_t y = x + 1; y < ts.size(); ++y) {
          // Joined through an edge p-w: they share a second vertex.
          int shared = 0;
          for (auto a : tris_[ts[x]])
            for (auto b : tris_[ts[y]]) shared += a == b;
          if (shared >= 2) dsu.join(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y));
        }
      std::vector<double> fan_area(ts.size(), 0.0);
      for (std::size_t x = 0; x < ts.size(); ++x) fan_area[dsu.find(static_cast<std::uint32_t>(x))] += tri_area(v_, tris_[ts[x]]);
      std::uint32_t best = dsu.find(0);
      bool several = false;
      for (std::size_t x = 0; x < ts.size(); ++x) {
        const auto r = dsu.find(static_cast<std::uint32_t>(x));
        if (r != best) several = true;
        if (fan_area[r] > fan_area[best]) best = r;
      }
      if (!several) continue;
      for (std::size_t x = 0; x < ts.size(); ++x)
        if (dsu.find(static_cast<std::uint32_t>(x)) != best) alive_[ts[x]] = 0, ++st_.removed_multi_vertex, any = true;
    }
    return any;
  }

  void remove_small_components() {
    ef_.build(tris_, alive_);
    Dsu dsu(tris_.size());
    ef_.for_each_edge([&](std::uint64_t, std::size_t i, std::size_t j) {
      for (std::size_t x = i + 1; x < j; ++x) dsu.join(ef_.entries[i].second, ef_.entries[x].second);
    });
    std::vector<double> comp(tris_.size(), 0.0);
    for (std::uint32_t t = 0; t < tris_.size(); ++t)
      if (alive_[t]) comp[dsu.find(t)] += tri_area(v_, tris_[t]);
    std::vector<char> counted(tris_.size(), 0);
    for (std::uint32_t t = 0; t < tris_.size(); ++t) {
      if (!alive_[t]) continue;
      const auto r = dsu.find(t);
      if (comp[r] < o_.min_component_area) {
        alive_[t] = 0, ++st_.removed_small_components;
      } else if (!counted[r]) {
        counted[r] = 1, ++st_.components;
      }
    }
  }

  // Consistent orientation per component (breadth first from its first
  // triangle); a triangle that cannot agree with both neighbours goes.
  void orient() {
    ef_.build(tris_, alive_);
    std::vector<char> seen(tris_.size(), 0), conflict(tris_.size(), 0);
    auto has_directed = [](const Tri& t, std::uint32_t x, std::uint32_t y) {
      for (int k = 0; k < 3; ++k)
        if (t[k] == x && t[(k + 1) % 3] == y) return true;
      return false;
    };
    std::vector<std::uint32_t> queue;
    for (std::uint32_t s = 0; s < tris_.size(); ++s) {
      if (!alive_[s] || seen[s]) continue;
      seen[s] = 1;
      queue.assign(1, s);
      for (std::size_t qi = 0; qi < queue.size(); ++qi) {
        const auto t = queue[qi];
        if (conflict[t]) continue;
        const Tri f = tris_[t];
        for (int k = 0; k < 3; ++k) {
          const auto x = f[k], y = f[(k + 1) % 3];
          const auto e = edge_key(x, y);
          auto r = std::equal_range(ef_.entries.begin(), ef_.entries.end(), std::make_pair(e, 0u),
                                    [](const auto& p, const auto& q) { return p.first < q.first; });
          for (auto it = r.first; it != r.second; ++it) {
            const auto u = it->second;
            if (u == t || !alive_[u]) continue;
            if (!seen[u]) {
              seen[u] = 1;
              if (has_directed(tris_[u], x, y)) std::swap(tris_[u][1], tris_[u][2]);
              queue.push_back(u);
            } else if (!conflict[u] && has_directed(tris_[u], x, y)) {
              conflict[u] = 1;
            }
          }
        }
      }
    }
    for (std::size_t t = 0; t < tris_.size(); ++t)
      if (conflict[t]) alive_[t] = 0, ++st_.removed_orientation;
  }

  // Boundary loops of the oriented mesh; loops of at most max_hole_edges
  // edges are closed by a triangle and dropped from the list.
  std::vector<std::vector<std::uint32_t>> fill_holes_and_trace_boundary() {
    ef_.build(tris_, alive_);
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> next(v_.size(), kNone);
    std::vector<char> ambiguous(v_.size(), 0);
    for (std::uint32_t t = 0; t < tris_.size(); ++t) {
      if (!alive_[t]) continue;
      for (int k = 0; k < 3; ++k) {
        const auto x = tris_[t][k], y = tris_[t][(k + 1) % 3];
        if (ef_.count(edge_key(x, y)) != 1) continue;
        if (next[x] != kNone) ambiguous[x] = 1;
        next[x] = y;
      }
    }
    std::vector<std::vector<std::uint32_t>> loops;
    std::vector<char> visited(v_.size(), 0);
    for (std::uint32_t s = 0; s < v_.size(); ++s) {
      if (next[s] == kNone || visited[s]) continue;
      std::vector<std::uint32_t> loop;
      std::uint32_t x = s;
      bool closed = false;
      while (x != kNone && !visited[x] && !ambiguous[x]) {
        visited[x] = 1;
        loop.push_back(x);
        x = next[x];
        if (x == s) closed = true;
      }
      if (closed) loops.push_back(std::move(loop));
    }
    std::unordered_set<std::uint64_t> existing;
    for (std::size_t t = 0; t < tris_.size(); ++t)
      if (alive_[t]) existing.insert(tri_key(tris_[t]));
    std::vector<std::vector<std::uint32_t>> open;
    for (auto& loop : loops) {
      if (loop.size() == 3 && o_.max_hole_edges >= 3 && !existing.count(tri_key({loop[0], loop[1], loop[2]}))) {
        // The loop runs against the neighbours' orientation; the new
        // triangle takes the reverse.
        tris_.push_back({loop[0], loop[2], loop[1]});
        ball_r2_.push_back(0.0);
        delaunay_.push_back(0);
        alive_.push_back(1);
        ++st_.holes_filled;
        continue;
      }
      if (loop.size() >= 4 && loop.size() <= 8) ++st_.holes_four_to_eight;
      st_.boundary_vertices += loop.size();
      open.push_back(std::move(loop));
    }
    st_.boundary_loops = open.size();
    return open;
  }

  // Step 6 (plant_surface_mesh.hpp): boundary vertices to the tent-weighted average
  // of their loop within BoundarySmoothR of arc length; interior vertices
  // next to them half-way to their neighbours' average.
  void smooth_boundary(const std::vector<std::vector<std::uint32_t>>& loops) {
    const double R = o_.boundary_smooth_radius;
    if (!(R > 0) || loops.empty()) return;
    std::vector<Vec3> moved = v_;
    std::vector<char> on_boundary(v_.size(), 0);
    for (const auto& loop : loops) {
      const std::size_t n = loop.size();
      std::vector<double> step(n);  // arc length from loop[i] to loop[i + 1]
      for (std::size_t i = 0; i < n; ++i) step[i] = (v_[loop[(i + 1) % n]] - v_[loop[i]]).norm();
      for (std::size_t i = 0; i < n; ++i) {
        on_boundary[loop[i]] = 1;
        Vec3 sum = v_[loop[i]];
        double w_sum = 1.0;
        std::size_t used = 0;
        double d = 0;
        for (std::size_t k = 1; k < n && used < n - 1; ++k, ++used) {  // forward
          d += step[(i + k - 1) % n];
          if (d >= R) break;
          sum += (1 - d / R) * v_[loop[(i + k) % n]];
          w_sum += 1 - d / R;
        }
        d = 0;
        for (std::size_t k = 1; k < n && used < n - 1; ++k, ++used) {  // backward
          d += step[(i + n - k) % n];
          if (d >= R) break;
          sum += (1 - d / R) * v_[loop[(i + n - k) % n]];
          w_sum += 1 - d / R;
        }
        moved[loop[i]] = sum / w_sum;
      }
    }
    // Interior neighbours follow half-way.
    std::vector<std::vector<std::uint32_t>> adj(v_.size());
    for (std::size_t t = 0; t < tris_.size(); ++t)
      if (alive_[t])
        for (int k = 0; k < 3; ++k) {
          adj[tris_[t][k]].push_back(tris_[t][(k + 1) % 3]);
          adj[tris_[t][(k + 1) % 3]].push_back(tris_[t][k]);
        }
    std::vector<Vec3> out = moved;
    for (std::uint32_t p = 0; p < v_.size(); ++p) {
      if (on_boundary[p] || adj[p].empty()) continue;
      bool touches = false;
      for (auto q : adj[p]) touches = touches || on_boundary[q];
      if (!touches) continue;
      Vec3 mean = Vec3::Zero();
      for (auto q : adj[p]) mean += moved[q];
      mean /= static_cast<double>(adj[p].size());
      out[p] = 0.5 * (moved[p] + mean);
    }
    v_.swap(out);
  }

  TriangleMesh output() const {
    TriangleMesh m;
    constexpr std::int32_t kUnused = -1;
    std::vector<std::int32_t> index(v_.size(), kUnused);
    for (std::size_t t = 0; t < tris_.size(); ++t) {
      if (!alive_[t]) continue;
      std::array<std::int32_t, 3> f{};
      for (int k = 0; k < 3; ++k) {
        auto& id = index[tris_[t][k]];
        if (id == kUnused) id = static_cast<std::int32_t>(m.vertices.size()), m.vertices.push_back(v_[tris_[t][k]]);
        f[k] = id;
      }
      m.faces.push_back(f);
    }
    return m;
  }
};

}  // namespace

std::vector<std::array<std::uint32_t, 3>> min_ball_triangles(std::span<const Vec3> points, double max_edge) {
  if (!(max_edge > 0) || !std::isfinite(max_edge))
    fail_usage(fmt::format("min_ball_triangles: max_edge must be > 0 m, got {}", max_edge));
  if (points.size() < 3) return {};
  if (points.size() > kMaxMeshPoints)
    fail_usage(fmt::format("min_ball_triangles: at most {} points, got {}", kMaxMeshPoints, points.size()));
  auto c = find_candidates(points, max_edge, "min_ball_triangles");
  std::sort(c.tris.begin(), c.tris.end());
  return c.tris;
}

std::string PlantMeshStats::text() const {
  return fmt::format(
      "mesh: {} points merged to {} ({} rounds); candidates {} non-obtuse + {} obtuse; removed {} perpendicular, "
      "{} redundant pairs, {} overlapping, {} multi-edge, {} suspended, {} multi-vertex, {} orientation, {} in "
      "small components; {} components, {} three-edge holes filled, {} loops of 4-8 edges left, {} boundary "
      "loops; area {:.6g} m2 before boundary smoothing",
      input_points, merged_points, merge_rounds, candidates_nonobtuse, candidates_obtuse, removed_perpendicular,
      removed_redundant_pairs, removed_overlapping, removed_multi_edge, removed_suspended, removed_multi_vertex,
      removed_orientation, removed_small_components, components, holes_filled, holes_four_to_eight, boundary_loops,
      area_before_smoothing);
}

const OptionTable<PlantMeshOptions>& PlantMeshOptions::table() {
  using O = PlantMeshOptions;
  static const auto t =
      OptionTable<O>()
          .option("point_spacing", &O::point_spacing, Range::closed(1e-5, 0.05), "m",
                  "PointSpacing: least distance between down-sampled points", "lettuce-kinect 2.4.2, Table 2")
          .option("tri_edge_length", &O::tri_edge_length, Range::closed(1e-5, 0.2), "m",
                  "TriEdgeLength: every triangle edge is shorter",
                  "lettuce-kinect 2.4.2, Table 2 ('adjusted together' with PointSpacing)")
          .option("boundary_smooth_radius", &O::boundary_smooth_radius, Range::closed(0.0, 0.2), "m",
                  "BoundarySmoothR: smoothing range along the mesh boundary (0: none)", "lettuce-kinect 2.4.2, Table 2")
          .option("perpendicular_deg", &O::perpendicular_deg, Range::closed(0.0, 90.0), "deg",
                  "triangles further than this from the local surface normal are removed (90: off)",
                  "ours: lettuce-kinect 2.4.2 names the filter, not its threshold; curvature over TriEdgeLength "
                  "tilts a lettuce leaf's genuine triangles by < 25 deg, bridges between layers stand at > 75 deg")
          .option("normal_neighbours", &O::normal_neighbours, Range::closed(5, 100), "count",
                  "nearest points for the local surface normal (PCA)",
                  "ours: a disk of ~ 2.3 PointSpacing, inside one leaf where leaves lie 5 mm apart")
          .option("overlap_fold_deg", &O::overlap_fold_deg, Range::closed(0.0, 90.0), "deg",
                  "two triangles on an edge opening by less than this overlap; one goes (0: off)",
                  "ours: lettuce-kinect 2.4.2 names redundant paired triangles; genuine surfaces fold by much "
                  "less at this scale (an opening of 30 deg is a 150 deg crease)")
          .option("min_component_area", &O::min_component_area, Range::closed(0.0, 1.0), "m2",
                  "components of less total area are removed",
                  "ours: lettuce-kinect 2.4.2 says 'small total area'; 0.5 cm2 is a fifth of the smallest lettuce "
                  "leaf at day 28, ~ 25 triangles at the default spacing")
          .option("max_hole_edges", &O::max_hole_edges, Range::closed(0, 3), "count",
                  "holes with at most this many edges are closed (0: off)", "lettuce-kinect 2.4.2: three-edge holes");
  return t;
}

void PlantMeshStats::add_details(std::map<std::string, double>& d) const {
  const auto put = [&](const char* key, std::size_t value) { d[std::string("mesh_") + key] = static_cast<double>(value); };
  put("input_points", input_points);
  put("merged_points", merged_points);
  put("merge_rounds", merge_rounds);
  put("candidates_nonobtuse", candidates_nonobtuse);
  put("candidates_obtuse", candidates_obtuse);
  put("removed_perpendicular", removed_perpendicular);
  put("removed_redundant_pairs", removed_redundant_pairs);
  put("removed_overlapping", removed_overlapping);
  put("removed_multi_edge", removed_multi_edge);
  put("removed_suspended", removed_suspended);
  put("removed_multi_vertex", removed_multi_vertex);
  put("removed_orientation", removed_orientation);
  put("removed_small_components", removed_small_components);
  put("components", components);
  put("holes_filled", holes_filled);
  put("holes_four_to_eight", holes_four_to_eight);
  put("boundary_loops", boundary_loops);
  d["mesh_area_before_smoothing_m2"] = area_before_smoothing;
}

PlantMesh plant_mesh(std::span<const Vec3> points, const PlantMeshOptions& options, const std::string& method) {
  PlantMeshOptions::table().check(options);
  if (points.size() < 3) fail(fmt::format("{}: need at least 3 points, got {}", method, points.size()));
  for (const auto& p : points)
    if (!p.allFinite()) fail(fmt::format("{}: a point is not finite ({}, {}, {})", method, p.x(), p.y(), p.z()));
  PlantMesh out;
  auto& st = out.stats;
  st.input_points = points.size();
  auto merged = merge_close_points(points, options.point_spacing, &st.merge_rounds);
  st.merged_points = merged.size();
  if (merged.size() < 3)
    fail(fmt::format("{}: need at least 3 points after merging points closer than point_spacing {} m, got {}",
                     method, options.point_spacing, merged.size()));
  if (merged.size() > kMaxMeshPoints)
    fail(fmt::format("{}: at most {} points after merging, got {} (raise point_spacing)", method, kMaxMeshPoints,
                     merged.size()));
  Builder builder(std::move(merged), options, method, st);
  out.mesh = builder.run();
  if (out.mesh.faces.empty())
    fail(fmt::format("{}: every triangle was removed as abnormal or in a small component ({})", method, st.text()));
  return out;
}

}  // namespace tb
