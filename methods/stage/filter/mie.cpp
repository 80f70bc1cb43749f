#include "methods/stage/filter/mie.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <span>

#include "core/error.hpp"
#include "core/sample.hpp"
#include "methods/stage/common/cloud_checks.hpp"
#include "methods/stage/common/morton_point_index.hpp"

namespace tb {
namespace {

constexpr const char* kId = "filter.mie";

// The one constraint between the options (each one's range is in the table).
void check_separations(const MieOptions& o) {
  if (!(o.max_separation > o.min_separation))
    fail(fmt::format("max_separation must lie in (min_separation = {}, 1] m, got {}", o.min_separation,
                     o.max_separation));
}

// The displacement of point p along its local normal, or zero.
Vec3 collapse_step(const Vec3& p, std::span<const Vec3> pts, const std::vector<Neighbour>& nb,
                   const MieOptions& o, std::vector<double>& t) {
  const std::size_t count = nb.size();
  if (count < static_cast<std::size_t>(o.min_neighbours)) return Vec3::Zero();
  Vec3 s1 = Vec3::Zero();
  Eigen::Matrix3d s2 = Eigen::Matrix3d::Zero();
  for (const auto& [pos, d2] : nb) {
    const Vec3 d = pts[pos] - p;
    s1 += d;
    s2.noalias() += d * d.transpose();
  }
  const double inv = 1.0 / static_cast<double>(count);
  const Vec3 mean_d = s1 * inv;
  const Eigen::Matrix3d cov = s2 * inv - mean_d * mean_d.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  if (eig.info() != Eigen::Success) return Vec3::Zero();
  const Vec3 n = eig.eigenvectors().col(0).normalized();
  if (!n.allFinite()) return Vec3::Zero();
  t.resize(count);
  double lo = 0.0, hi = 0.0;
  for (std::size_t j = 0; j < count; ++j) {
    t[j] = (pts[nb[j].first] - p - mean_d).dot(n);
    lo = j == 0 ? t[j] : std::min(lo, t[j]), hi = j == 0 ? t[j] : std::max(hi, t[j]);
  }
  const double own = (-mean_d).dot(n);  // p's offset
  if (!(hi - lo >= o.min_separation) || hi <= lo) return Vec3::Zero();
  // The two-means split over a histogram of the offsets (kBins bins between
  // the extremes): the sums per bin are exact, only the split positions are
  // bin edges, 1/256 of the spread apart (well under min_separation's 1 mm
  // for any spread inside a 10 mm ball). O(k + kBins) instead of a sort.
  constexpr int kBins = 256;
  std::array<double, kBins> bin_n{}, bin_s{}, bin_s2{};
  const double scale = kBins / (hi - lo);
  for (double x : t) {
    const int b = std::min(kBins - 1, static_cast<int>((x - lo) * scale));
    bin_n[b] += 1.0, bin_s[b] += x, bin_s2[b] += x * x;
  }
  const double total_n = static_cast<double>(count);
  const double min_layer = std::max(2.0, std::ceil(o.min_layer_fraction * total_n));
  double total = 0.0, total2 = 0.0;
  for (int b = 0; b < kBins; ++b) total += bin_s[b], total2 += bin_s2[b];
  double nl = 0.0, sl = 0.0, sl2 = 0.0, best = -1.0, best_nl = 0.0, best_sl = 0.0, best_sl2 = 0.0;
  int best_edge = -1;  // the split lies after bin best_edge
  for (int b = 0; b + 1 < kBins; ++b) {
    nl += bin_n[b], sl += bin_s[b], sl2 += bin_s2[b];
    const double nu = total_n - nl;
    if (nl < min_layer || nu < min_layer) continue;
    const double gap = (total - sl) / nu - sl / nl;
    const double between = nl * nu * gap * gap;
    if (between > best) best = between, best_edge = b, best_nl = nl, best_sl = sl, best_sl2 = sl2;
  }
  if (best_edge < 0) return Vec3::Zero();
  const double best_nu = total_n - best_nl;
  const double mu1 = best_sl / best_nl, mu2 = (total - best_sl) / best_nu;
  const double var1 = std::max(0.0, best_sl2 / best_nl - mu1 * mu1);
  const double var2 = std::max(0.0, (total2 - best_sl2) / best_nu - mu2 * mu2);
  const double separation = mu2 - mu1;
  if (!(separation >= o.min_separation && separation <= o.max_separation)) return Vec3::Zero();
  const double spread = std::sqrt(var1 + var2);
  if (spread > 0.0 && std::sqrt(2.0) * separation / spread < o.bimodality) return Vec3::Zero();
  const int own_bin = std::clamp(static_cast<int>((own - lo) * scale), 0, kBins - 1);
  const double mid = 0.5 * (mu1 + mu2);
  const double shift = own_bin <= best_edge ? mid - mu1 : mid - mu2;
  return shift * n;
}

}  // namespace

const OptionTable<MieOptions>& MieOptions::table() {
  using O = MieOptions;
  static const auto t =
      OptionTable<O>()
          .option("iterations", &O::iterations, Range::closed(1, 100), "count", "IterationTimes: most iterations",
                  "lettuce-kinect 2.4.1")
          .option("radius", &O::radius, Range::open_closed(0, 1), "m", "neighbourhood radius",
                  "ours: lettuce-kinect's MlsRadius; sees both layers up to max_separation")
          .option("min_separation", &O::min_separation, Range::closed(0, 1), "m", "layers closer than this are one",
                  "ours: twice a Kinect v2 depth noise sd")
          .option("max_separation", &O::max_separation, Range::closed(0, 1), "m",
                  "layers farther apart are two leaves, left alone; above min_separation", "ours")
          .option("bimodality", &O::bimodality, Range::closed(0, 100), "",
                  "Ashman's D two layers need (one Gaussian layer 2.65, slab 3.46, stem 4.13)", "ours")
          .option("min_layer_fraction", &O::min_layer_fraction, Range::open_closed(0, 0.5), "",
                  "fewest of the neighbours in each layer", "ours")
          .option("min_neighbours", &O::min_neighbours, Range::closed(4, 1e6), "count",
                  "fewer neighbours: not tested", "ours");
  return t;
}

MieResult mie_collapse(std::span<const Vec3> points, const MieOptions& o) {
  MieOptions::table().check(o);
  check_separations(o);
  check_points(points, kId);
  const std::size_t n = points.size();
  MieResult r;
  r.points.assign(points.begin(), points.end());
  std::vector<char> ever(n, 0);
  const double r2 = o.radius * o.radius;
  // Which points to test in an iteration (input order): all at first; after
  // that only those a move can have changed: a point that moved, or one
  // with a point that moved within `radius` of it, before or after the
  // move. Any other point sees the same neighbours at the same positions
  // as in the iteration before, when it did not move, so its step is zero
  // again; testing it is most of an iteration's cost once the first
  // iteration has collapsed the double layers (on a day-70 lettuce: 43000
  // points moved, then 615, 41, 38, 30, 36 of 181000). The radius is
  // widened by 1e-9 of itself: a point near the boundary is tested rather
  // than skipped.
  std::vector<char> test(n, 1);
  std::vector<Vec3> before;
  const double reach2 = r2 * (1.0 + 2e-9);
  auto index = std::make_unique<const MortonPointIndex>(r.points, 16);
  for (int it = 0; it < o.iterations; ++it) {
    std::vector<Vec3> step(n, Vec3::Zero());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& range) {
      std::vector<Neighbour> nb;
      std::vector<double> t;
      for (std::size_t p = range.begin(); p != range.end(); ++p) {
        if (!test[index->order()[p]]) continue;
        const Vec3& q = index->sorted()[p];
        index->within(q, r2, nb);
        step[index->order()[p]] = collapse_step(q, index->sorted(), nb, o, t);
      }
    });
    std::vector<std::uint32_t> moved_now;
    before.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (step[i] != Vec3::Zero()) {
        before.push_back(r.points[i]);
        r.points[i] += step[i];
        ever[i] = 1;
        moved_now.push_back(static_cast<std::uint32_t>(i));
      }
    const std::size_t moved = moved_now.size();
    if (moved == 0) break;
    r.moved_per_iteration.push_back(moved);
    r.iterations_run = it + 1;
    if (it + 1 == o.iterations) break;
    // The points to test next: around each moved point's old and new
    // position, in the new positions' index.
    std::fill(test.begin(), test.end(), 0);
    index = std::make_unique<const MortonPointIndex>(r.points, 16);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, moved, 64), [&](const tbb::blocked_range<std::size_t>& range) {
      std::vector<Neighbour> nb;
      for (std::size_t m = range.begin(); m != range.end(); ++m) {
        const auto mark = [&](std::size_t i) { std::atomic_ref<char>(test[i]).store(1, std::memory_order_relaxed); };
        mark(moved_now[m]);
        for (const Vec3& centre : {before[m], r.points[moved_now[m]]}) {
          index->within(centre, reach2, nb);
          for (const auto& [pos, d2] : nb) mark(index->order()[pos]);
        }
      }
    });
  }
  for (std::size_t i = 0; i < n; ++i) {
    r.moved_points += ever[i];
    r.max_shift = std::max(r.max_shift, (r.points[i] - points[i]).norm());
  }
  return r;
}

Stage filter_mie_stage() {
  return make_stage<MieOptions>(
      {.id = kId,
       .citation = {"lettuce-kinect", "2.4.1 (multi-view interference elimination, IterationTimes 6; algorithm ours)"},
       .summary = "STAND-IN for lettuce-kinect's MIE (algorithm ours): iterative collapse of double layers onto their "
                  "mid-surface"},
      [](Sample& sample, const MieOptions& o, StageReport& report) {
        check_cloud(sample.cloud, kId);
        MieResult r = mie_collapse(sample.cloud.points, o);
        sample.cloud.points = std::move(r.points);
        report.values["moved_points"] = static_cast<double>(r.moved_points);
        report.values["iterations_run"] = static_cast<double>(r.iterations_run);
        report.values["max_shift"] = r.max_shift;
        report.notes.push_back(fmt::format("{} (stand-in, ours): {} of {} points moved in {} iterations (at most {}), "
                                           "max shift {:.3g} m",
                                           kId, r.moved_points, sample.cloud.size(), r.iterations_run, o.iterations,
                                           r.max_shift));
      });
}

}  // namespace tb
