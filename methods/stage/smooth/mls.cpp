#include "methods/stage/smooth/mls.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Dense>
#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/sample.hpp"
#include "methods/stage/common/cloud_checks.hpp"
#include "methods/stage/common/morton_point_index.hpp"

namespace tb {
namespace {

constexpr const char* kId = "smooth.mls";

struct Projected {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  bool plane_only = false;
};

// Steps 3-5 of the header for one query, its neighbours' positions given.
Projected project(const Vec3& q, std::span<const Vec3> pts, const std::vector<Neighbour>& nb,
                  const MlsOptions& o, double inv_h2) {
  const std::size_t count = nb.size();
  // Centroid and covariance about q (for conditioning), optionally weighted.
  double wsum = 0.0;
  Vec3 s1 = Vec3::Zero();
  Eigen::Matrix3d s2 = Eigen::Matrix3d::Zero();
  for (const auto& [pos, d2] : nb) {
    const Vec3 d = pts[pos] - q;
    const double w = o.weighted_plane ? std::exp(-d2 * inv_h2) : 1.0;
    wsum += w;
    s1 += w * d;
    s2.noalias() += w * d * d.transpose();
  }
  const Vec3 mean_d = s1 / wsum;
  const Eigen::Matrix3d cov = s2 / wsum - mean_d * mean_d.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Projected out;
  Vec3 n = eig.eigenvectors().col(0);
  if (!n.allFinite() || eig.info() != Eigen::Success) {
    out.point = q;  // PCL: invalid plane, keep the input point
    out.plane_only = true;
    return out;
  }
  n.normalize();
  // m = q projected onto the plane through the centroid.
  const Vec3 m = q - (-mean_d).dot(n) * n;  // (q - c) . n = -mean_d . n
  out.point = m;
  out.normal = n;
  out.plane_only = true;
  if (o.order < 2 || count < 6) return out;
  const Vec3 v_axis = n.unitOrthogonal();
  const Vec3 u_axis = n.cross(v_axis);
  // The normal equations of the weighted fit, from the 15 weighted moments
  // M[a][b] = sum w u^a v^b (a + b <= 4) and the 6 of the heights: the
  // matrix of the terms t = (1, v, v^2, u, u v, u^2) (PCL's order: u power
  // outer, v power inner) is A_ij = M[a_i + a_j][b_i + b_j].
  double m00 = 0, m10 = 0, m01 = 0, m20 = 0, m11 = 0, m02 = 0, m30 = 0, m21 = 0, m12 = 0, m03 = 0, m40 = 0, m31 = 0,
         m22 = 0, m13 = 0, m04 = 0;
  double f00 = 0, f01 = 0, f02 = 0, f10 = 0, f11 = 0, f20 = 0;
  for (const auto& [pos, d2] : nb) {
    const Vec3 d = pts[pos] - m;
    const double w = std::exp(-d.squaredNorm() * inv_h2);
    const double u = d.dot(u_axis), v = d.dot(v_axis), f = d.dot(n);
    const double wu = w * u, wv = w * v, wuu = wu * u, wuv = wu * v, wvv = wv * v;
    m00 += w, m10 += wu, m01 += wv, m20 += wuu, m11 += wuv, m02 += wvv;
    m30 += wuu * u, m21 += wuu * v, m12 += wuv * v, m03 += wvv * v;
    m40 += wuu * u * u, m31 += wuu * u * v, m22 += wuu * v * v, m13 += wuv * v * v, m04 += wvv * v * v;
    f00 += w * f, f01 += wv * f, f02 += wvv * f, f10 += wu * f, f11 += wuv * f, f20 += wuu * f;
  }
  Eigen::Matrix<double, 6, 6> a;
  a << m00, m01, m02, m10, m11, m20,  //
      m01, m02, m03, m11, m12, m21,   //
      m02, m03, m04, m12, m13, m22,   //
      m10, m11, m12, m20, m21, m30,   //
      m11, m12, m13, m21, m22, m31,   //
      m20, m21, m22, m30, m31, m40;
  Eigen::Matrix<double, 6, 1> rhs;
  rhs << f00, f01, f02, f10, f11, f20;
  const Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(a);
  if (llt.info() != Eigen::Success) return out;
  const Eigen::Matrix<double, 6, 1> c = llt.solve(rhs);
  if (!c.allFinite()) return out;
  out.point = m + c[0] * n;
  out.normal = (n - c[3] * u_axis - c[1] * v_axis).normalized();
  out.plane_only = false;
  return out;
}

}  // namespace

const OptionTable<MlsOptions>& MlsOptions::table() {
  using O = MlsOptions;
  static const auto t =
      OptionTable<O>()
          .option("radius", &O::radius, Range::open_closed(0, 1), "m",
                  "search radius r; Gaussian weight exp(-d^2 / r^2)",
                  "lettuce-kinect 2.4.1 (MlsRadius 0.01 m); corn-tof 3.4 uses 0.05 m")
          .option("order", &O::order, Range::closed(1, 2), "",
                  "polynomial order: 1 = local plane, 2 = quadratic height field",
                  "corn-tof 2.3.4 ('polynomial estimation'); PCL's default order 2")
          .flag("weighted_plane", &O::weighted_plane, "weight the local plane's PCA by the Gaussian too (PCL does not)",
                "ours")
          .flag("normals", &O::normals, "write the MLS surface normals into the cloud", "ours");
  return t;
}

MlsResult mls_smooth(const PointCloud& cloud, const MlsOptions& o) {
  MlsOptions::table().check(o);
  check_cloud(cloud, kId);
  const std::size_t n = cloud.size();
  const MortonPointIndex index(cloud.points, 16);
  const double r2 = o.radius * o.radius, inv_h2 = 1.0 / r2;
  std::vector<Projected> proj(n);
  std::vector<char> enough(n, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& range) {
    std::vector<Neighbour> nb;
    for (std::size_t p = range.begin(); p != range.end(); ++p) {
      const Vec3& q = index.sorted()[p];
      index.within(q, r2, nb);
      const std::size_t i = index.order()[p];
      if (nb.size() < 3) continue;
      enough[i] = 1;
      proj[i] = project(q, index.sorted(), nb, o, inv_h2);
    }
  });
  MlsResult r;
  for (std::size_t i = 0; i < n; ++i) (enough[i] ? r.kept : r.dropped).push_back(i);
  r.cloud = cloud.subset(r.kept);
  if (o.normals) r.cloud.normals.resize(r.kept.size());
  double shift_sum = 0.0;
  for (std::size_t k = 0; k < r.kept.size(); ++k) {
    const std::size_t i = r.kept[k];
    const Projected& p = proj[i];
    const double shift = (p.point - cloud.points[i]).norm();
    shift_sum += shift;
    r.max_shift = std::max(r.max_shift, shift);
    r.plane_only += p.plane_only;
    r.cloud.points[k] = p.point;
    if (o.normals) {
      const Vec3 ref = cloud.has_normals() ? cloud.normals[i] : Vec3::UnitZ();
      r.cloud.normals[k] = p.normal.dot(ref) < 0.0 ? Vec3(-p.normal) : p.normal;
    }
  }
  r.mean_shift = r.kept.empty() ? 0.0 : shift_sum / static_cast<double>(r.kept.size());
  return r;
}

