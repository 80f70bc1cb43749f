// volume.convex_hull: the volume of the convex hull of a plant's points
// (CGAL convex_hull_3, exact predicates; the volume by the divergence
// theorem over the hull's triangles). Not in the five papers: a common
// baseline for canopy volume, and by construction the definition our
// volume_envelope truth uses (synthetic/plant_truth.hpp: hull of blades,
// petioles and stem above the soil).
//
// Trait: volume_envelope: the space the canopy encloses, here taken as
// convex. It fills every concavity (the bowl of a lettuce rosette, the air
// around a maize plant's arching blades), so it bounds every tighter
// envelope from above, and one outlier far from the plant inflates it
// without limit. It says nothing about tissue.
//
// Accuracy (tests/methods/volume/convex_hull_test.cpp): exact (1e-12) on
// a cube whose corners are among the samples and on a prism whose rim
// points are given; surface samples fall short as an inscribed polyhedron
// must: a cylinder -0.45 % at 1e3 points, -0.0009 % at 1e5; a sphere
// through n evenly spread points 1.07 sqrt(3) pi / n. Equal to qhull's
// (PCL ConvexHull) volume to 1e-8. A synthetic lettuce's samples (1 per
// mm²) give 99.4 % of its volume_envelope: surface samples lie inside the
// true hull, so the method can only fall short, by the extremes missed.
//
// Cost: O(n log n) (CGAL's hull), plus an exact sum over the hull's faces
// (tests/bench/plant_area_bench.cpp compares it with qhull through PCL).
//
// Preconditions: at least 4 points, not coplanar.
#pragma once

#include <cstddef>
#include <span>

#include "core/geometry.hpp"
#include "methods/common/plant_point_selection.hpp"
#include "methods/method.hpp"

namespace tb {

// The hull has no parameters: only which points of a labelled cloud.
using ConvexHullOptions = PlantPointOptions;

struct ConvexHullResult {
  double volume = 0.0;           // m³
  std::size_t hull_vertices = 0;
  std::size_t hull_faces = 0;    // triangles
};

// Throws tb::Error on fewer than 4 points, a non-finite point or coplanar
// points. Measures `points` as given (blades_only is the catalogue entry's
// choice of points from a labelled cloud).
[[nodiscard]] ConvexHullResult volume_convex_hull(std::span<const Vec3> points, const ConvexHullOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method volume_convex_hull_method();

}  // namespace tb
