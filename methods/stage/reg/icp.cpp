#include "methods/stage/reg/icp.hpp"

#include "core/turntable.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <nanoflann.hpp>
#include <limits>
#include <numbers>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/error.hpp"
#include "methods/stage.hpp"

namespace tb {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr const char* kTurntableId = "reg.turntable";
constexpr const char* kIcpId = "reg.icp";

double rotation_angle_deg(const Eigen::Matrix3d& r) {
  // acos of (trace - 1) / 2 loses precision near 0; the angle-axis form
  // from the quaternion is accurate there.
  return Eigen::AngleAxisd(Eigen::Quaterniond(r).normalized()).angle() / kDeg;
}

void check_icp(const IcpOptions& o, const char* who) {
  if (o.max_iterations < 1) fail(fmt::format("{}: max_iterations must be >= 1, got {}", who, o.max_iterations));
  if (!(o.rotation_epsilon_deg > 0.0) || !std::isfinite(o.rotation_epsilon_deg))
    fail(fmt::format("{}: rotation_epsilon_deg must be > 0, got {}", who, o.rotation_epsilon_deg));
  if (!(o.translation_epsilon > 0.0) || !std::isfinite(o.translation_epsilon))
    fail(fmt::format("{}: translation_epsilon must be > 0 m, got {}", who, o.translation_epsilon));
  if (!(o.max_correspondence > 0.0) || !std::isfinite(o.max_correspondence))
    fail(fmt::format("{}: max_correspondence must be > 0 m, got {}", who, o.max_correspondence));
  if (o.min_correspondences < 3)
    fail(fmt::format("{}: min_correspondences must be >= 3, got {}", who, o.min_correspondences));
}

void check_region(const TurntableRegion& r, const char* who, const char* what) {
  if (!(r.radius >= 0.0) || !std::isfinite(r.radius))
    fail(fmt::format("{}: {} radius must be >= 0 m (0: unlimited), got {}", who, what, r.radius));
  if (!(r.z_min <= r.z_max) || !std::isfinite(r.z_min) || !std::isfinite(r.z_max))
    fail(fmt::format("{}: {} z range [{}, {}] m is empty", who, what, r.z_min, r.z_max));
}

// Blends a rigid update towards the identity: the rotation angle and the
// translation scaled by `w` (exact for the small updates ICP makes).
Eigen::Isometry3d scaled(const Eigen::Isometry3d& t, double w) {
  const Eigen::AngleAxisd aa(Eigen::Quaterniond(t.linear()).normalized());
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::AngleAxisd(w * aa.angle(), aa.axis()).toRotationMatrix();
  out.translation() = w * t.translation();
  return out;
}

// A correction with its rotation angle at most max_deg and its translation
// at most max_shift (each scaled down on its own).
Eigen::Isometry3d limited(const Eigen::Isometry3d& t, double max_deg, double max_shift) {
  const Eigen::AngleAxisd aa(Eigen::Quaterniond(t.linear()).normalized());
  const double angle_deg = aa.angle() / kDeg, shift = t.translation().norm();
  Eigen::Isometry3d out = t;
  if (angle_deg > max_deg) out.linear() = Eigen::AngleAxisd(max_deg * kDeg, aa.axis()).toRotationMatrix();
  if (shift > max_shift) out.translation() = t.translation() * (max_shift / shift);
  return out;
}

void require_views(const Sample& sample, const char* who) {
  if (sample.views.empty())
    fail(fmt::format("{}: sample {} has no views (a multi-view scan: manifest column `views`, datasets/views.hpp)",
                     who, sample.id));
}

std::vector<Eigen::Isometry3d> reported_poses(const std::vector<ScanView>& views) {
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(views.size());
  for (const auto& v : views) poses.push_back(v.reported_pose);
  return poses;
}

}  // namespace

// ---- residuals and merging ----

