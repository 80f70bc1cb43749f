// seg.stem_ellipse: corn-kinect's stem segmentation ("(1) Ellipse fitting
// of corn stalk", Fig. 7(b)). After the direct filter has left the plant
// with its stalk along z, the stalk's cross-section is fitted with the
// paper's six-point least-squares conics (the best of disjoint six-point
// groups by the number of "standard points" within a distance;
// ransac_ellipse_2d of stem.ransac_ellipse), and "the point cloud of the
// corn plant inside the ellipse is extracted": the points whose (x, y) lie
// inside the ellipse become the part "stem" (kPartStem), at every height,
// and the cloud keeps the rest for the region growing into leaves.
//
// Where the paper is silent (ours):
//   the cross-section: the points within section_half_thickness (0.005 m)
//       of section_height (0.02 m) above the plant's lowest point, as
//       stem.ransac_ellipse takes it, and within section_radius (0.05 m)
//       of the z axis (the paper first moves the stalk onto the z axis;
//       the limit keeps drooping leaf tips at that height out of the fit;
//       0 = no limit);
//   inside: within the ellipse grown by inlier_distance on both semi-axes
//       (a stalk surface point lies up to that far outside the fit);
//   the fit's options (inlier distance 0.002 m, at most 2000 groups, no
//       refit) are stem.ransac_ellipse's.
//
// Preconditions: z up; at least 6 section points. Throws tb::Error naming
// the value otherwise. Deterministic given the seed. Complexity
// O(min(n_s / 6, max_fits) n_s) for n_s section points, plus O(n).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"
#include "methods/stem/ransac_ellipse.hpp"

namespace tb {

// stem.ransac_ellipse's section and fit options (one declaration, its
// table included), with the section kept within 0.05 m of the stalk's line
// (ours: corn-kinect moves the stalk onto z; keeps drooping leaf tips out
// of the fit). The stem is the fitted ellipse grown by inlier_distance.
struct StemEllipseOptions : StalkEllipseOptions {
  StemEllipseOptions() { section_radius = 0.05; }
  [[nodiscard]] static const OptionTable<StemEllipseOptions>& table();
  [[nodiscard]] RansacEllipseOptions fit() const {
    RansacEllipseOptions f;
    static_cast<StalkEllipseOptions&>(f) = *this;
    return f;
  }
};

struct StemEllipseSegmentation {
  RansacEllipseResult fit;           // the stalk ellipse (full axes) and its section
  std::vector<std::size_t> stem;     // indices into the plant inside the grown ellipse, ascending
  std::vector<std::size_t> rest;     // the others, ascending
};

[[nodiscard]] StemEllipseSegmentation stem_ellipse_segmentation(std::span<const Vec3> plant,
                                                                const StemEllipseOptions& options, std::uint64_t seed);

// The catalogue entry (methods/stage/catalogue.cpp).
[[nodiscard]] Stage seg_stem_ellipse_stage();

}  // namespace tb
