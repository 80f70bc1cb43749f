// volume.tetra_grid: short-edged tetrahedra on the leaf mesh's vertices and
// the grid count of eq. 11 (see tetra_grid.hpp).
#include "methods/volume/tetra_grid.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "methods/common/delaunay_3d.hpp"
#include "methods/common/graph.hpp"

namespace tb {
namespace {
constexpr const char* kId = "volume.tetra_grid";
// Lattice points within this many lattice units of a face count as on it.
constexpr double kFaceSlack = 1e-9;
constexpr std::int64_t kMaxBlocks = std::int64_t{1} << 26;

// Lattice points as bits in blocks of 8 x 8 x 8, allocated only where a
// tetrahedron may fall (reserve first, then mark from many threads).
// Coordinates are lattice indices relative to the lattice's origin.
class SparseLattice {
 public:
  SparseLattice(std::int64_t ni, std::int64_t nj, std::int64_t nk, const std::string& method)
      : ni_(ni), nj_(nj), nk_(nk), bi_((ni + 7) / 8), bj_((nj + 7) / 8), bk_((nk + 7) / 8) {
    if (bi_ * bj_ * bk_ > kMaxBlocks)
      fail(fmt::format("{}: a lattice of {} x {} x {} points is too large (at most 2^26 blocks of 8^3; raise "
                       "volume_precision)",
                       method, ni, nj, nk));
    block_.assign(static_cast<std::size_t>(bi_ * bj_ * bk_), 0);
  }
  [[nodiscard]] std::int64_t ni() const { return ni_; }
  [[nodiscard]] std::int64_t nj() const { return nj_; }
  [[nodiscard]] std::int64_t nk() const { return nk_; }

  // Allocates every block meeting the box of lattice indices [lo, hi] (clipped).
  void reserve(std::int64_t i0, std::int64_t j0, std::int64_t k0, std::int64_t i1, std::int64_t j1, std::int64_t k1) {
    i0 = std::max<std::int64_t>(i0, 0) / 8, j0 = std::max<std::int64_t>(j0, 0) / 8, k0 = std::max<std::int64_t>(k0, 0) / 8;
    i1 = std::min(i1, ni_ - 1) / 8, j1 = std::min(j1, nj_ - 1) / 8, k1 = std::min(k1, nk_ - 1) / 8;
    for (auto a = i0; a <= i1; ++a)
      for (auto b = j0; b <= j1; ++b)
        for (auto c = k0; c <= k1; ++c) {
          auto& id = block_[static_cast<std::size_t>((a * bj_ + b) * bk_ + c)];
          if (id == 0) {
            words_.resize(words_.size() + 8, 0);
            id = static_cast<std::uint32_t>(words_.size() / 8);  // 1-based
          }
        }
  }

  // Marks lattice points (i, j, k0..k1); safe from many threads once reserved.
  void mark_column(std::int64_t i, std::int64_t j, std::int64_t k0, std::int64_t k1) {
    const std::uint64_t bit = std::uint64_t{1} << ((i & 7) + 8 * (j & 7));
    const std::size_t row = static_cast<std::size_t>(((i >> 3) * bj_ + (j >> 3)) * bk_);
    for (auto k = k0; k <= k1; ++k) {
      const std::uint32_t id = block_[row + static_cast<std::size_t>(k >> 3)];
      std::atomic_ref<std::uint64_t> w(words_[(id - 1) * 8 + static_cast<std::size_t>(k & 7)]);
      // Most points lie in many of the overlapping tetrahedra: a plain load
      // finds them marked and spares the locked read-modify-write.
      if (!(w.load(std::memory_order_relaxed) & bit)) w.fetch_or(bit, std::memory_order_relaxed);
    }
  }

  [[nodiscard]] std::size_t count() const {
    std::size_t n = 0;
    for (const auto w : words_) n += static_cast<std::size_t>(std::popcount(w));
    return n;
  }

