#include "methods/stage/common/view_alignment.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tb {

const OptionTable<ViewIcpOptions>& ViewIcpOptions::table() {
  using O = ViewIcpOptions;
  static const auto t =
      OptionTable<O>()
          .include(IcpOptions::table())
          .option("icp_radius", &O::icp_radius, Range::closed(0, 100), "m",
                  "only points within this distance of the turntable axis take part in ICP; 0: all",
                  "ours: the lab (walls, floor) stands still while the table turns")
          .option("icp_z_min", &O::icp_z_min, Range::closed(-1e3, 1e3), "m",
                  "only points at or above this z take part", "ours: the floor below the table top stays out")
          .option("icp_z_max", &O::icp_z_max, Range::closed(-1e3, 1e3), "m", "only points at or below this z take part",
                  "ours")
          .option("max_source_points", &O::max_source_points, Range::closed(3, 1e9), "count",
                  "points of each view moved onto its ICP target (every k-th)", "ours: cost");
  return t;
}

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

}  // namespace tb
