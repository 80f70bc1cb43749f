// Small geometry shared by the corn-tof and corn-kinect stem, height and
// leaf-angle methods: a 2-D ellipse (centre, full axes, orientation), a 3-D
// line for the stem axis, and how a method finds the stem and leaves of a
// sample (its parts, or, when asked, its true organ labels).
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/sample.hpp"

namespace tb {

// An ellipse in a plane: centre, full axis lengths (major >= minor) and the
// direction of the major axis (radians from the first coordinate axis).
struct Ellipse2 {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // m
  double major = 0.0;  // m, full axis
  double minor = 0.0;  // m, full axis
  double angle = 0.0;  // rad, major axis from +x
  [[nodiscard]] double area() const noexcept;
  // Inside or on the boundary.
  [[nodiscard]] bool contains(const Eigen::Vector2d& p) const noexcept;
  // `count` points on the boundary, evenly spaced in the parameter.
  [[nodiscard]] std::vector<Eigen::Vector2d> boundary(int count) const;
};

// Area of the intersection of two ellipses, m², by the midpoint rule on a
// grid of `grid` x `grid` cells over the intersection of their bounding
// boxes (relative error ~ 1 / grid for smooth boundaries).
[[nodiscard]] double ellipse_intersection_area(const Ellipse2& a, const Ellipse2& b, int grid = 96);

// A straight line: a point and a unit direction (pointing up: direction.z >= 0).
struct Line3 {
  Vec3 point = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();
  [[nodiscard]] double distance(const Vec3& p) const noexcept;
  [[nodiscard]] double along(const Vec3& p) const noexcept { return (p - point).dot(direction); }
};

// The PCA line of `points` (first principal axis through the centroid),
// oriented so that direction . up >= 0. Throws tb::Error naming `method`
// with fewer than 3 points or when all coincide.
[[nodiscard]] Line3 pca_line(std::span<const Vec3> points, const Vec3& up, const std::string& method);

// The stem axis a leaf is measured against (ours; corn-tof 2.4.3 uses the
// centre line L of its stem cylinder): the PCA line of `stem`; with
// window > 0, refitted to the stem points within `window` along it of the
// leaf's junction (the leaf point nearest the first line), when at least
// 10 of them are there. Throws tb::Error naming `method` with fewer than 3
// stem points.
[[nodiscard]] Line3 stem_axis_near_leaf(std::span<const Vec3> stem, std::span<const Vec3> leaf, double window,
                                        const Vec3& up, const std::string& method);

// The stem axis of a leaf sample for the leaf angle methods: with
// `centre_line` and a part "stem_axis" of at least 2 points (kPartStemAxis:
// corn-tof's slice-ellipse centres), their PCA line (the line through both
// when there are 2), which is the paper's L (2.4.3); else
// stem_axis_near_leaf of the part "stem" (ours). `source` (when not null)
// receives which one was used. Throws tb::Error naming `method` when the
// sample has neither.
[[nodiscard]] Line3 leaf_stem_axis(const Sample& leaf, bool centre_line, double window, const std::string& method,
                                   std::string* source = nullptr);

// Angle between two lines, degrees, 0-90.
[[nodiscard]] double line_angle_deg(const Vec3& a, const Vec3& b);

// The predicted organs of a plant sample: leaf parts "leaf_001".. in name
// order and the part "stem". With `use_labels`, a sample without leaf
// parts but with organ labels gets them from the labels instead (organ::
// leaf(k), organ::stem; synthetic samples only: the truth, not a
// prediction). Throws tb::Error naming `method` when there are no leaves.
struct PlantOrgans {
  std::vector<PointCloud> leaves;  // in the parts' order (or by label, bottom to top)
  PointCloud stem;                 // may be empty
  bool from_labels = false;
};
[[nodiscard]] PlantOrgans plant_organs(const Sample& sample, bool use_labels, const std::string& method);

}  // namespace tb
