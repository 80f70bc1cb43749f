// seg.pot_cone: lettuce-kinect's segmentation by the pot's shape (2.5,
// eq. 3-7, Figure 6). The pot is a truncated cone standing on the turntable
// (z = 0, z up). From the non-plant points two horizontal samples are taken,
// C1 with |z - z1| <= dz and C2 with |z - z2| <= dz; a circle is fitted by
// least squares to the (x, y) of each, giving radii r1, r2 and 3-D centres
// O1, O2 (circle centre, mean z of the sample). The cone through both
// circles has its apex at (eq. 3)
//
//   F = (O1 - O2) r2 / (r2 - r1) + O2.
//
// An adjusted cone, the original shrunk by eta about its axis, keeps the
// points near the pot's wall out. On the datum plane S_m, 1 m above F, it
// has radius (eq. 4) r'_m = eta r1 / (z_O1 - z_F); a point Q projects onto
// S_m from F as (eq. 5) p(Q) = F_xy + (Q_xy - F_xy) / (z_Q - z_F), and the
// section's centre is O_m = p(O1). Then (eq. 6-7)
//
//   soil          C_S   = { Q in non-plant : |p(Q) - O_m| < r'_m, z_Q in [zs1, zs2] }
//   in-pot plant  C_IPP = { Q in plant     : |p(Q) - O_m| < r'_m, z_Q in [zp1, zp2] }
//
// Defaults are the paper's (2.5): z1 = 0.035 m, z2 = 0.095 m, dz = 0.006 m,
// eta = 0.9, [zs1, zs2] = [0.11, 0.168] m, [zp1, zp2] = [0.12, 1] m. The
// paper's plant cloud is the denoised plant (2.4.1); here it is whatever
// plant cloud the caller gives.
//
// Where the paper is silent (ours):
//   circle fit: "least square method (in 2D space)" read as the geometric
//       fit (sum of squared distances to the circle), by Gauss-Newton from
//       the algebraic (Kasa) fit. On points of a cone band the geometric
//       radius is the mean radius, which a cone's linear radius puts exactly
//       at the band's mean z; the algebraic fit would give the RMS radius.
//   trimming: outlier_trim > 0 refits after dropping points farther from
//       the circle than outlier_trim robust standard deviations (1.4826 x
//       the median absolute residual, at least 1 mm), up to 5 rounds. The
//       paper fitted denoised non-plant points (2.2: flying pixels removed
//       before); a raw scan keeps flying pixels behind the pot's silhouette,
//       which pull a plain fit outwards. 0 gives the plain fit.
//   min_circle_points: a sample with fewer points is refused (at least 3
//       determine a circle; 10 by default so that a few stray points do not
//       pass for the pot).
//   comparisons: strict "<" for the radius and closed z intervals, as
//       printed; points at or below the apex are outside the cone.
//   the datum plane's 1 m is a device of the paper's; the result does not
//       depend on it and it is not an option.
//
// Preconditions: z up with the pot bottom at z = 0; the pot widens upward
// (r2 > r1). Throws tb::Error naming the value otherwise.
// Deterministic. Complexity O(n) in the points.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"

namespace tb {

// The parts seg.pot_cone sets (it reads "non_plant" and the sample's cloud
// as the plant, and leaves the cloud as it is).
inline constexpr const char* kPartSoil = "soil";                  // eq. 6, from "non_plant"
inline constexpr const char* kPartInPotPlant = "in_pot_plant";    // eq. 7, from the cloud
inline constexpr const char* kPartPot = "pot";                    // C1 and C2: the pot wall samples the cone was fitted to

struct PotConeOptions {
  double z1 = 0.035;           // m, height of the lower sample C1
  double z2 = 0.095;           // m, height of the upper sample C2; > z1
  double dz = 0.006;           // m, half-height of each sample
  double shrink = 0.9;         // eta, shrinking coefficient of the adjusted cone (eq. 4)
  double soil_z_min = 0.11;    // m, zs1 (eq. 6)
  double soil_z_max = 0.168;   // m, zs2 >= zs1 (eq. 6)
  double plant_z_min = 0.12;   // m, zp1 (eq. 7)
  double plant_z_max = 1.0;    // m, zp2 >= zp1 (eq. 7)
  double outlier_trim = 3.0;   // robust sds beyond which circle samples are dropped and refitted; 0 = plain fit
  int min_circle_points = 10;  // fewest points in C1 or C2
  [[nodiscard]] static const OptionTable<PotConeOptions>& table();
};

// A least-squares circle in the horizontal plane.
struct HorizontalCircle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // m, (x, y)
  double radius = 0.0;      // m
  double rms = 0.0;         // m, RMS distance of the kept points to the circle (lower is better)
  std::size_t points = 0;   // points in the sample
  std::size_t kept = 0;     // points left after trimming
};

// The fitted pot cone and its adjusted cone.
struct PotCone {
  HorizontalCircle circle1, circle2;  // C1, C2
  Vec3 o1 = Vec3::Zero(), o2 = Vec3::Zero();  // 3-D circle centres: (centre, mean z of the sample)
  Vec3 apex = Vec3::Zero();           // F, eq. 3
  double shrink = 0.9;                // eta
  Eigen::Vector2d datum_centre = Eigen::Vector2d::Zero();  // O_m on S_m (z = z_F + 1), m
  double datum_radius = 0.0;          // r'_m, eq. 4, m (adjusted cone's section on S_m)

  // Eq. 5-7 without the z intervals: is q strictly inside the adjusted cone?
  [[nodiscard]] bool inside_adjusted(const Vec3& q) const noexcept;
  // Radius of the fitted (not adjusted) cone's horizontal section at height z, m.
  [[nodiscard]] double radius_at(double z) const noexcept;
};

// Fits the cone to the non-plant points (eq. 3-4). `c1`, `c2`, when given,
// receive the indices of the samples' points.
[[nodiscard]] PotCone fit_pot_cone(std::span<const Vec3> non_plant, const PotConeOptions& options = {},
                                   std::vector<std::size_t>* c1 = nullptr, std::vector<std::size_t>* c2 = nullptr);

struct PotSegmentation {
  PotCone cone;
  std::vector<std::size_t> soil;          // indices into non_plant, ascending (eq. 6)
  std::vector<std::size_t> in_pot_plant;  // indices into plant, ascending (eq. 7)
  std::vector<std::size_t> pot_samples;   // indices into non_plant of C1 and C2, ascending
};

// Fits the cone, then separates soil and in-pot plant points (eq. 3-7).
[[nodiscard]] PotSegmentation segment_pot_cone(std::span<const Vec3> non_plant, std::span<const Vec3> plant,
                                               const PotConeOptions& options = {});

// The least-squares circle through the (x, y) of points[indices] (geometric,
// from the algebraic fit; see above), optionally trimmed. `what` names the
// sample in error messages.
[[nodiscard]] HorizontalCircle fit_horizontal_circle(std::span<const Vec3> points,
                                                     const std::vector<std::size_t>& indices, double outlier_trim,
                                                     const char* what);

// The catalogue entry (methods/stage/catalogue.cpp; see the parts above).
// Needs the part "non_plant" (run filter.hsi_plant first) and z up (the
// turntable frame).
[[nodiscard]] Stage seg_pot_cone_stage();

}  // namespace tb
