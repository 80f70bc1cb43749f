// seg.corn_leaf_cut: corn-tof's leaf segmentation (Chaivivatrakul et al.
// 2014, 2.3-2.3.3, Alg. 2; parameters 3.3). The stem is found first by
// stem.slice_ellipse (2.2: ellipse e3 along the centre line L up to the
// stem top (x_t, y_t)). Then, in the vertical plane in which the plant is
// widest (the paper's x-y plane, its y vertical: young maize leaves are
// distichous; the paper's "search for a rotation under which the x data
// have the widest extent", here over 1-degree steps of azimuth):
//   2.3.1  the plant is projected and rasterised at t_q; the pixels of the
//          bounding box of the stem cylinder's projection are removed (I3);
//   2.3.2  closing with the disk d2, then opening with the disk d3 (I4),
//          which leaves the leaves along the stem as separate components
//          and a clump of merged leaves at the top;
//   2.3.3  Alg. 2: the components sorted by their lowest pixel, the
//          top-most one (highest lowest pixel) is popped; its contour's
//          upward-facing points of concavity (convexity defects whose hull
//          chord lies above them), sorted clockwise about (x_t, y_t), are
//          cut in turn: a black line from the concavity q to (x_t, y_t) when
//          q is above the stem top, else a horizontal line to x = x_t; when
//          that splits the component, the part farther from (x_t, y_t) is a
//          leaf and the nearer one is cut on; the rest is a leaf too.
//   Reprojection to 3-D: a point belongs to the leaf whose pixels it falls on.
//   2.3.3  Alg. 3, the second pass: for the two top-most leaves (the last
//          two Alg. 2 produced, P_Nl and P_Nl-1), first with P_a = P_Nl and
//          P_b = P_Nl-1, then the other way round: P_a is projected onto the
//          vertical plane across the widest direction (the paper's y-z
//          plane), rasterised at t_q and closed with d; at each upward
//          concavity of its contour it is cut toward the stem top as in
//          Alg. 2, and the points of the piece nearer the stem top (P_c) move
//          from P_a to P_b (corn_leaf_second_pass).
// Outputs the predicted leaves as parts "leaf_001".. (numbered from the
// bottom by their lowest point) and the stem points as part "stem"
// (methods/stage.hpp), subsets of the cloud with every attribute (true
// labels included), and the slice-ellipse centres of L as part
// "stem_axis" (the leaf angle methods' stem axis); the cloud itself is left
// as it is.
// Defaults are the paper's (3.3): t_q = 0.1 mm, d2 = d3 = disks of radius
// 20 px.
//
// Where the paper is silent (ours):
//   the stem points: those inside e3 scaled by stem_margin (1.5) about L,
//       between the stem's bottom and top slices (the paper's cylinder P6
//       is a generated mesh, not a selection);
//   cut lines cut_thickness (3) px wide (a one-pixel line leaks across an
//       8-connected diagonal); components below min_component (250 px, the
//       t_c of 2.2.3) are noise; defects shallower than min_defect_depth
//       (20 px, the closing radius) are outline noise, not concavities;
//   a cut that does not split the component is skipped; with more than two
//       pieces the two largest are the halves and the rest dropped;
//   the remainder after the last cut is a leaf (Alg. 2 as printed never
//       pushes it);
//   points on no leaf pixel (removed by the opening, the cut lines or the
//       stem box) join the nearest leaf pixel within assign_distance
//       (0.005 m), else stay unassigned (counted in the report);
//   Alg. 3: after a cut, the farther piece is cut on at the next
//       concavity (the printed loop leaves o0 as it was; the concavities
//       were found on the whole contour); the disk d is d2; points of P_a on
//       no piece (the cut line) stay in P_a; the pass runs on the leaves
//       after the reprojection and the nearest-pixel assignment; the two
//       top-most leaves are the remainder of the top clump and the last
//       piece cut off it (or the component below when nothing was cut).
//
// Preconditions: z up; the cloud is the plant (pot and soil removed).
// Throws tb::Error naming the value otherwise. Deterministic. Complexity:
// the slice rasters of stem.slice_ellipse plus one raster of the plant's
// side view at t_q (a 0.4 x 0.5 m plant: 20 Mpx).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"
#include "methods/stem/slice_ellipse.hpp"

namespace tb {

struct CornLeafCutOptions {
  double pixel = 0.0001;           // t_q, m
  int closing_radius = 20;         // d2, px
  int opening_radius = 20;         // d3, px
  int min_component = 250;         // px
  int min_defect_depth = 20;       // px
  int cut_thickness = 3;           // px
  double stem_margin = 1.5;        // e3 scale for the stem points
  double assign_distance = 0.005;  // m
  bool second_pass = true;         // Alg. 3
  double max_image_pixels = 4e8;
  [[nodiscard]] static const OptionTable<CornLeafCutOptions>& table();
};

struct CornLeafCut {
  std::vector<std::vector<std::size_t>> leaves;  // indices into the plant, each ascending; bottom to top
  std::vector<std::size_t> stem;                 // indices into the plant, ascending
  std::size_t unassigned = 0;                    // points in neither
  SliceEllipseStem stem_model;                   // stem.slice_ellipse's result
  Vec3 view_axis = Vec3::UnitX();                // horizontal direction of the image's x (widest extent)
  std::size_t components = 0;                    // components of I4 (2.3.2)
  std::size_t concavities = 0;                   // upward concavities of the top component
  std::size_t cuts = 0;                          // cuts that split it
  std::size_t moved_points = 0;                  // points moved by Alg. 3 (both directions)
};

[[nodiscard]] CornLeafCut corn_leaf_cut(std::span<const Vec3> plant, const CornLeafCutOptions& options = {},
                                        const SliceEllipseOptions& stem_options = {});

// One direction of Alg. 3: points of leaf `a` (indices into `plant`) in
// the pieces of a's projection (coordinates p . across, z) nearer
// `stem_top` at each upward concavity move to `b` (kept ascending). Returns
// the points moved.
std::size_t corn_leaf_second_pass(std::span<const Vec3> plant, std::vector<std::size_t>& a, std::vector<std::size_t>& b,
                                  const Vec3& across, const Vec3& stem_top, const CornLeafCutOptions& options = {});

// The catalogue entry (methods/stage/catalogue.cpp).
[[nodiscard]] Stage seg_corn_leaf_cut_stage();

}  // namespace tb