 private:
  std::int64_t ni_, nj_, nk_, bi_, bj_, bk_;
  std::vector<std::uint32_t> block_;  // 0 = none, else 1 + block index
  std::vector<std::uint64_t> words_;  // 8 per block: word k & 7, bit (i & 7) + 8 (j & 7)
};

// floor and ceil of |x| < 2^63 by truncation, exactly std::floor's and
// std::ceil's values: without SSE4.1 (-O2 for x86-64) those are libm calls,
// and they run per lattice column.
std::int64_t floor_int(double x) {
  auto t = static_cast<std::int64_t>(x);
  return t - (static_cast<double>(t) > x);
}
std::int64_t ceil_int(double x) {
  auto t = static_cast<std::int64_t>(x);
  return t + (static_cast<double>(t) < x);
}

// Two doubles side by side (GCC's vector extension: SSE2 on x86-64, NEON on
// arm64), two lattice columns at a time. Element-wise IEEE arithmetic, so
// each lane's value is the scalar expression's to the last bit.
using Lanes = double __attribute__((vector_size(16)));
using LaneInts = std::int64_t __attribute__((vector_size(16)));     // comparisons: -1 where true
using LaneInt32s = std::int32_t __attribute__((vector_size(8)));

// Marks the lattice points inside (or on) the tetrahedron p (lattice units):
// per lattice column (i, j) in its footprint, the z interval cut by its four
// face planes. A point q is inside when each of the four orientations with
// q put in place of one vertex has the sign of the tetrahedron's own
// orientation. Those four affine functions of q sum to that orientation
// for every q, so even for a sliver, whose face normals are ill-defined up
// to rounding, the region they bound stays as thin as the sliver. (Orienting
// each face on its own, by the side its fourth vertex lies on, flipped
// faces of slivers at random and turned them into wedges as large as their
// bounding boxes: a flat tilted leaf came out 0.04 mm thick.)
//
// Per column, face k bounds z from above (n_k.z > 0) or below (< 0) at
// (h_k - n_k.x i - n_k.y j) / n_k.z, or, vertical, excludes the column when
// that numerator is negative; the interval is the min and max of those
// bounds (exact, so in any order). Most columns of the bounding box are
// empty (on the lettuce scan 58 % lie outside the footprint, 81 % hold no
// lattice point): computed two at a time and without a branch until the
// column is known to hold points.
void rasterize(const Vec3 (&p)[4], SparseLattice& g) {
  const Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0], e3 = p[3] - p[0];
  const double orientation = e1.dot(e2.cross(e3));
  if (orientation == 0.0) return;  // flat: no volume
  const double sign = orientation > 0 ? 1.0 : -1.0;
  // Gradient of the orientation with q in slot k, and a point of face k.
  const Vec3 grad[4] = {-(p[2] - p[1]).cross(p[3] - p[1]), e2.cross(e3), e3.cross(e1), e1.cross(e2)};
  const Vec3* anchor[4] = {&p[1], &p[0], &p[0], &p[0]};
  struct Face {
    Vec3 n;    // inside: n . q <= h
    double h;
  };
  Face top[4], bottom[4], side[4];  // n.z > 0, < 0, = 0
  int tops = 0, bottoms = 0, sides = 0;
  for (int k = 0; k < 4; ++k) {
    const Vec3 n = -sign * grad[k];
    const Face f{n, n.dot(*anchor[k]) + kFaceSlack * n.norm()};
    if (n.z() > 0) {
      top[tops++] = f;
    } else if (n.z() < 0) {
      bottom[bottoms++] = f;
    } else {
      side[sides++] = f;
    }
  }
  const Vec3 lo = p[0].cwiseMin(p[1]).cwiseMin(p[2]).cwiseMin(p[3]);
  const Vec3 hi = p[0].cwiseMax(p[1]).cwiseMax(p[2]).cwiseMax(p[3]);
  const auto i0 = std::max<std::int64_t>(0, ceil_int(lo.x() - kFaceSlack));
  const auto i1 = std::min<std::int64_t>(g.ni() - 1, floor_int(hi.x() + kFaceSlack));
  const auto j0 = std::max<std::int64_t>(0, ceil_int(lo.y() - kFaceSlack));
  const auto j1 = std::min<std::int64_t>(g.nj() - 1, floor_int(hi.y() + kFaceSlack));
  const double zmin = std::max(0.0, static_cast<double>(ceil_int(lo.z() - kFaceSlack)));
  const double zmax = std::min(static_cast<double>(g.nk() - 1), static_cast<double>(floor_int(hi.z() + kFaceSlack)));
  if (i0 > i1 || j0 > j1 || zmin > zmax) return;  // no column would hold a point
  // Finite stand-ins for an interval bound of an empty column (the ends
  // are rounded to integers below): equal to the bound whenever zlo <= zhi.
  const Lanes below = {zmin - 1, zmin - 1}, above = {zmax + 1, zmax + 1};
  double a_top[4], a_bottom[4], a_side[4];
  for (auto i = i0; i <= i1; ++i) {
    const double x = static_cast<double>(i);
    for (int k = 0; k < tops; ++k) a_top[k] = top[k].h - top[k].n.x() * x;
    for (int k = 0; k < bottoms; ++k) a_bottom[k] = bottom[k].h - bottom[k].n.x() * x;
    for (int k = 0; k < sides; ++k) a_side[k] = side[k].h - side[k].n.x() * x;
    for (auto j = j0; j <= j1; j += 2) {
      const Lanes y = {static_cast<double>(j), static_cast<double>(j + 1)};
      Lanes zhi = {zmax, zmax}, zlo = {zmin, zmin};
      for (int k = 0; k < tops; ++k) {
        const Lanes q = (a_top[k] - top[k].n.y() * y) / top[k].n.z();
        zhi = q < zhi ? q : zhi;
      }
      for (int k = 0; k < bottoms; ++k) {
        const Lanes q = (a_bottom[k] - bottom[k].n.y() * y) / bottom[k].n.z();
        zlo = q > zlo ? q : zlo;
      }
      LaneInts ok = zlo <= zhi;
      for (int k = 0; k < sides; ++k) ok &= (a_side[k] - side[k].n.y() * y) >= 0.0;
      // ceil(zlo) and floor(zhi) by truncation, as ceil_int and floor_int
      // do, of values clamped to [zmin - 1, zmax + 1] (within int32: the
      // lattice has at most 2^29 points along an axis).
      const Lanes l = zlo < above ? zlo : above, u = zhi > below ? zhi : below;
      const Lanes tl = __builtin_convertvector(__builtin_convertvector(l, LaneInt32s), Lanes);
      const Lanes tu = __builtin_convertvector(__builtin_convertvector(u, LaneInt32s), Lanes);
      const Lanes k0 = tl < l ? tl + 1.0 : tl, k1 = tu > u ? tu - 1.0 : tu;
      ok &= k0 <= k1;
      if (ok[0]) g.mark_column(i, j, static_cast<std::int64_t>(k0[0]), static_cast<std::int64_t>(k1[0]));
      if (ok[1] && j + 1 <= j1)
        g.mark_column(i, j + 1, static_cast<std::int64_t>(k0[1]), static_cast<std::int64_t>(k1[1]));
    }
  }
}

}  // namespace

