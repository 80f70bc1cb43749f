// reg.principal_axis: corn-kinect's step before the segmentation
// (Materials and Methods, "Segmentation of corn point clouds"): "The
// principal component direction of the model is inconsistent with the
// direction of the three-dimensional coordinate axis. Therefore, before the
// point cloud processing, the point cloud centroid is rotated to the
// coordinate origin position, so that the corn stalk is along the z-axis
// direction."
//
// Read as (ours where the sentence is silent): the cloud's first principal
// component (the eigenvector of the points' covariance with the largest
// eigenvalue), signed to point along the frame's up (Frame::up: the plant
// stays upright), is turned onto z by the smallest rotation (about the
// centroid), and with `to_origin` the centroid is moved to the origin (the
// paper's "centroid ... to the coordinate origin"); without it, the
// centroid stays where it was. Every point set of the sample moves with it:
// the cloud (normals turned too), the parts earlier stages split off and a
// mesh; the views keep their camera frames and registered poses (the
// registration's residuals were taken when it ran). Frame::up becomes z.
//
// Values: tilt_deg (the angle the principal axis was turned through),
// centroid_x/y/z (m, before), eigenvalue_ratio (largest over the second: how
// well the axis is defined; near 1 a plant as wide as it is tall has no
// principal direction). The covariance and its eigenvectors are
// methods/common/pca.hpp's (the leaf methods' PCA). Throws tb::Error on
// fewer than 3 points or points that all coincide. Deterministic; O(n).
#pragma once

#include <span>

#include "core/geometry.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"

namespace tb {

struct PrincipalAxisOptions {
  bool to_origin = true;  // the centroid to the origin (corn-kinect); false: it stays
  [[nodiscard]] static const OptionTable<PrincipalAxisOptions>& table();
};

struct PrincipalAxisAlignment {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();  // old frame -> new frame
  Vec3 centroid = Vec3::Zero();   // before, m
  Vec3 axis = Vec3::UnitZ();      // the signed first principal component, before (unit)
  double tilt_deg = 0.0;          // the angle between axis and z
  double eigenvalue_ratio = 0.0;  // largest / second eigenvalue of the covariance
};

// The alignment of `points` (see above); `up` signs the axis.
[[nodiscard]] PrincipalAxisAlignment principal_axis_alignment(std::span<const Vec3> points, const Vec3& up,
                                                              const PrincipalAxisOptions& options = {});

// The catalogue entry (methods/stage/catalogue.cpp).
[[nodiscard]] Stage reg_principal_axis_stage();

}  // namespace tb
