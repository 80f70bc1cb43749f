// filter.voxel (corn-kinect 2.(2), "bounding box method", spacing 0.0078).
// PCL's VoxelGrid: a grid of cubes of edge `spacing` anchored at the origin
// of the sample's frame (voxel of x is floor(x / spacing)), one output point
// per occupied voxel at the centroid of its points, voxels in PCL's output
// order (z slowest, then y, then x). Ours: what the other attributes become:
// colour = mean per channel, rounded; normal = mean, renormalised (a zero
// mean keeps the normal of the voxel's first point); label = the most
// frequent, ties to the smaller label. PCL's int32 voxel-index overflow (it
// refuses small spacings on large extents) does not exist here: keys are
// 64-bit (up to 1.8e19 voxels in the cloud's box). The merged points leave
// nothing to put in a part; report values say how many went in.
//
// Throws tb::Error naming the value on a spacing out of range or too small
// for the cloud's extent, an empty cloud or non-finite points.
// Deterministic. O(n + v log v) for v occupied voxels (one hashed pass over
// the points, one sort of the occupied voxels' keys).
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"

namespace tb {

struct VoxelFilterOptions {
  double spacing = 0.0078;  // m, voxel edge (corn-kinect, "simplification spacing is 0.0078")
  [[nodiscard]] static const OptionTable<VoxelFilterOptions>& table();
};

struct VoxelResult {
  PointCloud cloud;                   // one point per occupied voxel, PCL's order
  std::vector<std::size_t> voxel_of;  // per input point: its output point
  std::vector<std::size_t> counts;    // per output point: input points merged
};
[[nodiscard]] VoxelResult voxel_filter(const PointCloud& cloud, double spacing);

// The catalogue entry (methods/stage/catalogue.cpp).
[[nodiscard]] Stage filter_voxel_stage();

}  // namespace tb