TetraUnion tetra_union_grid(std::span<const Vec3> vertices, double max_edge, double spacing, TetraSet which,
                            double max_tetrahedra, const std::string& method) {
  if (!(max_edge > 0) || !std::isfinite(max_edge))
    fail_usage(fmt::format("{}: tetra_edge_length must be > 0 m, got {}", method, max_edge));
  if (!(spacing > 0) || !std::isfinite(spacing))
    fail_usage(fmt::format("{}: volume_precision must be > 0 m, got {}", method, spacing));
  if (vertices.size() < 4) fail(fmt::format("{}: need at least 4 points, got {}", method, vertices.size()));
  for (const auto& p : vertices)
    if (!p.allFinite()) fail(fmt::format("{}: a point is not finite ({}, {}, {})", method, p.x(), p.y(), p.z()));
  const auto dt = delaunay_3(vertices);
  if (dt.dimension < 3)
    fail(fmt::format("{}: the {} points are {}: no tetrahedron has volume", method, vertices.size(),
                     dt.dimension == 2 ? "coplanar" : "collinear"));

  // Lattice over the vertices' extent, anchored at the origin.
  Vec3 lo = vertices[0], hi = vertices[0];
  for (const auto& p : vertices) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const auto i0 = static_cast<std::int64_t>(std::floor(lo.x() / spacing));
  const auto j0 = static_cast<std::int64_t>(std::floor(lo.y() / spacing));
  const auto k0 = static_cast<std::int64_t>(std::floor(lo.z() / spacing));
  SparseLattice grid(static_cast<std::int64_t>(std::ceil(hi.x() / spacing)) - i0 + 1,
                     static_cast<std::int64_t>(std::ceil(hi.y() / spacing)) - j0 + 1,
                     static_cast<std::int64_t>(std::ceil(hi.z() / spacing)) - k0 + 1, method);
  std::vector<Vec3> lattice(vertices.size());  // vertices in lattice units
  for (std::size_t i = 0; i < vertices.size(); ++i)
    lattice[i] = vertices[i] / spacing - Vec3(static_cast<double>(i0), static_cast<double>(j0), static_cast<double>(k0));
  auto reserve_box = [&](const Vec3& a, const Vec3& b) {
    grid.reserve(static_cast<std::int64_t>(std::floor(a.x())), static_cast<std::int64_t>(std::floor(a.y())),
                 static_cast<std::int64_t>(std::floor(a.z())), static_cast<std::int64_t>(std::ceil(b.x())),
                 static_cast<std::int64_t>(std::ceil(b.y())), static_cast<std::int64_t>(std::ceil(b.z())));
  };
  const double e2 = max_edge * max_edge;
  auto short_edges = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    const Vec3 &A = vertices[a], &B = vertices[b], &C = vertices[c], &D = vertices[d];
    return (A - B).squaredNorm() < e2 && (A - C).squaredNorm() < e2 && (A - D).squaredNorm() < e2 &&
           (B - C).squaredNorm() < e2 && (B - D).squaredNorm() < e2 && (C - D).squaredNorm() < e2;
  };

  TetraUnion out;
  if (which == TetraSet::Delaunay) {
    std::vector<std::array<std::uint32_t, 4>> tets;
    for (const auto& c : dt.cells)
      if (short_edges(c[0], c[1], c[2], c[3])) tets.push_back(c);
    for (const auto& c : tets) {
      const Vec3 a = lattice[c[0]].cwiseMin(lattice[c[1]]).cwiseMin(lattice[c[2]]).cwiseMin(lattice[c[3]]);
      const Vec3 b = lattice[c[0]].cwiseMax(lattice[c[1]]).cwiseMax(lattice[c[2]]).cwiseMax(lattice[c[3]]);
      reserve_box(a, b);
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tets.size(), 256), [&](const auto& r) {
      for (std::size_t t = r.begin(); t != r.end(); ++t) {
        const Vec3 p[4] = {lattice[tets[t][0]], lattice[tets[t][1]], lattice[tets[t][2]], lattice[tets[t][3]]};
        rasterize(p, grid);
      }
    });
    out.tetrahedra = tets.size();
  } else {
    // Every 4-clique of the graph of pairs closer than max_edge, each once
    // (a < b < c < d); any such tetrahedron lies within max_edge of a.
    const auto g = radius_graph(vertices, max_edge, method);
    const Vec3 reach = Vec3::Constant(max_edge / spacing);
    for (const auto& p : lattice) reserve_box(p - reach, p + reach);
    std::atomic<std::uint64_t> total{0};
    std::atomic<bool> over{false};
    const auto cap = static_cast<std::uint64_t>(std::min(max_tetrahedra, 1.8e19));
    tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, static_cast<std::uint32_t>(vertices.size()), 16), [&](const auto& r) {
      std::vector<std::uint32_t> ab, abc;
      for (std::uint32_t a = r.begin(); a != r.end() && !over.load(std::memory_order_relaxed); ++a) {
        const auto na0 = g.targets.begin() + static_cast<std::ptrdiff_t>(g.offsets[a]);
        const auto na1 = g.targets.begin() + static_cast<std::ptrdiff_t>(g.offsets[a + 1]);
        for (auto ib = std::upper_bound(na0, na1, a); ib != na1; ++ib) {
          const std::uint32_t b = *ib;
          ab.clear();
          std::set_intersection(ib + 1, na1, g.targets.begin() + static_cast<std::ptrdiff_t>(g.offsets[b]),
                                g.targets.begin() + static_cast<std::ptrdiff_t>(g.offsets[b + 1]), std::back_inserter(ab));
          for (std::size_t ic = 0; ic < ab.size(); ++ic) {
            const std::uint32_t c = ab[ic];
            abc.clear();
            std::set_intersection(ab.begin() + static_cast<std::ptrdiff_t>(ic + 1), ab.end(),
                                  g.targets.begin() + static_cast<std::ptrdiff_t>(g.offsets[c]),
                                  g.targets.begin() + static_cast<std::ptrdiff_t>(g.offsets[c + 1]),
                                  std::back_inserter(abc));
            // Counted before they are drawn, so that a refusal comes fast.
            if (total.fetch_add(abc.size(), std::memory_order_relaxed) + abc.size() > cap) {
              over.store(true);
              return;
            }
            for (const std::uint32_t d : abc) {
              const Vec3 p[4] = {lattice[a], lattice[b], lattice[c], lattice[d]};
              rasterize(p, grid);
            }
          }
        }
      }
    });
    if (over.load())
      fail(fmt::format("{}: more than max_tetrahedra {:.3g} tetrahedra of pairwise close points (the paper's "
                       "overlapping set); use tetrahedra=0 or fewer points",
                       method, max_tetrahedra));
    out.tetrahedra = static_cast<std::size_t>(total.load());
  }
  out.grid_points = grid.count();
  out.volume = static_cast<double>(out.grid_points) * spacing * spacing * spacing;
  return out;
}

