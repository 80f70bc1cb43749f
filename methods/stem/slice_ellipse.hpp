// stem.slice_ellipse: corn-tof's stem model (Chaivivatrakul et al. 2014,
// 2.2, Alg. 1; parameters 3.2). The plant is cut into N_s horizontal slices
// (the paper's y is vertical; here z is up, so slices are along z and each
// is projected onto the x-y plane). Per slice s, the points with
// |z - (z_min + s (z_max - z_min) / N_s)| <= r are rasterised at pixel size
// t_q (2.2.1), closed with a disk d1 (2.2.2), the connected components of
// at least t_c pixels kept and their outer contours traced (2.2.3), and an
// ellipse fitted to each contour by least squares (2.2.4, OpenCV's
// fitEllipse as in the paper's Table A.4). Two ellipses A, B of different
// slices overlap when |A n B| / |A| >= t_k and |A n B| / |B| >= t_k; the
// largest set {e} u {ellipses overlapping e} over all e is the linkage set
// E2, sorted by slice (2.2.5). The two bottom-most ellipses e1, e2 of E2 are
// sampled and one ellipse e3 fitted to both samples (2.2.6): its axes are
// the stem's major and minor axes (2.4.1, h1 and h2; full axes). Alg. 1
// (VERTICAL-STEM-CENTER) then walks E2 from the top down to the first
// ellipse of area >= t_m |e3| (the merged leaves above the stem top) and on
// down to the first of area <= t_n |e3| (`stop`); the least-squares line
// through the centres of e1 .. e_stop is the stem centre line L, and the
// centre of e_stop the stem top (the paper's (x_t, y_t), used by leaf
// cutting, 2.3.3).
//
// The defaults are the paper's (3.2), bottom_area_ratio and max_image_pixels
// aside (ours).
//
// Where the paper is silent (ours):
//   component size t_c counts the pixels of the closed component (the
//       paper: "containing at least t_c points", |o| its area);
//   pixel (i, j) stands for the point (x_0 + (i + 0.5) t_q, ...);
//   |A n B| by a 64 x 64 midpoint grid over the two ellipses' boxes;
//   ties between linkage sets of equal size: the first ellipse in (slice,
//       contour) order;
//   SAMPLE(e): 180 points evenly spaced in the ellipse's parameter;
//   no ellipse reaching t_m |e3|: stop = the top of E2 (the stem runs
//       through the whole linkage set); a linkage set of one ellipse: e3 is
//       that ellipse and L is vertical through its centre;
//   the plant's points are the sample's cloud, pot and soil removed
//       (the paper's P5 is the filtered plant);
//   bottom_area_ratio > 0 (off by default) skips bottom-most linked
//       ellipses larger than that many times the linkage set's median
//       area before taking e1, e2: the paper saw its minor axis 47 % high
//       on plant #4 because those ellipses lay "very close to the first
//       leaf" (3.6); on synthetic V3 maize, whose lowest blade reaches the
//       soil, the paper's rule is off by a factor of 2-4 and the ratio 2
//       brings it within the taper between base and 2 cm.
//
// Preconditions: z up; at least 5 points; some slice with a component of
// t_c pixels. Throws tb::Error naming the value otherwise. Deterministic.
// Cost: one raster per slice, each the size of the slice's bounding box at
// t_q (a 0.4 m wide plant at 0.1 mm: 16 Mpx).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "methods/common/ellipse.hpp"
#include "methods/common/line.hpp"
#include "methods/method.hpp"

namespace tb {

struct SliceEllipseOptions {
  int slices = 50;                // N_s
  double half_thickness = 0.002;  // r, m
  double pixel = 0.0001;          // t_q, m
  int closing_radius = 20;        // d1, px
  int min_component = 250;        // t_c, px
  double link_overlap = 0.2;      // t_k
  double large_area = 4.0;        // t_m, x area of e3
  double small_area = 3.0;        // t_n, x area of e3; at most t_m
  double max_image_pixels = 2e8;  // px (ours)
  double bottom_area_ratio = 0.0; // x the linkage set's median area; 0 = the paper's two bottom-most (ours)
  [[nodiscard]] static const OptionTable<SliceEllipseOptions>& table();
};

struct SliceEllipse {
  int slice = 0;        // s
  double z = 0.0;       // m, centre height of the slice
  Ellipse2 ellipse;     // in (x, y)
};

struct SliceEllipseStem {
  Ellipse2 e3;                           // the stem cross-section (full axes)
  std::vector<SliceEllipse> all;         // E_{s,1} of every slice, by slice
  std::vector<SliceEllipse> linkage;     // E2, bottom to top
  std::size_t e1 = 0;                    // index into linkage of e1 (0 unless bottom_area_ratio skipped)
  std::size_t stop = 0;                  // index into linkage of e_stop (Alg. 1)
  std::vector<Vec3> centres;             // centres of e1 .. e_stop, bottom to top (L's fit points)
  Line3 axis;                            // L, direction up
  Vec3 bottom = Vec3::Zero();            // centre of e1 (on L's slice height)
  Vec3 top = Vec3::Zero();               // centre of e_stop: the stem top (x_t, y_t)
  double z_min = 0.0, z_max = 0.0;       // m, the plant's z range that was sliced
};

[[nodiscard]] SliceEllipseStem stem_slice_ellipse(std::span<const Vec3> plant, const SliceEllipseOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method stem_slice_ellipse_method();

}  // namespace tb