std::optional<RegistrationResidual> registration_residual(const std::vector<ScanView>& views,
                                                          const std::vector<Eigen::Isometry3d>& poses,
                                                          const TurntableRegion& region) {
  if (views.empty() || poses.size() != views.size()) return std::nullopt;
  for (const auto& v : views)
    if (!v.true_pose) return std::nullopt;
  RegistrationResidual r;
  r.views = views.size();
  double rot2 = 0.0, tr2 = 0.0, pt2 = 0.0;
  for (std::size_t i = 0; i < views.size(); ++i) {
    const auto& truth = *views[i].true_pose;
    const double a = rotation_angle_deg(truth.linear().transpose() * poses[i].linear());
    const double t = (poses[i].translation() - truth.translation()).norm();
    rot2 += a * a, tr2 += t * t;
    r.rotation_max_deg = std::max(r.rotation_max_deg, a);
    r.translation_max = std::max(r.translation_max, t);
    for (const auto& p : views[i].cloud.points) {
      const Vec3 used = poses[i] * p;
      if (!region.contains(used)) continue;
      pt2 += (used - truth * p).squaredNorm();
      ++r.points;
    }
  }
  const auto n = static_cast<double>(views.size());
  r.rotation_rms_deg = std::sqrt(rot2 / n);
  r.translation_rms = std::sqrt(tr2 / n);
  r.point_rms = r.points ? std::sqrt(pt2 / static_cast<double>(r.points)) : 0.0;
  return r;
}

PointCloud merge_views(const std::vector<ScanView>& views, const std::vector<Eigen::Isometry3d>& poses,
                       const TurntableRegion& region) {
  if (poses.size() != views.size())
    fail(fmt::format("merge_views: {} poses for {} views", poses.size(), views.size()));
  PointCloud out;
  // Attributes are kept only when every view has them, so that the merged
  // cloud stays valid (one per point or none).
  bool colors = true, normals = true, labels = true;
  std::size_t total = 0;
  for (const auto& v : views) {
    colors = colors && v.cloud.has_colors();
    normals = normals && v.cloud.has_normals();
    labels = labels && v.cloud.has_labels();
    total += v.cloud.size();
  }
  out.points.reserve(total);
  for (std::size_t i = 0; i < views.size(); ++i) {
    const auto& c = views[i].cloud;
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Vec3 p = poses[i] * c.points[k];
      if (!region.contains(p)) continue;
      out.points.push_back(p);
      if (colors) out.colors.push_back(c.colors[k]);
      if (normals) out.normals.push_back(poses[i].linear() * c.normals[k]);
      if (labels) out.labels.push_back(c.labels[k]);
    }
  }
  return out;
}

// ---- the k-d tree target ----

