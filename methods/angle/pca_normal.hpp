// angle.pca_normal: leaf inclination from the PCA normal of the leaf points
// (mvs-ornamentals II-G-2, Fig. 8f): the angle between the third principal
// axis (the direction of least variance, the leaf's mean normal) and the
// zenith, which is the sample frame's `up` axis (the paper's plant z-axis,
// aligned with gravity). Reported in degrees, 0-90.
//
// Under the trait definition (angle between the mean normal and the zenith)
// this is exact for a flat leaf and for a leaf bent symmetrically about its
// centre; for a strongly curved leaf the least-variance axis can turn away
// from the mean normal (a half-rolled leaf), which the sweeps should show.
//
// Preconditions: at least 3 points, not all coincident, not collinear.
#pragma once

#include "core/sample.hpp"
#include "methods/method.hpp"

namespace tb {

using PcaNormalOptions = NoOptions;  // the paper's method has no parameters

struct PcaNormalResult {
  double leaf_inclination = 0.0;  // deg, 0-90
  Vec3 normal = Vec3::UnitZ();    // unit, sign arbitrary
};

[[nodiscard]] PcaNormalResult angle_pca_normal(const PointCloud& leaf, const Vec3& up,
                                               const PcaNormalOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method angle_pca_normal_method();

}  // namespace tb
