#include "methods/common/slab_polyline.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "core/error.hpp"

namespace tb {

const OptionTable<SlabOptions>& SlabOptions::table() {
  using O = SlabOptions;
  static const auto t =
      OptionTable<O>()
          .option("slab_half_width", &O::slab_half_width, Range::closed(0.0, 1.0), "m",
                  "half-width of the slab of cut points around each plane; 0 = slab_spacings x median point spacing",
                  "ours: eggplant-lw 2.2 cuts a surface model, a cloud needs a slab")
          .option("slab_spacings", &O::slab_spacings, Range::closed(0.1, 20.0), "",
                  "automatic slab half-width in median nearest-neighbour spacings (when slab_half_width = 0)",
                  "ours: sensitivity sweep in tests/methods/common/slab_polyline_test.cpp")
          .option("bin_width", &O::bin_width, Range::closed(0.0, 1.0), "m",
                  "0 = sum the distances between neighbouring cut points (eggplant-lw 3); > 0 = mean cut point per "
                  "bin of this width along the chord first (de-noising)",
                  "eggplant-lw 3 (0); binning ours")
          .flag("project_to_plane", &O::project_to_plane,
                "move cut points onto the plane before summing (the intersection points lie in the plane)",
                "ours: without it the length grows with the slab");
  return t;
}

SlabCut slab_polyline(std::span<const Vec3> points, const Vec3& start, const Vec3& end, const Vec3& plane_normal,
                      const SlabPolylineOptions& options, const std::string& method, const std::string& what) {
  const Vec3 chord = end - start;
  const double chord_length = chord.norm();
  if (!(chord_length > 0.0))
    fail(fmt::format("{}: {}: the two key points coincide at ({:.6g}, {:.6g}, {:.6g})", method, what, start.x(),
                     start.y(), start.z()));
  const Vec3 d = chord / chord_length;
  // The plane must hold both ends: keep only the part of the normal across
  // the chord (rounding in the caller's cross products leaves a trace).
  Vec3 n = plane_normal - plane_normal.dot(d) * d;
  if (!(n.norm() > 1e-9 * plane_normal.norm()) || !(plane_normal.norm() > 0.0))
    fail(fmt::format("{}: {}: the cutting plane is undefined (its normal is zero or along the chord)", method, what));
  n.normalize();
  if (!(options.half_width > 0.0) || !std::isfinite(options.half_width))
    fail(fmt::format("{}: {}: slab half-width must be > 0, got {}", method, what, options.half_width));
  // Direction in which points move onto the plane, scaled so that a step of
  // `off` along it changes the distance to the plane by `off`.
  Vec3 slide = n;
  if (options.leaf_normal.squaredNorm() > 0.0) {
    const Vec3 m = options.leaf_normal.normalized();
    const Vec3 in_leaf = n - n.dot(m) * m;
    const double sin_phi = in_leaf.norm();  // sine of the angle between the plane and the leaf plane
    if (!(sin_phi > 1e-6))
      fail(fmt::format("{}: {}: the cutting plane is parallel to the leaf plane", method, what));
    slide = in_leaf / (sin_phi * sin_phi);
  }

  struct Cut {
    double t;  // position along the chord from start, m
    Vec3 p;
  };
  std::vector<Cut> cut;
  for (const auto& p : points) {
    const Vec3 r = p - start;
    const double off = r.dot(n);
    if (std::abs(off) > options.half_width) continue;
    const double t = r.dot(d);
    if (!(t > 0.0 && t < chord_length)) continue;
    cut.push_back({t, options.project_to_plane ? Vec3(p - off * slide) : p});
  }
  if (cut.empty())
    fail(fmt::format("{}: {}: no leaf point within {:.3g} mm of the cutting plane between the key points "
                     "({:.4g} m apart)",
                     method, what, options.half_width * 1e3, chord_length));
  // Ties in t are broken by position so that the order, and the length,
  // never depend on the sort's choices.
  std::sort(cut.begin(), cut.end(), [](const Cut& a, const Cut& b) {
    if (a.t != b.t) return a.t < b.t;
    return std::lexicographical_compare(a.p.data(), a.p.data() + 3, b.p.data(), b.p.data() + 3);
  });

  SlabCut out;
  out.slab_points = cut.size();
  // Continuation (ours): a point joins the cut only if it continues it from
  // the last point kept, its step across the chord at most 4 h (the slab's
  // own scatter, twice over) plus twice its step along the chord (slopes up
  // to 63 degrees followed point by point; steeper stretches are chorded).
  // Other branches of the intersection that fold back into the chord's
  // range, another part of a curled leaf crossing the plane, are left out
  // instead of being threaded into the polyline point by point.
  {
    std::vector<Cut> kept;
    kept.reserve(cut.size());
    Vec3 last = start;
    double last_t = 0.0;
    for (const auto& c : cut) {
      const Vec3 step = c.p - last;
      const double along = c.t - last_t;
      const double across = (step - step.dot(d) * d).norm();
      if (across <= 4.0 * options.half_width + 2.0 * along) {
        kept.push_back(c);
        last = c.p;
        last_t = c.t;
      }
    }
    out.branch_points = cut.size() - kept.size();
    cut.swap(kept);
  }
  out.polyline.reserve(cut.size() + 2);
  out.polyline.push_back(start);
  if (options.bin_width > 0.0) {
    // Bins [k w, (k + 1) w) along the chord; consecutive in the sorted order.
    std::size_t i = 0;
    while (i < cut.size()) {
      const double bin = std::floor(cut[i].t / options.bin_width);
      Vec3 sum = Vec3::Zero();
      std::size_t count = 0;
      for (; i < cut.size() && std::floor(cut[i].t / options.bin_width) == bin; ++i, ++count) sum += cut[i].p;
      out.polyline.push_back(sum / static_cast<double>(count));
    }
  } else {
    for (const auto& c : cut) out.polyline.push_back(c.p);
  }
  out.polyline.push_back(end);
  for (std::size_t i = 1; i < out.polyline.size(); ++i) out.length += (out.polyline[i] - out.polyline[i - 1]).norm();
  return out;
}

std::size_t slab_count(std::span<const Vec3> points, const Vec3& start, const Vec3& end, const Vec3& plane_normal,
                       double half_width) {
  const Vec3 chord = end - start;
  const double length = chord.norm();
  const Vec3 d = chord / length;
  const Vec3 n = (plane_normal - plane_normal.dot(d) * d).normalized();
  std::size_t count = 0;
  for (const auto& p : points) {
    const Vec3 r = p - start;
    const double t = r.dot(d);
    count += std::abs(r.dot(n)) <= half_width && t > 0.0 && t < length;
  }
  return count;
}

double median_neighbour_spacing(std::span<const Vec3> points, const PcaFrame& frame, const std::string& method) {
  const std::size_t n = points.size();
  if (n < 2) fail(fmt::format("{}: need at least 2 points for a point spacing, got {}", method, n));
  const Vec3 u = frame.axis(0), v = frame.axis(1);
  double lo_u = std::numeric_limits<double>::infinity(), hi_u = -lo_u, lo_v = lo_u, hi_v = -lo_u;
  for (const auto& p : points) {
    const Vec3 r = p - frame.centroid;
    lo_u = std::min(lo_u, r.dot(u)), hi_u = std::max(hi_u, r.dot(u));
    lo_v = std::min(lo_v, r.dot(v)), hi_v = std::max(hi_v, r.dot(v));
  }
  const double ext_u = hi_u - lo_u, ext_v = hi_v - lo_v;
  // Cells of about two mean spacings hold a few points each, and a query's
  // nearest neighbour lies within 2 cells of it but for noise outliers; the
  // floor keeps the cell count within n + O(1) for slivers (ext_v << ext_u).
  double cell = 2.0 * std::sqrt(ext_u * ext_v / static_cast<double>(n));
  cell = std::max({cell, ext_u / static_cast<double>(n), ext_v / static_cast<double>(n)});
  if (!(cell > 0.0)) fail(fmt::format("{}: all {} points coincide", method, n));
  const auto nu = static_cast<long>(ext_u / cell) + 1, nv = static_cast<long>(ext_v / cell) + 1;
  const auto cell_of = [&](const Vec3& p) {
    const Vec3 r = p - frame.centroid;
    const long iu = std::min(nu - 1, static_cast<long>((r.dot(u) - lo_u) / cell));
    const long iv = std::min(nv - 1, static_cast<long>((r.dot(v) - lo_v) / cell));
    return std::pair{iu, iv};
  };

  // Only the cells around the queries are filled, in sequential passes over
  // the points: a full grid of a million points in random order costs one
  // random write per point, this a fraction of that. A round
  // searches R rings of cells and settles a query whose nearest distinct
  // neighbour is within R cells (nothing beyond ring R is nearer); rounds
  // R = 1 (two mean spacings: all but ~1e-5 of queries on a noise-free
  // uniform sample), 4 and 16 for the rest. A query with no neighbour within
  // 16 cells (an outlier, 32 mean spacings away) keeps the nearest found, or
  // is left out when none: it says nothing of the leaf's spacing, and the
  // cap bounds the work.
  const std::size_t queries = std::min<std::size_t>(n, 2048);
  std::vector<std::size_t> query_point(queries);
  std::vector<std::pair<long, long>> query_cell(queries);
  for (std::size_t q = 0; q < queries; ++q) {
    query_point[q] = q * n / queries;
    query_cell[q] = cell_of(points[query_point[q]]);
  }
  std::vector<double> best(queries, std::numeric_limits<double>::infinity());
  std::vector<char> settled(queries, 0);
  // bucket[c]: 0 for a cell not searched this round, else 1 + its index
  // among the searched cells; their points are counting-sorted into `order`
  // by that index (two sequential passes, no comparison sort).
  std::vector<std::uint32_t> bucket(static_cast<std::size_t>(nu * nv));
  std::vector<std::size_t> start, order;
  for (const long rings : {1L, 4L, 16L}) {
    std::fill(bucket.begin(), bucket.end(), 0);
    bool any = false;
    for (std::size_t q = 0; q < queries; ++q) {
      if (settled[q]) continue;
      any = true;
      const auto [iu, iv] = query_cell[q];
      for (long a = std::max(0L, iu - rings); a <= std::min(nu - 1, iu + rings); ++a)
        for (long b = std::max(0L, iv - rings); b <= std::min(nv - 1, iv + rings); ++b)
          bucket[static_cast<std::size_t>(a * nv + b)] = 1;
    }
    if (!any) break;
    std::uint32_t searched = 0;
    for (auto& b : bucket)
      if (b) b = ++searched;
    start.assign(searched + 2, 0);
    for (const auto& p : points) {
      const auto [iu, iv] = cell_of(p);
      if (const auto b = bucket[static_cast<std::size_t>(iu * nv + iv)]) ++start[b + 1];
    }
    for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
    order.resize(start.back());
    {
      std::vector<std::size_t> next(start.begin(), start.end() - 1);
      for (std::size_t i = 0; i < n; ++i) {
        const auto [iu, iv] = cell_of(points[i]);
        if (const auto b = bucket[static_cast<std::size_t>(iu * nv + iv)]) order[next[b]++] = i;
      }
    }
    for (std::size_t q = 0; q < queries; ++q) {
      if (settled[q]) continue;
      const Vec3& p = points[query_point[q]];
      const auto [iu, iv] = query_cell[q];
      for (long a = std::max(0L, iu - rings); a <= std::min(nu - 1, iu + rings); ++a)
        for (long b = std::max(0L, iv - rings); b <= std::min(nv - 1, iv + rings); ++b) {
          const auto k = bucket[static_cast<std::size_t>(a * nv + b)];
          for (std::size_t j = start[k]; j < start[k + 1]; ++j) {
            const double dist = (points[order[j]] - p).norm();
            if (dist > 0.0 && dist < best[q]) best[q] = dist;
          }
        }
      if (best[q] <= static_cast<double>(rings) * cell) settled[q] = 1;
    }
  }
  std::vector<double> nearest;
  nearest.reserve(queries);
  for (double d : best)
    if (std::isfinite(d)) nearest.push_back(d);
  if (nearest.empty())
    fail(fmt::format("{}: no point has a distinct neighbour within 32 mean spacings ({} points)", method, n));
  auto mid = nearest.begin() + static_cast<std::ptrdiff_t>(nearest.size() / 2);
  std::nth_element(nearest.begin(), mid, nearest.end());
  return *mid;
}

double slab_half_width(std::span<const Vec3> points, const PcaFrame& frame, double fixed, double spacings,
                       const std::string& method) {
  if (fixed > 0.0) return fixed;
  return spacings * median_neighbour_spacing(points, frame, method);
}

}  // namespace tb