const OptionTable<TetraGridOptions>& TetraGridOptions::table() {
  using O = TetraGridOptions;
  static const auto t = OptionTable<O>()
      .include(PlantMeshOptions::table())
      .option("tetra_edge_length", &O::tetra_edge_length, Range::closed(1e-5, 0.2), "m",
              "TetraEdgeLength: every tetrahedron edge is shorter",
              "lettuce-kinect 2.6.3, Table 2 (= TriEdgeLength, 'to ensure the consistency of shape representation')")
      .option("volume_precision", &O::volume_precision, Range::closed(1e-5, 0.05), "m",
              "VolumePrecision: spacing of the counting lattice", "lettuce-kinect 2.6.3, eq. 11, Figure 9b, Table 2")
      .option("tetrahedra", &O::tetrahedra, Range::closed(0, 1), "",
              "0: Delaunay tetrahedra with short edges; 1: every 4 pairwise close vertices (the paper's overlaps)",
              "lettuce-kinect 2.6.3, Figure 10a: 1 (overlapping tetrahedra); 0 is ours, a 10-50x faster subset")
      .option("max_tetrahedra", &O::max_tetrahedra, Range::closed(1, 1e10), "count",
              "tetrahedra=1 refuses to enumerate more than this", "ours: 2e8 is 4-7 min on 2 cores")
      .include(PlantPointOptions::table());
  return t;
}

