// lw.pca_box: leaf length and width as the sides of the PCA-aligned bounding
// box of the leaf points (mvs-ornamentals II-G-2, Fig. 8, eq. 5-6).
//
// The leaf is rotated into its PCA frame (first axis = length direction,
// second = width direction, third = normal); the box is bounded by the least
// and greatest coordinate along each axis; leaf_length is the side along the
// first axis, leaf_width the side along the second.
//
// What it measures: the extent of the leaf *as it lies in space*. On a flat
// leaf that is the flattened length and width (the trait definitions); on a
// leaf bent along its midrib it is the chord, shorter than the length along
// the surface; the paper says so for maize (Sec. V). On a nearly round leaf
// (first two PCA variances equal) the axes, and so the split into length
// and width, are ill-defined; the paper's leaves are elongated.
//
// Preconditions: at least 3 points, not all coincident, not collinear.
#pragma once

#include "core/sample.hpp"
#include "methods/method.hpp"

namespace tb {

using PcaBoxOptions = NoOptions;  // the paper's method has no parameters

struct PcaBoxResult {
  double leaf_length = 0.0;  // m, box side along the first principal axis
  double leaf_width = 0.0;   // m, box side along the second principal axis
  double thickness = 0.0;    // m, box side along the normal (noise + curvature)
};

[[nodiscard]] PcaBoxResult lw_pca_box(const PointCloud& leaf, const PcaBoxOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method lw_pca_box_method();

}  // namespace tb
