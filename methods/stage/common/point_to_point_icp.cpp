#include "methods/stage/common/point_to_point_icp.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Dense>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "methods/common/point_index.hpp"

namespace tb {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// nanoflann result set: the nearest point not in the excluded group. With
// full() always true the search prunes by the best distance found so far,
// which a point of the excluded group never lowers.
struct NearestNotInGroup {
  const std::vector<int>* groups;
  int exclude;
  double best;
  long index = -1;
  [[nodiscard]] std::size_t size() const { return index < 0 ? 0 : 1; }
  [[nodiscard]] bool full() const { return true; }
  [[nodiscard]] double worstDist() const { return best; }
  bool addPoint(double d, std::uint32_t i) {
    if (d < best && (exclude < 0 || groups->empty() || (*groups)[i] != exclude)) {
      best = d;
      index = static_cast<long>(i);
    }
    return true;
  }
};

}  // namespace

const OptionTable<IcpOptions>& IcpOptions::table() {
  using O = IcpOptions;
  static const auto t =
      OptionTable<O>()
          .option("max_iterations", &O::max_iterations, Range::closed(1, 100000), "count",
                  "m: most ICP iterations per view (reg.turntable_axis: per pair of consecutive views)",
                  "corn-tof 2.1.4, 3.1")
          .option("rotation_epsilon_deg", &O::rotation_epsilon_deg, Range::open_closed(0, 180), "deg",
                  "r: converged when an iteration rotates less (and moves less than t)",
                  "corn-tof 2.1.4, 3.1 (0.256 deg); reg.turntable_axis's 0.01 deg: ours")
          .option("translation_epsilon", &O::translation_epsilon, Range::open_closed(0, 10), "m",
                  "t: converged when an iteration moves less (and rotates less than r)",
                  "corn-tof 2.1.4, 3.1 (0.3 mm); reg.turntable_axis's 0.05 mm: ours")
          .option("max_correspondence", &O::max_correspondence, Range::open_closed(0, 10), "m",
                  "pairs farther apart are not matched",
                  "ours: above a 1 deg pose error's 13-17 mm at 0.75-1 m, below the gaps between surfaces; "
                  "reg.turntable_axis's 3 cm: a guessed axis is off by centimetres");
  return t;
}

double rotation_angle_deg(const Eigen::Matrix3d& r) {
  // acos of (trace - 1) / 2 loses precision near 0; the angle-axis form
  // from the quaternion is accurate there.
  return Eigen::AngleAxisd(Eigen::Quaterniond(r).normalized()).angle() / kDeg;
}

struct IcpTarget::Impl {
  std::vector<Vec3> points;
  std::vector<int> groups;
  PointIndex index;  // over points
  Impl(std::vector<Vec3> p, std::vector<int> g) : points(std::move(p)), groups(std::move(g)), index(points, 16) {}
};

IcpTarget::IcpTarget(std::vector<Vec3> points, std::vector<int> groups) {
  if (!groups.empty() && groups.size() != points.size())
    fail(fmt::format("icp target: {} group ids for {} points", groups.size(), points.size()));
  if (points.size() >= std::numeric_limits<std::uint32_t>::max())
    fail(fmt::format("icp target: {} points is beyond the index type", points.size()));
  impl_ = std::make_unique<Impl>(std::move(points), std::move(groups));
}

IcpTarget::~IcpTarget() = default;

std::size_t IcpTarget::size() const noexcept { return impl_->points.size(); }
const std::vector<Vec3>& IcpTarget::points() const noexcept { return impl_->points; }

long IcpTarget::nearest(const Vec3& q, double max_sq, int exclude) const {
  if (impl_->points.empty()) return -1;
  NearestNotInGroup result{&impl_->groups, exclude, max_sq};
  impl_->index.search(result, q);
  return result.index;
}

IcpResult icp_point_to_point(std::span<const Vec3> source, const IcpTarget& target, const IcpOptions& o,
                             const Eigen::Isometry3d& initial, int exclude) {
  IcpOptions::table().check(o);
  IcpResult res;
  res.transform = initial;
  const double max_sq = o.max_correspondence * o.max_correspondence;
  std::vector<long> match(source.size(), -1);
  const auto& tp = target.points();
  for (int it = 0; it < o.max_iterations; ++it) {
    const Eigen::Isometry3d t = res.transform;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, source.size(), 512), [&](const auto& range) {
      for (std::size_t i = range.begin(); i != range.end(); ++i) match[i] = target.nearest(t * source[i], max_sq, exclude);
    });
    std::size_t n = 0;
    for (long m : match) n += m >= 0;
    res.correspondences = n;
    if (n < kIcpMinCorrespondences) {
      res.converged = false;
      break;
    }
    Eigen::Matrix3Xd src(3, static_cast<Eigen::Index>(n)), dst(3, static_cast<Eigen::Index>(n));
    double sum_sq = 0.0;
    Eigen::Index k = 0;
    for (std::size_t i = 0; i < source.size(); ++i) {
      if (match[i] < 0) continue;
      src.col(k) = t * source[i];
      dst.col(k) = tp[static_cast<std::size_t>(match[i])];
      sum_sq += (src.col(k) - dst.col(k)).squaredNorm();
      ++k;
    }
    res.rms = std::sqrt(sum_sq / static_cast<double>(n));
    Eigen::Isometry3d update = Eigen::Isometry3d::Identity();
    update.matrix() = Eigen::umeyama(src, dst, false);
    res.transform = update * res.transform;
    ++res.iterations;
    if (rotation_angle_deg(update.linear()) < o.rotation_epsilon_deg &&
        update.translation().norm() < o.translation_epsilon) {
      res.converged = true;
      break;
    }
  }
  return res;
}

}  // namespace tb