Stage smooth_mls_stage() {
  return make_stage<MlsOptions>(
      {.id = kId,
       .citation = {"lettuce-kinect", "2.4.1 (MlsRadius 0.01 m); corn-tof 2.3.4, 3.4 (r = 0.05 m); eggplant-lw 2.1"},
       .summary = "moving least squares (PCL's model: order 2, SIMPLE projection, Gaussian h = r); points with < 3 "
                  "neighbours to part mls_dropped"},
      [](Sample& sample, const MlsOptions& o, StageReport& report) {
        MlsResult r = mls_smooth(sample.cloud, o);
        sample.parts[kPartMlsDropped] = sample.cloud.subset(r.dropped);
        sample.cloud = std::move(r.cloud);
        report.values["kept_points"] = static_cast<double>(r.kept.size());
        report.values["removed_points"] = static_cast<double>(r.dropped.size());
        report.values["plane_only_points"] = static_cast<double>(r.plane_only);
        report.values["mean_shift"] = r.mean_shift;
        report.values["max_shift"] = r.max_shift;
        report.notes.push_back(fmt::format("{}: r = {} m: {} points smoothed ({} on the plane only), {} dropped "
                                           "(< 3 in the ball); mean shift {:.3g} m, max {:.3g} m",
                                           kId, o.radius, r.kept.size(), r.plane_only, r.dropped.size(),
                                           r.mean_shift, r.max_shift));
      });
}

}  // namespace tb
