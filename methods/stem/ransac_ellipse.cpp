#include "methods/stem/ransac_ellipse.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <numeric>

#include "core/error.hpp"
#include "core/random.hpp"
#include "methods/common/vertical.hpp"
#include "methods/stage.hpp"

namespace tb {
namespace {

constexpr const char* kId = "stem.ransac_ellipse";

// Least squares of [x², xy, y², x, y] theta = -1 over `pts[idx]`.
bool fit_conic(std::span<const Eigen::Vector2d> pts, std::span<const std::size_t> idx, double conic[5]) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(idx.size()), 5);
  for (std::size_t r = 0; r < idx.size(); ++r) {
    const auto& p = pts[idx[r]];
    m.row(static_cast<Eigen::Index>(r)) << p.x() * p.x(), p.x() * p.y(), p.y() * p.y(), p.x(), p.y();
  }
  const Eigen::VectorXd rhs = -Eigen::VectorXd::Ones(static_cast<Eigen::Index>(idx.size()));
  const Eigen::VectorXd t = m.colPivHouseholderQr().solve(rhs);
  if (!t.allFinite()) return false;
  for (int k = 0; k < 5; ++k) conic[k] = t[k];
  return true;
}

// Distance from p to the ellipse along the ray from its centre (ours, see
// header), with the ellipse's frame computed once.
struct RadialDistance {
  explicit RadialDistance(const Ellipse2& e)
      : centre(e.centre), c(std::cos(e.angle)), s(std::sin(e.angle)), ia2(4.0 / (e.major * e.major)),
        ib2(4.0 / (e.minor * e.minor)), b(0.5 * e.minor) {}
  double operator()(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - centre;
    const double u = c * d.x() + s * d.y(), v = -s * d.x() + c * d.y();
    const double k = std::sqrt(u * u * ia2 + v * v * ib2);
    if (k == 0.0) return b;  // the centre: at least the short semi-axis away
    return d.norm() * std::abs(1.0 - 1.0 / k);
  }
  Eigen::Vector2d centre;
  double c, s, ia2, ib2, b;
};

std::size_t count_inliers(std::span<const Eigen::Vector2d> pts, const Ellipse2& e, double limit) {
  const RadialDistance dist(e);
  std::size_t n = 0;
  for (const auto& p : pts) n += dist(p) <= limit;
  return n;
}

}  // namespace

bool conic_ellipse(const double q[5], Ellipse2& e) {
  const double A = q[0], B = q[1], C = q[2], D = q[3], E = q[4];
  const double det = 4.0 * A * C - B * B;
  if (!(det > 0.0) || !std::isfinite(det)) return false;
  const double X = (B * E - 2.0 * C * D) / det, Y = (B * D - 2.0 * A * E) / det;  // eq. 1
  const double num = 2.0 * (A * X * X + C * Y * Y + B * X * Y - 1.0);              // eq. 2
  const double root = std::sqrt((A - C) * (A - C) + B * B);
  const double s_plus = num / (A + C + root), s_minus = num / (A + C - root);  // squared semi-axes
  if (!(s_plus > 0.0) || !(s_minus > 0.0) || !std::isfinite(s_plus) || !std::isfinite(s_minus)) return false;
  const double l2 = std::max(s_plus, s_minus), sh2 = std::min(s_plus, s_minus);
  e.centre = Eigen::Vector2d(X, Y);
  e.major = 2.0 * std::sqrt(l2);
  e.minor = 2.0 * std::sqrt(sh2);
  // The long axis: the eigenvector of [[A, B/2], [B/2, C]] whose eigenvalue
  // lambda gives the larger squared semi-axis (A X² + B X Y + C Y² - 1) / lambda.
  Eigen::Matrix2d m;
  m << A, 0.5 * B, 0.5 * B, C;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(m);
  const double k = 0.5 * num;
  const int major = (k / es.eigenvalues()[0] >= k / es.eigenvalues()[1]) ? 0 : 1;
  const Eigen::Vector2d v = es.eigenvectors().col(major);
  e.angle = std::remainder(std::atan2(v.y(), v.x()), std::numbers::pi);
  return true;
}

const OptionTable<StalkEllipseOptions>& StalkEllipseOptions::table() {
  using O = StalkEllipseOptions;
  static const auto t =
      OptionTable<O>()
          .option("section_height", &O::section_height, Range::closed(0.0, 10.0), "m",
                  "height of the stalk section above the stem's lowest point",
                  "ours: where the synthetic truth measures the stem axes (PlantSpec::stem_axes_height)")
          .option("section_half_thickness", &O::section_half_thickness, Range::closed(1e-5, 1.0), "m",
                  "half the thickness of the stalk section", "ours")
          .option("inlier_distance", &O::inlier_distance, Range::open_closed(0.0, 1.0), "m",
                  "a point this close to the ellipse is a standard point",
                  "ours: corn-kinect's 'set threshold' is not printed; about the Kinect's noise at 1 m")
          .option("max_fits", &O::max_fits, Range::closed(1, 1e7), "count",
                  "most six-point groups (the paper: all n / 6)", "ours: caps the O(n²) pass")
          .option("section_radius", &O::section_radius, Range::closed(0.0, 10.0), "m",
                  "section points this close to the z axis (the stalk's line); 0 = all", "ours");
  return t;
}

const OptionTable<RansacEllipseOptions>& RansacEllipseOptions::table() {
  using O = RansacEllipseOptions;
  static const auto t = OptionTable<O>()
                            .include(StalkEllipseOptions::table())
                            .flag("refine", &O::refine, "refit the conic to the standard points of the best group",
                                  "ours (the paper keeps the six-point fit)");
  return t;
}