struct IcpTarget::Impl {
  struct Adaptor {
    const std::vector<Vec3>* points;
    [[nodiscard]] std::size_t kdtree_get_point_count() const { return points->size(); }
    [[nodiscard]] double kdtree_get_pt(std::size_t i, std::size_t dim) const {
      return (*points)[i][static_cast<int>(dim)];
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using L2 = nanoflann::L2_Simple_Adaptor<double, Adaptor, double, std::uint32_t>;
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<L2, Adaptor, 3, std::uint32_t>;

  std::vector<Vec3> points;
  std::vector<int> groups;
  Adaptor adaptor{&points};
  Tree tree;

  Impl(std::vector<Vec3> p, std::vector<int> g)
      : points(std::move(p)), groups(std::move(g)), tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    tree.buildIndex();
  }
};

namespace {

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
  const double query[3] = {q.x(), q.y(), q.z()};
  impl_->tree.findNeighbors(result, query, nanoflann::SearchParams(32, 0.0f, false));
  return result.index;
}

// ---- ICP ----

IcpResult icp_point_to_point(std::span<const Vec3> source, const IcpTarget& target, const IcpOptions& o,
                             const Eigen::Isometry3d& initial, int exclude, const char* who) {
  check_icp(o, who);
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
    if (n < o.min_correspondences) {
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

// ---- all views ----

MultiViewIcpReport register_views_icp(const std::vector<ScanView>& views, const std::vector<Eigen::Isometry3d>& initial,
                                      const MultiViewIcpOptions& o) {
  check_icp(o.icp, kIcpId);
  check_region(o.region, kIcpId, "icp region");
  if (o.rounds < 1 || o.rounds > 100) fail(fmt::format("{}: rounds must lie in [1, 100], got {}", kIcpId, o.rounds));
  if (o.max_source_points < 3)
    fail(fmt::format("{}: max_source_points must be >= 3, got {}", kIcpId, o.max_source_points));
  if (initial.size() != views.size())
    fail(fmt::format("{}: {} initial poses for {} views", kIcpId, initial.size(), views.size()));
  const std::size_t n = views.size();
  MultiViewIcpReport rep;
  rep.poses = initial;
  rep.iterations.assign(n, 0);
  rep.rms.assign(n, 0.0);
  if (n < 2) return rep;
  const auto region_of = [&](std::size_t v, const Eigen::Isometry3d& pose) {
    std::vector<Vec3> out;
    for (const auto& p : views[v].cloud.points) {
      const Vec3 q = pose * p;
      if (o.region.contains(q)) out.push_back(q);
    }
    return out;
  };
  const auto subsample = [&](const std::vector<Vec3>& pts) {
    std::vector<Vec3> source;
    const std::size_t stride = std::max<std::size_t>(1, (pts.size() + o.max_source_points - 1) / o.max_source_points);
    for (std::size_t k = 0; k < pts.size(); k += stride) source.push_back(pts[k]);
    return source;
  };
  if (o.sequential) {
    // corn-tof 2.1.4: target = view 0, then each view aligned to the
    // accumulated target and added to it.
    std::vector<Vec3> model = region_of(0, rep.poses[0]);
    for (std::size_t v = 1; v < n; ++v) {
      const IcpTarget target(model);
      const IcpResult r = icp_point_to_point(subsample(region_of(v, rep.poses[v])), target, o.icp,
                                             Eigen::Isometry3d::Identity(), -1, kIcpId);
      rep.iterations[v] = r.iterations;
      rep.rms[v] = r.rms;
      if (r.correspondences < o.icp.min_correspondences) ++rep.unregistered;
      else
        rep.poses[v] = (o.limit_correction ? limited(r.transform, o.icp.rotation_epsilon_deg, o.icp.translation_epsilon)
                                           : r.transform) *
                       rep.poses[v];
      const auto added = region_of(v, rep.poses[v]);
      model.insert(model.end(), added.begin(), added.end());
    }
    rep.rounds = 1;
    return rep;
  }
  // In the small-motion limit, scaling each view's correction by (N-1)/N
  // puts every view on the others' mean pose in one round; unscaled, two
  // views would swap places and three would overshoot by half.
  const double relax = static_cast<double>(n - 1) / static_cast<double>(n);
  for (int round = 0; round < o.rounds; ++round) {
    std::vector<std::vector<Vec3>> moved(n);
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t v) { moved[v] = region_of(v, rep.poses[v]); });
    std::vector<Vec3> all;
    std::vector<int> group;
    for (std::size_t v = 0; v < n; ++v) {
      all.insert(all.end(), moved[v].begin(), moved[v].end());
      group.insert(group.end(), moved[v].size(), static_cast<int>(v));
    }
    const IcpTarget target(std::move(all), std::move(group));
    std::vector<Eigen::Isometry3d> next = rep.poses;
    std::vector<char> still(n, 1);
    std::size_t unregistered = 0;
    std::vector<char> failed(n, 0);
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t v) {
      const IcpResult r = icp_point_to_point(subsample(moved[v]), target, o.icp, Eigen::Isometry3d::Identity(), static_cast<int>(v),
                                             kIcpId);
      rep.iterations[v] += r.iterations;
      rep.rms[v] = r.rms;
      if (r.correspondences < o.icp.min_correspondences) {
        failed[v] = 1;
        return;
      }
      const Eigen::Isometry3d step =
          o.limit_correction ? limited(scaled(r.transform, relax), o.icp.rotation_epsilon_deg, o.icp.translation_epsilon)
                             : scaled(r.transform, relax);
      next[v] = step * rep.poses[v];
      still[v] = rotation_angle_deg(step.linear()) < o.icp.rotation_epsilon_deg &&
                 step.translation().norm() < o.icp.translation_epsilon;
    });
    for (char f : failed) unregistered += f != 0;
    rep.unregistered = unregistered;
    rep.poses = std::move(next);
    rep.rounds = round + 1;
    if (std::all_of(still.begin(), still.end(), [](char s) { return s != 0; })) break;
  }
  return rep;
}

// ---- consecutive views and the axis ----

namespace {

// Every k-th of the points of view v inside `region` at `pose`.
std::vector<Vec3> region_points(const ScanView& view, const Eigen::Isometry3d& pose, const TurntableRegion& region,
                                std::size_t max_points) {
  std::vector<Vec3> pts;
  for (const auto& p : view.cloud.points)
    if (const Vec3 q = pose * p; region.contains(q)) pts.push_back(q);
  if (pts.size() <= max_points) return pts;
  const std::size_t stride = (pts.size() + max_points - 1) / max_points;
  std::vector<Vec3> out;
  for (std::size_t k = 0; k < pts.size(); k += stride) out.push_back(pts[k]);
  return out;
}

}  // namespace

