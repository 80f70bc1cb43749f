// filter.mie: a STAND-IN for lettuce-kinect 2.4.1's "multi-view interference
// elimination" (MIE). The paper gives only its purpose (one leaf seen from
// opposite sides gives two layers of points, because the ToF light is
// refracted, transmitted or reflected inside and among leaves; MIE merges
// them into one) and its key parameter, IterationTimes = 6 ("3 is
// unsatisfactory, 9 unnecessary"). The algorithm below is ours: iterative
// layer collapse.
//
// One iteration, for every point p (all points at once, from the previous
// iteration's positions):
//   1. N = the points strictly within `radius` of p (p included); fewer than
//      min_neighbours: p stays.
//   2. the local plane of N (unweighted PCA): centroid c, normal n; the
//      signed offsets t_j = (x_j - c) . n of the neighbours.
//   3. the best split of the offsets into two layers (1-D two-means: the
//      split that maximises the between-layer variance, searched at the
//      edges of a 256-bin histogram between the extreme offsets, with exact
//      per-bin sums), each layer holding at least min_layer_fraction of N;
//      layer means mu_1 < mu_2, standard deviations s_1, s_2.
//   4. two layers when the separation mu_2 - mu_1 lies in [min_separation,
//      max_separation] and Ashman's D = sqrt(2) (mu_2 - mu_1) /
//      sqrt(s_1^2 + s_2^2) >= bimodality. Then p moves along n by half the
//      separation towards the other layer (mid - mu of its own layer, mid =
//      (mu_1 + mu_2) / 2): the layers meet at their mid-surface and each
//      keeps its own relief (noise is MLS's job, 2.4.1's next step).
// Iterations stop after `iterations` or when no point moved. A clean double
// layer collapses in the first iteration (each point moves by its layer's
// half separation); later ones act where the first move was partial (a
// layer's end, a curved sheet) and the loop ends at the first iteration that
// moves nothing, so IterationTimes = 6 is a cap, not a cost.
//
// Why these thresholds (ours): the best two-means split of one Gaussian
// layer has D = 2.65, of a uniform slab (a curved sheet's offsets within a
// ball) D = 3.46, of a thin cylinder seen across (arcsine offsets: a stem)
// D = 4.13; two layers 4 mm apart with 0.5 mm noise give D = 8; so D >= 5
// separates them. max_separation 8 mm: two leaves farther apart than that
// are two leaves, not one scattered; radius 10 mm (lettuce-kinect's
// MlsRadius) sees both layers of a double layer up to its 8 mm.
// min_layer_fraction 0.2 keeps a few strays or a layer's end from passing
// for a layer.
//
// Preconditions: finite points. Deterministic whatever the threads (each
// point from the previous positions, neighbours in the tree's fixed order).
// Complexity: one k-d tree (MortonPointIndex) per iteration; the first
// iteration tests every point (one radius query and O(k) for k neighbours
// per ball), later ones only the points within radius of a point that moved
// (the others' step is zero again: mie.cpp); an iteration that moves
// nothing ends it.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"

namespace tb {

struct MieOptions {
  int iterations = 6;               // IterationTimes (lettuce-kinect 2.4.1)
  double radius = 0.01;             // m, neighbourhood
  double min_separation = 0.001;    // m, layers closer are one layer
  double max_separation = 0.008;    // m, layers farther apart are two leaves; > min_separation
  double bimodality = 5.0;          // Ashman's D needed
  double min_layer_fraction = 0.2;  // of the neighbours in each layer
  int min_neighbours = 10;          // fewer: the point is not tested
  [[nodiscard]] static const OptionTable<MieOptions>& table();
};

struct MieResult {
  std::vector<Vec3> points;          // moved points, input order
  int iterations_run = 0;            // iterations that moved something, <= options.iterations
  std::vector<std::size_t> moved_per_iteration;
  std::size_t moved_points = 0;      // points that moved at least once
  double max_shift = 0.0;            // m, largest total displacement of a point
};

// Throws tb::Error naming the value on options out of range, an empty cloud
// or non-finite points.
[[nodiscard]] MieResult mie_collapse(std::span<const Vec3> points, const MieOptions& options = {});

// The catalogue entry (methods/stage/catalogue.cpp): the cloud's points move
// (attributes stay with them); no part.
[[nodiscard]] Stage filter_mie_stage();

}  // namespace tb