TetraGridResult volume_tetra_grid(std::span<const Vec3> points, const TetraGridOptions& options) {
  TetraGridOptions::table().check(options);
  TetraGridResult r;
  r.mesh = plant_mesh(points, options, kId);
  r.grid = tetra_union_grid(r.mesh.mesh.vertices, options.tetra_edge_length, options.volume_precision,
                            static_cast<TetraSet>(options.tetrahedra), options.max_tetrahedra, kId);
  r.volume = r.grid.volume;
  return r;
}

Method volume_tetra_grid_method() {
  return make_method<TetraGridOptions>(
      {.id = kId,
       .level = Level::Plant,
       .traits = {Trait::VolumeTissue},
       .citation = {"lettuce-kinect", "2.6.3, eq. 11"},
       .summary = "lattice points inside short-edged tetrahedra on the leaf mesh's vertices x spacing³ (a shell, "
                  "not tissue)"},
      [](const Sample& s, const TetraGridOptions& o) {
        const auto pts = plant_points(s.cloud, o.blades_only, kId);
        const auto r = volume_tetra_grid(pts.points, o);
        Measurement out;
        out.values[Trait::VolumeTissue] = r.volume;
        pts.add_details(out.details);
        r.mesh.stats.add_details(out.details);
        out.details["tetrahedra"] = static_cast<double>(r.grid.tetrahedra);
        out.details["mesh_vertices"] = static_cast<double>(r.mesh.mesh.vertices.size());
        out.details["lattice_points"] = static_cast<double>(r.grid.grid_points);
        out.notes = {pts.note,
                     o.tetrahedra == 0 ? "tetrahedra: Delaunay, edges below tetra_edge_length"
                                       : "tetrahedra: every 4 pairwise close vertices (all-clique)",
                     "measures the shell the points span along the surface, not the tissue: see tetra_grid.hpp"};
        return out;
      });
}

}  // namespace tb
