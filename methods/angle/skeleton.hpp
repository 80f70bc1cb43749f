// angle.skeleton: the baseline of corn-tof 3.4 (Table 2, "Skeleton"): the
// leaf angle read from a curve skeleton. The paper skeletonised the whole
// plant with Jalba et al. (2013) and measured each leaf's angle on the
// skeleton by hand; neither is reproducible here, so the skeleton and the
// reading are ours, kept simple:
//   1. the leaf's junction: the leaf point nearest the stem axis (the axis
//      as angle.ransac_plane finds it: the centre line L from the part
//      "stem_axis", else from the part "stem");
//   2. geodesic distance from the junction on the symmetrised kNN graph of
//      the leaf points (k = 8; methods/common/graph.hpp), Dijkstra;
//   3. skeleton nodes: centroids of the level sets of that distance, bins
//      of width `bin` (0.005 m), in order of distance (a curve from the
//      junction to the tip; points the junction cannot reach are ignored);
//   4. the skeleton's initial direction: the PCA line of the nodes within
//      initial_length (0.05 m, the radius angle.ransac_plane uses) of the
//      junction, oriented away from it;
//   leaf_angle = the angle between that direction and the stem axis, 0-90
//   degrees (for a flat leaf whose cross direction is perpendicular to the
//   axis, the angle between the leaf plane and the axis).
// The paper's skeleton bends toward the leaves at the junctions and
// underestimated the angle (its 3.6); ours reads the midrib's chord over
// the first 5 cm, which on a leaf that arches away from the stem is
// steeper than the plane near the stem is.
//
// Preconditions: a stem centre line or at least 3 stem points, at least 2
// skeleton nodes within initial_length. Throws tb::Error naming the value
// otherwise. Deterministic. Cost O(n log n).
#pragma once

#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "methods/common/line.hpp"
#include "methods/common/stem_axis.hpp"
#include "methods/method.hpp"

namespace tb {

struct SkeletonAngleOptions : StemAxisOptions {  // the stem axis as angle.ransac_plane finds it
  int neighbours = 8;            // k of the kNN graph (ours)
  double bin = 0.005;            // m, width of the geodesic level sets (ours)
  double initial_length = 0.05;  // m, skeleton length for the initial direction (ours)
  [[nodiscard]] static const OptionTable<SkeletonAngleOptions>& table();
};

struct SkeletonAngleResult {
  double leaf_angle = 0.0;           // deg, 0-90
  Vec3 direction = Vec3::UnitX();    // initial skeleton direction, unit, away from the junction
  Vec3 junction = Vec3::Zero();
  std::vector<Vec3> nodes;           // the skeleton, junction to tip
  Line3 axis;
};

[[nodiscard]] SkeletonAngleResult angle_skeleton(std::span<const Vec3> leaf, const Line3& axis,
                                                 const SkeletonAngleOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method angle_skeleton_method();

}  // namespace tb