std::vector<PairAlignment> consecutive_alignment(const std::vector<ScanView>& views,
                                                 const std::vector<Eigen::Isometry3d>& poses,
                                                 const TurntableRegion& region, double max_distance,
                                                 std::size_t max_points) {
  std::vector<PairAlignment> out;
  if (views.size() < 2 || poses.size() != views.size()) return out;
  out.resize(views.size() - 1);
  tbb::parallel_for(std::size_t{0}, views.size() - 1, [&](std::size_t i) {
    const IcpTarget target(region_points(views[i], poses[i], region, std::numeric_limits<std::size_t>::max()));
    const auto src = region_points(views[i + 1], poses[i + 1], region, std::max<std::size_t>(1, max_points));
    double sum = 0.0;
    std::size_t hit = 0;
    for (const auto& q : src)
      if (const long j = target.nearest(q, max_distance * max_distance); j >= 0)
        sum += (target.points()[static_cast<std::size_t>(j)] - q).squaredNorm(), ++hit;
    out[i].rms = hit ? std::sqrt(sum / static_cast<double>(hit)) : 0.0;
    out[i].overlap = src.empty() ? 0.0 : static_cast<double>(hit) / static_cast<double>(src.size());
  });
  return out;
}

double TurntableAxis::tilt_deg() const {
  return std::acos(std::clamp(direction.dot(guessed_direction), -1.0, 1.0)) / kDeg;
}

double TurntableAxis::shift() const { return (point - guessed_point).norm(); }

TurntableAxis estimate_turntable_axis(const std::vector<ScanView>& views, const TurntableAxisOptions& o) {
  constexpr const char* who = "reg.turntable_axis";
  check_icp(o.icp, who);
  check_region(o.region, who, "icp region");
  if (views.size() < 2) fail(fmt::format("{}: needs at least 2 views, got {}", who, views.size()));
  TurntableAxis axis;
  // The guessed axis in the camera frame: the turntable frame's z axis
  // through its origin, seen from view 0's camera (turntable -> camera).
  const Eigen::Isometry3d to_camera = views[0].reported_pose.inverse() *
                                      Eigen::Isometry3d(Eigen::AngleAxisd(-views[0].table_angle_deg * kDeg, Vec3::UnitZ()));
  axis.guessed_point = to_camera * Vec3::Zero();
  axis.guessed_direction = to_camera.linear() * Vec3::UnitZ();
  const std::size_t pairs = views.size() - 1;
  std::vector<Vec3> dirs(pairs), points(pairs);
  std::vector<char> ok(pairs, 0);
  axis.step_deg.assign(pairs, 0.0);
  axis.pair_rms.assign(pairs, 0.0);
  tbb::parallel_for(std::size_t{0}, pairs, [&](std::size_t i) {
    const auto& ti = views[i].reported_pose;
    const auto& tj = views[i + 1].reported_pose;
    const IcpTarget target(region_points(views[i], ti, o.region, std::numeric_limits<std::size_t>::max()));
    const auto src = region_points(views[i + 1], tj, o.region, o.max_source_points);
    const IcpResult r = icp_point_to_point(src, target, o.icp, Eigen::Isometry3d::Identity(), -1, who);
    if (r.correspondences < o.icp.min_correspondences) return;
    axis.pair_rms[i] = r.rms;
    // Camera-frame motion of the table from view i to view i + 1.
    const Eigen::Isometry3d m = (r.transform * tj).inverse() * ti;
    const Eigen::AngleAxisd aa(Eigen::Quaterniond(m.linear()).normalized());
    Vec3 a = aa.axis();
    double angle = aa.angle() / kDeg;
    if (a.dot(axis.guessed_direction) < 0.0) a = -a, angle = -angle;
    axis.step_deg[i] = angle;
    if (std::abs(angle) < 1e-3) return;  // no turn: no axis
    Eigen::Matrix<double, 4, 3> lhs;
    Eigen::Vector4d rhs;
    lhs.topRows<3>() = Eigen::Matrix3d::Identity() - m.linear();
    rhs.head<3>() = m.translation();
    lhs.row(3) = a.transpose();
    rhs[3] = a.dot(axis.guessed_point);
    points[i] = lhs.colPivHouseholderQr().solve(rhs);
    dirs[i] = a;
    ok[i] = 1;
  });
  Vec3 dir = Vec3::Zero();
  std::size_t used = 0;
  for (std::size_t i = 0; i < pairs; ++i)
    if (ok[i]) dir += dirs[i], ++used;
  if (used == 0) fail(fmt::format("{}: no pair of consecutive views could be aligned (too few pairs within {} m)", who,
                                  o.icp.max_correspondence));
  axis.direction = dir.normalized();
  // Each pair's point moved along its own axis onto the plane through the
  // guessed point normal to the mean axis, then averaged.
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < pairs; ++i) {
    if (!ok[i]) continue;
    const double s = dirs[i].dot(axis.direction);
    const double along = (axis.guessed_point - points[i]).dot(axis.direction) / (std::abs(s) > 1e-9 ? s : 1.0);
    sum += points[i] + along * dirs[i];
  }
  axis.point = sum / static_cast<double>(used);
  axis.poses.reserve(views.size());
  for (const auto& v : views) axis.poses.push_back(turntable_pose_from_axis(axis.point, axis.direction, v.table_angle_deg));
  return axis;
}

