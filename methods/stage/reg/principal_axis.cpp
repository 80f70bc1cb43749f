#include "methods/stage/reg/principal_axis.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>
#include <numbers>

#include "core/error.hpp"
#include "core/sample.hpp"
#include "methods/common/pca.hpp"

namespace tb {
namespace {

constexpr const char* kId = "reg.principal_axis";

void transform_cloud(PointCloud& c, const Eigen::Isometry3d& t) {
  for (auto& p : c.points) p = t * p;
  for (auto& n : c.normals) n = t.linear() * n;
}

}  // namespace

const OptionTable<PrincipalAxisOptions>& PrincipalAxisOptions::table() {
  using O = PrincipalAxisOptions;
  static const auto t = OptionTable<O>().flag(
      "to_origin", &O::to_origin, "the centroid is moved to the origin; false: it stays where it was",
      "corn-kinect, Segmentation of corn point clouds ('the point cloud centroid is rotated to the coordinate origin "
      "position'); false: ours");
  return t;
}

PrincipalAxisAlignment principal_axis_alignment(std::span<const Vec3> points, const Vec3& up,
                                                const PrincipalAxisOptions& o) {
  // The covariance and its eigenvectors: the leaf methods' PCA (methods/common/pca.hpp).
  const PcaFrame pca = pca_frame(points, kId, /*require_plane=*/false);
  PrincipalAxisAlignment a;
  a.centroid = pca.centroid;
  a.axis = pca.axis(0).normalized();  // descending eigenvalues: the first is the largest
  if (a.axis.dot(up) < 0.0) a.axis = -a.axis;
  a.eigenvalue_ratio = pca.eigenvalues(1) > 0.0 ? pca.eigenvalues(0) / pca.eigenvalues(1)
                                                : std::numeric_limits<double>::infinity();
  a.tilt_deg = std::acos(std::clamp(a.axis.z(), -1.0, 1.0)) * 180.0 / std::numbers::pi;
  const Eigen::Matrix3d r = Eigen::Quaterniond::FromTwoVectors(a.axis, Vec3::UnitZ()).toRotationMatrix();
  a.transform.linear() = r;
  a.transform.translation() = (o.to_origin ? Vec3::Zero() : a.centroid) - r * a.centroid;
  return a;
}

Stage reg_principal_axis_stage() {
  return make_stage<PrincipalAxisOptions>(
      {.id = kId,
       .citation = {"corn-kinect", "Materials and Methods, Segmentation of corn point clouds (the stalk along z)"},
       .summary = "the cloud's first principal component turned onto z (signed up), the centroid to the origin; "
                  "every part and the mesh move with it"},
      [](Sample& sample, const PrincipalAxisOptions& o, StageReport& report) {
        sample.cloud.validate(kId);
        const auto a = principal_axis_alignment(sample.cloud.points, sample.frame.up, o);
        transform_cloud(sample.cloud, a.transform);
        for (auto& [name, part] : sample.parts) transform_cloud(part, a.transform);
        if (sample.mesh)
          for (auto& v : sample.mesh->vertices) v = a.transform * v;
        for (auto* k : {&sample.key_points.base, &sample.key_points.tip, &sample.key_points.width_left,
                        &sample.key_points.width_right})
          if (*k) **k = a.transform * **k;
        sample.frame.up = Vec3::UnitZ();
        report.values["tilt_deg"] = a.tilt_deg;
        report.values["centroid_x"] = a.centroid.x();
        report.values["centroid_y"] = a.centroid.y();
        report.values["centroid_z"] = a.centroid.z();
        report.values["eigenvalue_ratio"] = a.eigenvalue_ratio;
        report.notes.push_back(fmt::format("{}: principal axis turned {:.3f} deg onto z (eigenvalue ratio {:.3g}); "
                                           "centroid ({:.4f}, {:.4f}, {:.4f}) m {}",
                                           kId, a.tilt_deg, a.eigenvalue_ratio, a.centroid.x(), a.centroid.y(),
                                           a.centroid.z(), o.to_origin ? "moved to the origin" : "kept"));
      });
}

}  // namespace tb