RansacEllipseResult ransac_ellipse_2d(std::span<const Eigen::Vector2d> section, const RansacEllipseOptions& o,
                                      std::uint64_t seed) {
  RansacEllipseOptions::table().check(o);
  const std::size_t n = section.size();
  if (n < 6) fail(fmt::format("{}: the stalk section holds {} points, an ellipse fit needs 6", kId, n));
  // Centre and scale for conditioning.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : section) mean += p;
  mean /= static_cast<double>(n);
  double spread = 0.0;
  for (const auto& p : section) spread += (p - mean).squaredNorm();
  spread = std::sqrt(spread / static_cast<double>(n));
  if (!(spread > 0.0) || !std::isfinite(spread))
    fail(fmt::format("{}: the {} section points coincide or are not finite", kId, n));
  std::vector<Eigen::Vector2d> pts(n);
  for (std::size_t i = 0; i < n; ++i) pts[i] = (section[i] - mean) / spread;
  const double limit = o.inlier_distance / spread;

  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  Rng rng(seed);
  for (std::size_t i = n - 1; i > 0; --i) std::swap(order[i], order[rng.below(i + 1)]);

  RansacEllipseResult r;
  r.section_points = n;
  Ellipse2 best;
  double best_conic[5] = {0, 0, 0, 0, 0};
  bool found = false;
  const std::size_t groups = std::min<std::size_t>(n / 6, static_cast<std::size_t>(o.max_fits));
  for (std::size_t g = 0; g < groups; ++g) {
    ++r.fits;
    double q[5];
    if (!fit_conic(pts, std::span<const std::size_t>(order.data() + 6 * g, 6), q)) continue;
    Ellipse2 e;
    if (!conic_ellipse(q, e)) continue;
    const std::size_t in = count_inliers(pts, e, limit);
    if (!found || in > r.inliers) {
      found = true;
      r.inliers = in;
      best = e;
      std::copy(q, q + 5, best_conic);
    }
  }
  if (!found) fail(fmt::format("{}: none of the {} six-point fits of {} section points is an ellipse", kId, r.fits, n));
  if (o.refine && r.inliers >= 6) {
    std::vector<std::size_t> in;
    const RadialDistance dist(best);
    for (std::size_t i = 0; i < n; ++i)
      if (dist(pts[i]) <= limit) in.push_back(i);
    double q[5];
    Ellipse2 e;
    if (fit_conic(pts, in, q) && conic_ellipse(q, e)) {
      best = e;
      std::copy(q, q + 5, best_conic);
      r.inliers = count_inliers(pts, e, limit);
    }
  }
  std::copy(best_conic, best_conic + 5, r.conic);
  r.ellipse = best;
  r.ellipse.centre = mean + spread * best.centre;
  r.ellipse.major = spread * best.major;
  r.ellipse.minor = spread * best.minor;
  return r;
}

StalkSection stalk_section(std::span<const Vec3> points, const StalkEllipseOptions& o, const char* who) {
  StalkSection s;
  s.z = lowest_z(points) + o.section_height;
  for (const auto& p : points)
    if (std::abs(p.z() - s.z) <= o.section_half_thickness &&
        (o.section_radius <= 0.0 || std::hypot(p.x(), p.y()) <= o.section_radius))
      s.xy.emplace_back(p.x(), p.y());
  if (s.xy.size() < 6)
    fail(fmt::format("{}: {} points within {} m of z = {:.4f} m ({} m above the lowest point){}, an ellipse fit needs 6",
                     who, s.xy.size(), o.section_half_thickness, s.z, o.section_height,
                     o.section_radius > 0.0 ? fmt::format(" and {} m of the z axis", o.section_radius) : ""));
  return s;
}

RansacEllipseResult stem_ransac_ellipse(std::span<const Vec3> stem, const RansacEllipseOptions& o, std::uint64_t seed) {
  RansacEllipseOptions::table().check(o);
  if (stem.empty()) fail("no stem points");
  const StalkSection section = stalk_section(stem, o, kId);
  RansacEllipseResult r = ransac_ellipse_2d(section.xy, o, seed);
  r.section_z = section.z;
  return r;
}

Method stem_ransac_ellipse_method() {
  return make_method<RansacEllipseOptions>(
      {.id = kId,
       .level = Level::Plant,
       .traits = {Trait::StemMajorAxis, Trait::StemMinorAxis},
       .citation = {"corn-kinect", "Ellipse fitting of corn stalk; eq. 1-2"},
       .summary = "least-squares conics on disjoint six-point groups of the stalk section; the one with most points "
                  "within a distance gives the axes (eq. 2)"},
      [](const Sample& sample, const RansacEllipseOptions& o, std::uint64_t seed) {
        require_z_up(sample.frame, "the stalk along z (z up)");
        const auto it = sample.parts.find(kPartStem);
        const bool has_stem = it != sample.parts.end() && !it->second.empty();
        const PointCloud& cloud = has_stem ? it->second : sample.cloud;
        const RansacEllipseResult r = stem_ransac_ellipse(cloud.points, o, seed);
        Measurement out;
        out.values[Trait::StemMajorAxis] = r.ellipse.major;
        out.values[Trait::StemMinorAxis] = r.ellipse.minor;
        out.details["section_z_m"] = r.section_z;
        out.details["section_points"] = static_cast<double>(r.section_points);
        out.details["inliers"] = static_cast<double>(r.inliers);
        out.details["fits"] = static_cast<double>(r.fits);
        out.notes.push_back(has_stem ? "section of the stem part" : "section of the whole cloud");
        return out;
      });
}

}  // namespace tb
