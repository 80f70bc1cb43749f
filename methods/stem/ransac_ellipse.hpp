// stem.ransac_ellipse: corn-kinect's stalk ellipse ("Ellipse fitting of corn
// stalk" and "Measurement of corn stalk", eq. 1-2). Six points of the
// stalk's cross-section are taken, the conic A x² + B xy + C y² + D x + E y
// + 1 = 0 fitted to them by least squares, the points within a distance of
// that ellipse counted ("standard points"); this repeats "until the
// remaining point cloud is less than six", i.e. over disjoint groups of six
// drawn without replacement, and the fit with the most standard points is
// kept. Its centre (eq. 1) and semi-axes (eq. 2) are
//
//   X = (BE - 2CD) / (4AC - B²),   Y = (BD - 2AE) / (4AC - B²)
//   L, S = sqrt( 2 (A X² + C Y² + B X Y - 1) / (A + C ∓ sqrt((A - C)² + B²)) )
//
// and stem_major_axis = 2L, stem_minor_axis = 2S (full axes). The printed
// eq. 1-2 lost their squares and the square roots of L and S in the source
// text; the forms above are the standard ones that the surviving symbols
// match (the paper's L pairs "+" with the long axis, which holds when the
// origin lies inside the ellipse, A, C < 0; we compute both and call the
// larger L).
//
// Where the paper is silent (ours):
//   the cross-section: the points of the stem part (kPartStem) when the
//       sample has one, else of the cloud, with |z - (z_base +
//       section_height)| <= section_half_thickness, z_base the lowest of
//       those points; section_height = 0.02 m is where the synthetic truth
//       puts the caliper (PlantSpec::stem_axes_height); with section_radius
//       > 0 (default 0: all) only the points that close to the z axis;
//   coordinates centred on the section's centroid before fitting (the
//       conic's "+ 1" normalisation then never meets a conic through the
//       origin, and the origin lies inside the stalk);
//   distance of a point to an ellipse: along the ray from the ellipse's
//       centre, |p - c| |1 - 1/k| with k² = u²/L² + v²/S² in the ellipse's
//       frame (exact for a circle, within a few % of the normal distance at
//       the stalks' axis ratios);
//   inlier distance 0.002 m (about the Kinect's depth noise at 1 m);
//   max_fits caps the number of six-point groups (the paper's full pass is
//       n / 6 fits of n points each: O(n²));
//   refine = false: the kept fit is the paper's six-point fit; true refits
//       the conic to all its standard points by least squares.
//   Groups whose conic is not an ellipse (B² - 4AC >= 0) are skipped.
//
// Preconditions: z up; at least 6 section points not all on one conic
// degenerate case. Throws tb::Error naming the value otherwise.
// Deterministic given the seed. Cost O(min(n/6, max_fits) n).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "methods/common/ellipse.hpp"
#include "methods/method.hpp"

namespace tb {

// The stalk section and its six-point fits: the options stem.ransac_ellipse
// shares with seg.stem_ellipse, which grows the same ellipse into the stem
// (a base of both options structs, the table include()d). All ours.
struct StalkEllipseOptions {
  double section_height = 0.02;           // m above the lowest point (the truth's caliper height)
  double section_half_thickness = 0.005;  // m
  double inlier_distance = 0.002;         // m (corn-kinect: "the set threshold")
  int max_fits = 2000;                    // six-point groups
  double section_radius = 0.0;            // m, 0 = all
  [[nodiscard]] static const OptionTable<StalkEllipseOptions>& table();
};

struct RansacEllipseOptions : StalkEllipseOptions {
  bool refine = false;  // refit to the inliers of the best group (ours)
  [[nodiscard]] static const OptionTable<RansacEllipseOptions>& table();
};

struct RansacEllipseResult {
  Ellipse2 ellipse;             // in (x, y), full axes
  double conic[5] = {0, 0, 0, 0, 0};  // A..E of the kept fit, in centred coordinates
  std::size_t section_points = 0;
  std::size_t inliers = 0;      // standard points of the kept fit
  std::size_t fits = 0;         // six-point groups tried
  double section_z = 0.0;       // m
};

// The stalk's cross-section: the (x, y) of the points within
// section_half_thickness of section_height above the lowest point (and
// within section_radius of the z axis when it is > 0), at height z.
// Throws tb::Error naming `who` with fewer than 6 such points.
struct StalkSection {
  std::vector<Eigen::Vector2d> xy;
  double z = 0.0;  // m
};
[[nodiscard]] StalkSection stalk_section(std::span<const Vec3> points, const StalkEllipseOptions& options,
                                         const char* who);

// The ellipse of 2-D points (the cross-section), seeded. Its messages name
// stem.ransac_ellipse (seg.stem_ellipse fits with it too).
[[nodiscard]] RansacEllipseResult ransac_ellipse_2d(std::span<const Eigen::Vector2d> section,
                                                    const RansacEllipseOptions& options, std::uint64_t seed);
// The section of `stem` (see above), then ransac_ellipse_2d.
[[nodiscard]] RansacEllipseResult stem_ransac_ellipse(std::span<const Vec3> stem, const RansacEllipseOptions& options,
                                                      std::uint64_t seed);

// Conic A x² + B xy + C y² + D x + E y + 1 = 0 -> centre and axes by eq. 1-2;
// false when the conic is not a real ellipse.
[[nodiscard]] bool conic_ellipse(const double conic[5], Ellipse2& ellipse);

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method stem_ransac_ellipse_method();

}  // namespace tb