// ---- the stages ----

namespace {

struct TurntableStageOptions {
  double crop_radius = 0.0;   // m, merged points kept within this distance of the axis; 0 = all (ours)
  double crop_z_min = -1e3;   // m (ours)
  double crop_z_max = 1e3;    // m (ours)
};

struct IcpStageOptions {
  int max_iterations = 100;             // corn-tof 3.1
  double rotation_epsilon_deg = 0.256;  // corn-tof 3.1
  double translation_epsilon = 0.0003;  // m, corn-tof 3.1
  double max_correspondence = 0.02;     // m (ours)
  double icp_radius = 0.4;              // m (ours)
  double icp_z_min = -0.01;             // m (ours)
  double icp_z_max = 2.0;               // m (ours)
  int rounds = 3;                       // (ours)
  int max_source_points = 20000;        // per view (ours)
  bool sequential = true;               // corn-tof 2.1.4
  bool limit_correction = false;        // corn-tof 2.1.4, the literal reading of r and t
  double crop_radius = 0.0;             // m, merge crop as reg.turntable's (ours)
  double crop_z_min = -1e3;
  double crop_z_max = 1e3;
};

template <class Opts>
void crop_options(OptionBinder<Opts>& b) {
  b.option("crop_radius", &Opts::crop_radius, 0.0, 100.0, "m",
           "merged points kept within this distance of the turntable axis; 0 keeps all",
           "ours: the views hold the lab too (walls, floor)");
  b.option("crop_z_min", &Opts::crop_z_min, -1e3, 1e3, "m", "merged points kept at or above this z (turntable frame)",
           "ours");
  b.option("crop_z_max", &Opts::crop_z_max, -1e3, 1e3, "m", "merged points kept at or below this z", "ours");
}

const OptionBinder<TurntableStageOptions>& turntable_binder() {
  static const OptionBinder<TurntableStageOptions> b = [] {
    OptionBinder<TurntableStageOptions> o;
    crop_options(o);
    return o;
  }();
  return b;
}

const OptionBinder<IcpStageOptions>& icp_binder() {
  static const OptionBinder<IcpStageOptions> b = [] {
    OptionBinder<IcpStageOptions> o;
    const std::string paper = "corn-tof 2.1.4, 3.1";
    o.option("max_iterations", &IcpStageOptions::max_iterations, 1, 100000, "count", "m: most ICP iterations per view",
             paper);
    o.option("rotation_epsilon_deg", &IcpStageOptions::rotation_epsilon_deg, 1e-9, 180.0, "deg",
             "r: converged when an iteration rotates less (and moves less than t)", paper);
    o.option("translation_epsilon", &IcpStageOptions::translation_epsilon, 1e-12, 10.0, "m",
             "t: converged when an iteration moves less (and rotates less than r)", paper);
    o.option("max_correspondence", &IcpStageOptions::max_correspondence, 1e-6, 10.0, "m",
             "pairs farther apart are not matched",
             "ours: above a 1 deg pose error's 13-17 mm at 0.75-1 m, below the gaps between surfaces");
    o.option("icp_radius", &IcpStageOptions::icp_radius, 0.0, 100.0, "m",
             "only points within this distance of the axis take part in ICP; 0: all",
             "ours: the lab (walls, floor) stands still while the table turns");
    o.option("icp_z_min", &IcpStageOptions::icp_z_min, -1e3, 1e3, "m", "only points at or above this z take part",
             "ours: the floor below the table top stays out");
    o.option("icp_z_max", &IcpStageOptions::icp_z_max, -1e3, 1e3, "m", "only points at or below this z take part",
             "ours");
    o.option("sequential", &IcpStageOptions::sequential, 0, 1, "",
             "views added one by one, each aligned to the views before it; false: each against all the others",
             "corn-tof 2.1.4 (false: ours)");
    o.option("limit_correction", &IcpStageOptions::limit_correction, 0, 1, "",
             "r and t also cap each view's correction (rotation at most r, translation at most t)",
             "corn-tof 2.1.4 read literally ('ICP will not rotate the source point cloud by an angle more than r'); "
             "false: r and t are only the convergence test (ours, PCL's epsilons)");
    o.option("rounds", &IcpStageOptions::rounds, 1, 100, "count",
             "rounds of every view against the merge of the others (sequential = false)", "ours");
    o.option("max_source_points", &IcpStageOptions::max_source_points, 3, 1e9, "count",
             "points of each view moved onto the others (every k-th)", "ours: cost");
    crop_options(o);
    return o;
  }();
  return b;
}

void put_residual(StageReport& report, const RegistrationResidual& r, const std::string& suffix) {
  auto& v = report.values;
  v["rotation_rms_deg" + suffix] = r.rotation_rms_deg;
  v["rotation_max_deg" + suffix] = r.rotation_max_deg;
  v["translation_rms" + suffix] = r.translation_rms;
  v["translation_max" + suffix] = r.translation_max;
  v["point_rms" + suffix] = r.point_rms;
}

std::string residual_text(const RegistrationResidual& r) {
  return fmt::format("rotation RMS {:.4f} deg (max {:.4f}), translation RMS {:.5f} m (max {:.5f}), point RMS {:.5f} m",
                     r.rotation_rms_deg, r.rotation_max_deg, r.translation_rms, r.translation_max, r.point_rms);
}

void register_reg_turntable(StageCatalogue& registry) {
  Stage s;
  s.id = kTurntableId;
  s.citation = {"corn-tof", "2.1.3; lettuce-kinect 2.2; corn-kinect (Materials and Methods)"};
  s.summary = "each view moved by its reported pose (table angle about the calibrated axis) and merged";
  s.options = turntable_binder().specs();
  s.apply = [](Sample& sample, const StageCall& call, StageReport& report) {
    const TurntableStageOptions o = turntable_binder().apply(kTurntableId, call.settings);
    require_views(sample, kTurntableId);
    const TurntableRegion crop{o.crop_radius, o.crop_z_min, o.crop_z_max};
    check_region(crop, kTurntableId, "crop");
    const auto poses = reported_poses(sample.views);
    sample.cloud = merge_views(sample.views, poses, crop);
    sample.mesh.reset();
    report.values["views"] = static_cast<double>(sample.views.size());
    report.values["points"] = static_cast<double>(sample.cloud.size());
    std::string note = fmt::format("{}: {} views merged, {} points", kTurntableId, sample.views.size(), sample.cloud.size());
    if (const auto r = registration_residual(sample.views, poses, crop)) {
      put_residual(report, *r, "");
      note += "; residual against the true poses: " + residual_text(*r);
    }
    report.notes.push_back(note);
  };
  registry.add(std::move(s));
}

void register_reg_icp(StageCatalogue& registry) {
  Stage s;
  s.id = kIcpId;
  s.citation = {"corn-tof", "2.1.4, 3.1"};
  s.summary = "turntable poses refined by point-to-point ICP, views added one by one to the growing model (or each "
              "against all the others), then merged";
  s.options = icp_binder().specs();
  s.apply = [](Sample& sample, const StageCall& call, StageReport& report) {
    const IcpStageOptions o = icp_binder().apply(kIcpId, call.settings);
    require_views(sample, kIcpId);
    const TurntableRegion crop{o.crop_radius, o.crop_z_min, o.crop_z_max};
    check_region(crop, kIcpId, "crop");
    MultiViewIcpOptions mo;
    mo.icp.max_iterations = o.max_iterations;
    mo.icp.rotation_epsilon_deg = o.rotation_epsilon_deg;
    mo.icp.translation_epsilon = o.translation_epsilon;
    mo.icp.max_correspondence = o.max_correspondence;
    mo.region = {o.icp_radius, o.icp_z_min, o.icp_z_max};
    mo.rounds = o.rounds;
    mo.sequential = o.sequential;
    mo.limit_correction = o.limit_correction;
    mo.max_source_points = static_cast<std::size_t>(o.max_source_points);
    const auto before = reported_poses(sample.views);
    const MultiViewIcpReport rep = register_views_icp(sample.views, before, mo);
    for (std::size_t v = 0; v < sample.views.size(); ++v) sample.views[v].reported_pose = rep.poses[v];
    sample.cloud = merge_views(sample.views, rep.poses, crop);
    sample.mesh.reset();
    auto& val = report.values;
    val["views"] = static_cast<double>(sample.views.size());
    val["points"] = static_cast<double>(sample.cloud.size());
    val["rounds"] = rep.rounds;
    val["sequential"] = o.sequential ? 1.0 : 0.0;
    val["unregistered_views"] = static_cast<double>(rep.unregistered);
    double iters = 0.0, rms2 = 0.0;
    for (std::size_t v = 0; v < rep.iterations.size(); ++v) iters += rep.iterations[v], rms2 += rep.rms[v] * rep.rms[v];
    val["iterations_mean"] = rep.iterations.empty() ? 0.0 : iters / static_cast<double>(rep.iterations.size());
    val["pair_rms"] = rep.rms.empty() ? 0.0 : std::sqrt(rms2 / static_cast<double>(rep.rms.size()));
    std::string note = fmt::format("{}: {} views, {}, {:.1f} iterations per view, pair RMS {:.5f} m, {} points",
                                   kIcpId, sample.views.size(),
                                   o.sequential ? std::string("one by one onto the views before (corn-tof)")
                                                : fmt::format("{} rounds against all the others", rep.rounds),
                                   val["iterations_mean"], val["pair_rms"], sample.cloud.size());
    if (rep.unregistered) note += fmt::format(", {} views kept their pose (too few pairs)", rep.unregistered);
    const auto r0 = registration_residual(sample.views, before, crop);
    const auto r1 = registration_residual(sample.views, rep.poses, crop);
    if (r0 && r1) {
      put_residual(report, *r0, "_before");
      put_residual(report, *r1, "");
      note += "; residual before: " + residual_text(*r0) + "; after: " + residual_text(*r1);
    }
    report.notes.push_back(note);
  };
  registry.add(std::move(s));
}

struct AxisStageOptions {
  int max_iterations = 100;              // pair ICP (ours)
  double rotation_epsilon_deg = 0.01;    // (ours)
  double translation_epsilon = 0.00005;  // m (ours)
  double max_correspondence = 0.03;      // m (ours)
  double icp_radius = 0.4;               // m (ours)
  double icp_z_min = -0.01;              // m (ours)
  double icp_z_max = 2.0;                // m (ours)
  int max_source_points = 20000;         // (ours)
  double crop_radius = 0.0;              // m, merge crop as reg.turntable's (ours)
  double crop_z_min = -1e3;
  double crop_z_max = 1e3;
};

const OptionBinder<AxisStageOptions>& axis_binder() {
  static const OptionBinder<AxisStageOptions> b = [] {
    OptionBinder<AxisStageOptions> o;
    const std::string ours = "ours: the papers calibrated the axis";
    o.option("max_iterations", &AxisStageOptions::max_iterations, 1, 100000, "count", "most ICP iterations per pair",
             ours);
    o.option("rotation_epsilon_deg", &AxisStageOptions::rotation_epsilon_deg, 1e-9, 180.0, "deg",
             "pair ICP converged when an iteration rotates less (and moves less)", ours);
    o.option("translation_epsilon", &AxisStageOptions::translation_epsilon, 1e-12, 10.0, "m",
             "pair ICP converged when an iteration moves less (and rotates less)", ours);
    o.option("max_correspondence", &AxisStageOptions::max_correspondence, 1e-6, 10.0, "m",
             "pairs farther apart are not matched", ours + "; a guessed axis is off by centimetres");
    o.option("icp_radius", &AxisStageOptions::icp_radius, 0.0, 100.0, "m",
             "only points within this distance of the guessed axis take part; 0: all", ours);
    o.option("icp_z_min", &AxisStageOptions::icp_z_min, -1e3, 1e3, "m", "only points at or above this z take part",
             ours);
    o.option("icp_z_max", &AxisStageOptions::icp_z_max, -1e3, 1e3, "m", "only points at or below this z take part",
             ours);
    o.option("max_source_points", &AxisStageOptions::max_source_points, 3, 1e9, "count",
             "points of each view moved onto the previous one", "ours: cost");
    crop_options(o);
    return o;
  }();
  return b;
}

void register_reg_turntable_axis(StageCatalogue& registry) {
  Stage s;
  s.id = "reg.turntable_axis";
  s.citation = {"corn-tof", "2.1.3 (the axis the paper calibrated, here estimated: ours)"};
  s.summary = "turntable axis from the screw motions of consecutive views aligned by ICP; poses rebuilt about it";
  s.options = axis_binder().specs();
  s.apply = [](Sample& sample, const StageCall& call, StageReport& report) {
    constexpr const char* id = "reg.turntable_axis";
    const AxisStageOptions o = axis_binder().apply(id, call.settings);
    require_views(sample, id);
    const TurntableRegion crop{o.crop_radius, o.crop_z_min, o.crop_z_max};
    check_region(crop, id, "crop");
    TurntableAxisOptions ao;
    ao.icp.max_iterations = o.max_iterations;
    ao.icp.rotation_epsilon_deg = o.rotation_epsilon_deg;
    ao.icp.translation_epsilon = o.translation_epsilon;
    ao.icp.max_correspondence = o.max_correspondence;
    ao.region = {o.icp_radius, o.icp_z_min, o.icp_z_max};
    ao.max_source_points = static_cast<std::size_t>(o.max_source_points);
    const auto before = reported_poses(sample.views);
    const TurntableAxis axis = estimate_turntable_axis(sample.views, ao);
    // The table's turn the data show against the angles given: a sign
    // mismatch means the angles run the other way (views.csv: counter-
    // clockwise seen from above is positive).
    double found = 0.0, given = 0.0;
    for (std::size_t i = 0; i + 1 < sample.views.size(); ++i) {
      found += axis.step_deg[i];
      given += sample.views[i + 1].table_angle_deg - sample.views[i].table_angle_deg;
    }
    if (found * given < 0.0)
      fail(fmt::format("{}: the views turn by {:.3g} deg in all by the data but {:.3g} deg by their table angles: "
                       "the angles run the other way (counter-clockwise seen from above is positive)",
                       id, found, given));
    for (std::size_t v = 0; v < sample.views.size(); ++v) sample.views[v].reported_pose = axis.poses[v];
    sample.cloud = merge_views(sample.views, axis.poses, crop);
    sample.mesh.reset();
    auto& val = report.values;
    val["views"] = static_cast<double>(sample.views.size());
    val["points"] = static_cast<double>(sample.cloud.size());
    for (int k = 0; k < 3; ++k) {
      val[std::string("axis_point_") + "xyz"[k]] = axis.point[k];
      val[std::string("axis_direction_") + "xyz"[k]] = axis.direction[k];
    }
    val["axis_tilt_deg"] = axis.tilt_deg();
    val["axis_shift"] = axis.shift();
    val["step_mean_deg"] = found / static_cast<double>(sample.views.size() - 1);
    double rms2 = 0.0;
    for (double r : axis.pair_rms) rms2 += r * r;
    val["pair_rms"] = std::sqrt(rms2 / static_cast<double>(axis.pair_rms.size()));
    std::string note = fmt::format(
        "{}: axis through ({:.4f}, {:.4f}, {:.4f}) m along ({:.4f}, {:.4f}, {:.4f}) (camera frame), {:.3f} deg and "
        "{:.4f} m from the guess; mean step {:.3f} deg; consecutive pair RMS {:.5f} m",
        id, axis.point.x(), axis.point.y(), axis.point.z(), axis.direction.x(), axis.direction.y(),
        axis.direction.z(), axis.tilt_deg(), axis.shift(), val["step_mean_deg"], val["pair_rms"]);
    const auto r0 = registration_residual(sample.views, before, crop);
    const auto r1 = registration_residual(sample.views, axis.poses, crop);
    if (r0 && r1) {
      put_residual(report, *r0, "_before");
      put_residual(report, *r1, "");
      note += "; residual before: " + residual_text(*r0) + "; after: " + residual_text(*r1);
    }
    report.notes.push_back(note);
  };
  registry.add(std::move(s));
}

}  // namespace

void register_registration_stages_impl(StageCatalogue& registry) {
  register_reg_turntable(registry);
  register_reg_icp(registry);
  register_reg_turntable_axis(registry);
}

}  // namespace tb
