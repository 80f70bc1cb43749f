// The length of a leaf's cut by a plane, measured on points: the curve that
// lw.cross_section and lw.cutting_plane (eggplant-lw 2.2, Fig. 5, Alg. 2)
// read the leaf length and width from.
//
// eggplant-lw cuts the leaf model with a plane through two key points and
// takes "the point on the intersection line" (2.2); "for the key point set
// of cutting plane p_k, it needs to be connected and measured between two
// adjacent points p_ki and p_k(i+1) by spatial distance" (3). A point cloud
// has no points exactly on a plane, so the intersection points are, here,
// the leaf points in a thin slab around the plane (ours; the paper prints no
// slab), between the two key points along their chord, each moved onto the
// plane (ours: the intersection points lie in the plane; without the move
// every step picks up the slab's lateral scatter, up to twice the
// half-width, and the length grows with the slab), ordered by their
// projection on the chord (ours; the paper does not say how it orders
// them), kept where they continue the cut from the last point kept (ours:
// a step across the chord of at most 4 half-widths plus twice the step
// along it, so that another branch of the intersection folding back into
// the chord's range, a curled leaf's other part, is not threaded in; it
// leaves out no point of a noise-free synthetic leaf, at most one per cut
// at 0.5 mm noise, and takes a real curled maize leaf's width from 3.2 m
// to 0.85 m), and joined into a polyline start
// -> points -> end whose length is the sum of the distances between
// neighbours (the paper's rule).
//
// The move onto the plane: with a leaf normal m given (lw.cross_section:
// the PCA w; lw.cutting_plane: the leaf's normal where its plane cuts),
// each point slides perpendicular to m, along the part of the plane's
// normal that is perpendicular to m, to where a leaf locally perpendicular
// to m would cross the plane; without one, orthogonal projection. The two
// agree for a plane holding m (every lw.cross_section plane); for a plane
// at angle phi to the leaf, orthogonal projection would leave a flat
// leaf's slab points up to h / tan(phi) off the cut, the slide none.
//
// Noise zigzag: on a noisy cloud neighbours differ by the noise across the
// surface as well as by their step along it, so the neighbour sum grows with
// noise (measured in tests/methods/common/slab_polyline_test.cpp). The option
// bin_width (ours, off by default so that the default is the paper's
// method) replaces the points of each bin of that width along the chord by
// their mean before summing.
//
// Complexity: O(n) to select the slab, O(k log k) to order its k points.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "methods/common/pca.hpp"
#include "methods/options.hpp"

namespace tb {

struct SlabPolylineOptions {
  double half_width = 0.0;       // m, > 0: points within this distance of the plane are cut points
  double bin_width = 0.0;        // m, >= 0: 0 = every cut point a vertex (eggplant-lw 3); > 0 = mean per bin (ours)
  bool project_to_plane = true;  // cut points moved onto the plane before summing (ours, see above)
  Vec3 leaf_normal = Vec3::Zero();  // the leaf's normal to slide across; zero = orthogonal projection
};

struct SlabCut {
  double length = 0.0;          // m, polyline length from start to end
  std::size_t slab_points = 0;  // leaf points in the slab strictly between the ends along the chord
  std::size_t branch_points = 0;  // of those, left out as not continuing the cut (see above)
  std::vector<Vec3> polyline;   // start, the ordered cut points (or bin means), end
};

// Cuts `points` with the plane through `start` and `end` whose normal is
// `plane_normal` (need not be unit; must be perpendicular to end - start up
// to rounding, since the plane has to contain both ends: the component along
// the chord is removed). `method` and `what` ("length", "width") prefix
// error messages. Throws tb::Error when the ends coincide, the normal is
// zero or parallel to the chord, the half-width is not > 0, or no leaf point
// lies in the slab between the ends, or the plane is parallel to the leaf
// plane (with a leaf normal given).
[[nodiscard]] SlabCut slab_polyline(std::span<const Vec3> points, const Vec3& start, const Vec3& end,
                                    const Vec3& plane_normal, const SlabPolylineOptions& options,
                                    const std::string& method, const std::string& what);

// How many of `points` slab_polyline would cut with the same plane and
// half-width (within half_width of the plane, strictly between the ends
// along the chord). O(n). Precondition: start != end, normal across the
// chord.
[[nodiscard]] std::size_t slab_count(std::span<const Vec3> points, const Vec3& start, const Vec3& end,
                                     const Vec3& plane_normal, double half_width);

// Median distance from a point to its nearest distinct neighbour, over a
// fixed strided subset of at most 2048 points (deterministic), m: the scale
// the default slab half-width is a multiple of (ours). Neighbours are found
// in a uniform grid over the PCA (u, v) plane of `frame` with cells of about
// two mean spacings, filled only around the queries (two or three
// sequential passes, O(n)); distances are 3-D. Throws tb::Error (naming
// `method`) when no point has a distinct neighbour within 32 mean spacings.
[[nodiscard]] double median_neighbour_spacing(std::span<const Vec3> points, const PcaFrame& frame,
                                              const std::string& method);

// The slab half-width a method uses, m: `fixed` when > 0, else `spacings` ×
// median_neighbour_spacing (ours: the slab then holds about the same number
// of points per unit length whatever the scanner's density).
[[nodiscard]] double slab_half_width(std::span<const Vec3> points, const PcaFrame& frame, double fixed,
                                     double spacings, const std::string& method);

// The slab options of lw.cross_section and lw.cutting_plane, declared once
// for both: their options structs derive from it.
struct SlabOptions {
  double slab_half_width = 0.0;  // m; 0 = slab_spacings x the median point spacing
  double slab_spacings = 1.0;
  double bin_width = 0.0;        // m; 0 = the paper's neighbour sum
  bool project_to_plane = true;
  [[nodiscard]] static const OptionTable<SlabOptions>& table();
};

}  // namespace tb
