#include "methods/stage/reg/icp.hpp"

#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "core/error.hpp"

namespace tb {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr const char* kId = "reg.icp";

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

}  // namespace

const OptionTable<MultiViewIcpOptions>& MultiViewIcpOptions::table() {
  using O = MultiViewIcpOptions;
  static const auto t =
      OptionTable<O>()
          .include(ViewIcpOptions::table())
          .flag("sequential", &O::sequential,
                "views added one by one, each aligned to the views before it; false: each against all the others",
                "corn-tof 2.1.4 (false: ours)")
          .flag("limit_correction", &O::limit_correction,
                "r and t also cap each view's correction (rotation at most r, translation at most t)",
                "corn-tof 2.1.4 read literally ('ICP will not rotate the source point cloud by an angle more than r'); "
                "false: r and t are only the convergence test (ours, PCL's epsilons)")
          .option("rounds", &O::rounds, Range::closed(1, 100), "count",
                  "rounds of every view against the merge of the others (sequential = false)", "ours");
  return t;
}

const OptionTable<IcpStageOptions>& IcpStageOptions::table() {
  static const auto t =
      OptionTable<IcpStageOptions>().include(MultiViewIcpOptions::table()).include(CropOptions::table());
  return t;
}

MultiViewIcpReport register_views_icp(const std::vector<ScanView>& views, const std::vector<Eigen::Isometry3d>& initial,
                                      const MultiViewIcpOptions& o) {
  MultiViewIcpOptions::table().check(o);
  const TurntableRegion region = o.region();
  check_region(region, kId, "icp region");
  if (initial.size() != views.size()) fail(fmt::format("{} initial poses for {} views", initial.size(), views.size()));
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
      if (region.contains(q)) out.push_back(q);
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
      const IcpResult r = icp_point_to_point(subsample(region_of(v, rep.poses[v])), target, o);
      rep.iterations[v] = r.iterations;
      rep.rms[v] = r.rms;
      if (r.correspondences < kIcpMinCorrespondences) ++rep.unregistered;
      else
        rep.poses[v] =
            (o.limit_correction ? limited(r.transform, o.rotation_epsilon_deg, o.translation_epsilon) : r.transform) *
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
      const IcpResult r =
          icp_point_to_point(subsample(moved[v]), target, o, Eigen::Isometry3d::Identity(), static_cast<int>(v));
      rep.iterations[v] += r.iterations;
      rep.rms[v] = r.rms;
      if (r.correspondences < kIcpMinCorrespondences) {
        failed[v] = 1;
        return;
      }
      const Eigen::Isometry3d relaxed = scaled(r.transform, relax);
      const Eigen::Isometry3d step =
          o.limit_correction ? limited(relaxed, o.rotation_epsilon_deg, o.translation_epsilon) : relaxed;
      next[v] = step * rep.poses[v];
      still[v] = rotation_angle_deg(step.linear()) < o.rotation_epsilon_deg &&
                 step.translation().norm() < o.translation_epsilon;
    });
    for (char f : failed) unregistered += f != 0;
    rep.unregistered = unregistered;
    rep.poses = std::move(next);
    rep.rounds = round + 1;
    if (std::all_of(still.begin(), still.end(), [](char s) { return s != 0; })) break;
  }
  return rep;
}

Stage reg_icp_stage() {
  return make_stage<IcpStageOptions>(
      {.id = kId,
       .citation = {"corn-tof", "2.1.4, 3.1"},
       .summary = "turntable poses refined by point-to-point ICP, views added one by one to the growing model (or "
                  "each against all the others), then merged"},
      [](Sample& sample, const IcpStageOptions& o, StageReport& report) {
        require_views(sample, kId);
        const TurntableRegion crop = o.crop();
        check_region(crop, kId, "crop");
        const auto before = reported_poses(sample.views);
        const MultiViewIcpReport rep = register_views_icp(sample.views, before, o);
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
        for (std::size_t v = 0; v < rep.iterations.size(); ++v)
          iters += rep.iterations[v], rms2 += rep.rms[v] * rep.rms[v];
        val["iterations_mean"] = rep.iterations.empty() ? 0.0 : iters / static_cast<double>(rep.iterations.size());
        val["pair_rms"] = rep.rms.empty() ? 0.0 : std::sqrt(rms2 / static_cast<double>(rep.rms.size()));
        std::string note = fmt::format("{}: {} views, {}, {:.1f} iterations per view, pair RMS {:.5f} m, {} points",
                                       kId, sample.views.size(),
                                       o.sequential ? std::string("one by one onto the views before (corn-tof)")
                                                    : fmt::format("{} rounds against all the others", rep.rounds),
                                       val["iterations_mean"], val["pair_rms"], sample.cloud.size());
        if (rep.unregistered) note += fmt::format(", {} views kept their pose (too few pairs)", rep.unregistered);
        report_residuals(sample.views, before, rep.poses, crop, report, note);
        report.notes.push_back(note);
      });
}

}  // namespace tb
