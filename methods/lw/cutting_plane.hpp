// lw.cutting_plane: leaf length and width as the lengths of the leaf's cuts
// by planes through three leaf points (eggplant-lw 2.2, eq. 3-6, Fig. 5b-c,
// Alg. 2: the paper's own method).
//
// For the length, p_lcenter = (p_lstart + p_lend) / 2 (eq. 3) and p_ltarget
// = the leaf point nearest p_lcenter (eq. 4); the plane F_l holds p_lstart,
// p_lend and p_ltarget. The width likewise (eq. 5-6, F_w). Each cut is
// measured as in lw.cross_section: a polyline through the leaf points in a
// thin slab around the plane, from one key point to the other
// (methods/common/slab_polyline.hpp: the paper's neighbour sum, section 3;
// slab, projection and ordering ours).
//
// The paper says the three points "can be guaranteed" not to be collinear
// (2.2). On a curved leaf the chord's midpoint lies off the surface and its
// nearest leaf point p_target lies across from it along the leaf's normal,
// so the plane holds that normal and stands across the leaf: a cut. On a
// flat leaf, or along a straight ruling of a bent one (the width of a leaf
// bent only along its midrib), the midpoint lies on the leaf and p_target
// beside the chord within a point spacing, in the leaf's tangent plane: the
// plane through the three points then tips into the leaf itself and holds
// the whole leaf, not a curve. Where the paper is silent (ours), the cut
// uses instead the plane through the same two key points that holds the
// leaf's normal at p_target (least-variance axis of the points within 5 slab
// half-widths), perpendicular to the leaf (on a flat leaf the cross-section
// plane of eggplant-lw Fig. 5a, the normal being w), and the measurement
// says so in its notes, when
//   - the three points are collinear;
//   - p_target's offset from the chord makes more than max_offset_angle_deg
//     with that normal (it lies beside the chord, not across);
//   - the three-point plane grazes the leaf: its slab holds more than twice
//     the points of the perpendicular plane's, so it runs along the surface
//     over a stretch (a curled real maize leaf).
// The rules need no PCA frame, as the paper's method does not (2.2: "the
// process of coordinate system transformation can be omitted"): on an
// arched strap, whose sagitta exceeds its width, PCA's w is the width
// direction and lw.cross_section fails, while this plane still holds the
// midrib (the frame is still used for automatic key points and the slab's
// point spacing). A kept plane's slab points slide onto it parallel to the
// leaf at p_target (slab_polyline.hpp). The sweep
// (LwCuttingPlane.OffsetAngleSensitivity in tests/methods/lw/cutting_plane_test.cpp,
// 90 crop leaves): every cut within 0.7 % noise-free and 1.2 % at 0.5 mm
// noise with 5 mm bins, whatever the threshold in 15-90 degrees (at 90 the
// grazing rule alone catches the planes in the leaf); lower thresholds only
// replace more of the paper's planes. 30 is the lowest that still catches
// the flat leaves and rulings the offset rule is for, before any cut is
// made.
//
// What it measures: as lw.cross_section, the length of a section through the
// key points along the surface (the arc length of the midrib of a bent leaf,
// not the chord).
//
// Preconditions: as lw.cross_section. Complexity O(n log n).
#pragma once

#include "core/sample.hpp"
#include "methods/common/key_points.hpp"
#include "methods/common/slab_polyline.hpp"
#include "methods/method.hpp"

namespace tb {

// The key-point mode, the slab (methods/common/key_points.hpp,
// slab_polyline.hpp) and the offset rule above.
struct CuttingPlaneOptions : KeyPointOptions, SlabOptions {
  double max_offset_angle_deg = 30.0;  // wider offsets fall back to the plane holding the leaf's normal
  [[nodiscard]] static const OptionTable<CuttingPlaneOptions>& table();
};

// One cut: the plane used and how it was found.
struct CuttingPlaneCut {
  Vec3 target = Vec3::Zero();      // p_target, the leaf point nearest the chord's midpoint (eq. 4, 6)
  Vec3 normal = Vec3::Zero();      // unit normal of the plane used
  Vec3 local_normal = Vec3::Zero();  // unit leaf normal at p_target (local PCA; the PCA w where too few points)
  double offset_angle_deg = 0.0;   // angle between p_target's offset from the chord and local_normal, 0-90
  double plane_angle_deg = 0.0;    // angle of the three-point plane to the leaf plane uov, 0-90 (0 when collinear)
  bool grazing = false;            // the three-point plane's slab held > 2x the perpendicular plane's points
  bool fell_back = false;          // true: the plane holding local_normal was used instead (see above)
  SlabCut cut;
};

struct CuttingPlaneResult {
  double leaf_length = 0.0;      // m, length of the cut by F_l, p_lstart to p_lend
  double leaf_width = 0.0;       // m, length of the cut by F_w, p_wstart to p_wend
  LeafKeyPoints key_points;      // the key points used, and where they came from
  double slab_half_width = 0.0;  // m, used for both cuts
  CuttingPlaneCut length, width;
};

[[nodiscard]] CuttingPlaneResult lw_cutting_plane(const Sample& leaf, const CuttingPlaneOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method lw_cutting_plane_method();

}  // namespace tb
