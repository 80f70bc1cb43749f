// lw.cross_section: leaf length and width as the lengths of the leaf's cuts
// by two planes perpendicular to the leaf plane (eggplant-lw 2.2, Fig. 5a:
// "the length plane and width plane are perpendicular to the uov plane").
//
// In the PCA frame (u, v, w) of the leaf (eggplant-lw 2.1, Alg. 1) the
// length plane holds the length key points p_lstart, p_lend and the
// thickness axis w; the width plane holds p_wstart, p_wend and w. Each
// plane's cut is measured as a polyline through the leaf points in a thin
// slab around it, from one key point to the other (methods/common/
// slab_polyline.hpp: the paper's sum of distances between neighbouring
// intersection points; slab, projection and ordering ours).
//
// What it measures: the length of the leaf's section through the key points,
// along the surface. On a flat leaf that is the straight distance between
// them; on a leaf bent along its midrib (midrib in a plane holding w) it is
// the midrib's arc length, the leaf_length truth, where lw.chord and
// lw.pca_box give the chord. A cut off the midrib (twist, a midrib not in one
// plane) measures that cut, not the midrib. The method trusts the PCA frame
// (eggplant-lw: "u is the axis of leaf length, v ... width, w ...
// thickness"): on a strap arched so that its sagitta exceeds its width, w
// is the width direction, the length plane misses the arch between its ends
// and the method fails (no cut points) or returns about the chord; crop
// maize leaves do this (tests/methods/lw/cutting_plane_test.cpp,
// LwCuttingPlane.ArchedStrapKeepsTheMidribWhereThePcaFrameFails), and
// lw.cutting_plane, which needs no frame, does not.
//
// Key points: from the sample where it has them (option
// use_sample_key_points; eggplant-lw picked p_lstart by hand),
// else the paper's automatic rule (methods/common/key_points.hpp).
//
// Preconditions: at least 3 points, not all coincident, not collinear; the
// key points of each trait distinct, their chord not along w, and leaf
// points in each slab. Complexity O(n log n).
#pragma once

#include "core/sample.hpp"
#include "methods/common/key_points.hpp"
#include "methods/common/slab_polyline.hpp"
#include "methods/method.hpp"

namespace tb {

// The key-point mode and the slab (methods/common/key_points.hpp,
// slab_polyline.hpp).
struct CrossSectionOptions : KeyPointOptions, SlabOptions {
  [[nodiscard]] static const OptionTable<CrossSectionOptions>& table();
};

struct CrossSectionResult {
  double leaf_length = 0.0;      // m, length of the cut by the length plane, p_lstart to p_lend
  double leaf_width = 0.0;       // m, length of the cut by the width plane, p_wstart to p_wend
  LeafKeyPoints key_points;      // the key points used, and where they came from
  double slab_half_width = 0.0;  // m, used for both cuts
  Vec3 length_normal = Vec3::Zero(), width_normal = Vec3::Zero();  // unit plane normals
  SlabCut length_cut, width_cut;
};

[[nodiscard]] CrossSectionResult lw_cross_section(const Sample& leaf, const CrossSectionOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method lw_cross_section_method();

}  // namespace tb
