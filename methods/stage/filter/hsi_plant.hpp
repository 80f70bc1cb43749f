// filter.hsi_plant: lettuce-kinect's plant / non-plant segmentation by
// colour (lettuce-kinect 2.3, eq. 1-2). Every point's colour is converted to
// HSI (Hue-Saturation-Intensity, the paper's ref. 39: Cheng et al. 2001),
// H normalised to [0, 1), S and I to [0, 1], and tested against two models
// fitted by the paper to hand-segmented lettuce:
//
//   plant (1):      S > 0.1  and  I > 0.05  and  I > f(H, S)
//   non-plant (2):  S < 0.1  or   I < g(H, S)
//
//   f(H, S) = 1.114  - 4.9   H - 0.229  S + 6.066 H^2 - 0.1638 H S + 0.1852 S^2
//   g(H, S) = 0.6475 - 2.777 H - 0.2797 S + 3.714 H^2 + 0.1326 H S + 0.1133 S^2
//
// The two models are independent (2.3: "two different models for plant and
// non-plant segmentations respectively"): a point that fits neither is
// ambiguous and goes to neither cloud; one that fits both goes to both. The
// printed surfaces do cross: at S >= 0.1, g > max(f, 0.05) for hues
// 0.35-0.63 (127-228 degrees: cyan-greens to sky blue), by up to 0.04 in I
// (at H 0.50, S 0.67), always below I = 0.3; so a thin slice of dark
// cyan-green colours is both plant and non-plant.
//
// Reading of the seed text (its OCR damaged the equations; the numbers above
// are our reading, and these are the places where it could be wrong):
//   eq. 1, line "S>01land I >0.05and I > f(H,S), 1)": the saturation
//       threshold printed "01l" is read 0.1 (the stray "l" could be a digit,
//       0.11); 0.05 and the three-way "and" are clear.
//   f: "4.9H" has two significant digits where every other coefficient has
//       three or four (a dropped digit, 4.9x, is possible); "H>" is H^2;
//       "0.185252" is read 0.1852 S^2 (the trailing "52" is "S2").
//   eq. 2, lines "S<0lorlI<g(H,S)," and "< <g8(H,95) o)": the second line is
//       damaged beyond reading. We read the first as S < 0.1 or I < g(H, S),
//       the garbled line as a broken repeat of "I < g(H, S)" with the
//       equation number (2). Whether it held a further condition (an
//       intensity bound like eq. 1's I > 0.05) cannot be recovered.
//   g: "3.714H2" is 3.714 H^2, "0.113352" is 0.1133 S^2; the other
//       coefficients read cleanly.
//   The comparisons are taken strict, as printed.
// The thresholds are options (paper defaults) so that these readings can be
// swept; the quadric coefficients are fixed (kHsiPlantSurface /
// kHsiNonPlantSurface below).
//
// Where the paper is silent (ours):
//   hue of a grey colour (R = G = B) is undefined; we set H = 0. Such a
//       colour has S = 0 and fails the plant model's S > 0.1 anyway.
//   saturation of black (R = G = B = 0) is undefined; we set S = 0.
//   colour smoothing: 2.3 smooths the colours "using a neighbor-based
//       weighting method" before the test (the smoothed colour is used for
//       the test only; the points keep their own). The weighting is not
//       given: ours is the mean of the RGB colours of the points within
//       r = smooth_radius (the point itself included), weighted by
//       (1 - d^2 / r^2)^2 (smooth, zero at r, no exp), default 0.004 m,
//       about two Kinect v2 pixel spacings at the paper's 0.75 m; 0 tests
//       the raw colours. On the synthetic scans, whose colours have no view
//       inconsistency to smooth away, it changes the rates by -0.2 to +0.5 %
//       (tests/methods/stage/filter/hsi_plant_test.cpp).
//
// Preconditions: the cloud has one colour per point. Deterministic; the
// smoothing runs in parallel, each point's result independent of the
// threads. Complexity O(n) without smoothing, O(n (k + log n)) with k
// points in a radius-wide cell neighbourhood (a uniform grid over the
// cloud, points sorted by cell).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "core/geometry.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"

namespace tb {

// The part filter.hsi_plant leaves beside the plant (which becomes the
// sample's cloud): the points of eq. 2. Points of neither model go to
// kPartHsiAmbiguous.
inline constexpr const char* kPartNonPlant = "non_plant";
inline constexpr const char* kPartHsiAmbiguous = "hsi_ambiguous";

// H in [0, 1), S and I in [0, 1].
struct Hsi {
  double h = 0.0, s = 0.0, i = 0.0;
};

// RGB in 8-bit levels (0-255, fractional values allowed: smoothed colours)
// to HSI (Cheng et al. 2001): I = (R + G + B) / 3, S = 1 - min(R, G, B) / I,
// H = atan2(sqrt(3) (G - B), 2R - G - B) / 2pi, wrapped into [0, 1).
[[nodiscard]] Hsi rgb_to_hsi(double r, double g, double b) noexcept;
[[nodiscard]] inline Hsi rgb_to_hsi(const Rgb& c) noexcept { return rgb_to_hsi(c.r, c.g, c.b); }

// Coefficients of a quadric surface c0 + c1 H + c2 S + c3 H^2 + c4 H S + c5 S^2.
using HsiQuadric = std::array<double, 6>;
inline constexpr HsiQuadric kHsiPlantSurface{1.114, -4.9, -0.229, 6.066, -0.1638, 0.1852};      // f, eq. 1
inline constexpr HsiQuadric kHsiNonPlantSurface{0.6475, -2.777, -0.2797, 3.714, 0.1326, 0.1133};  // g, eq. 2

[[nodiscard]] constexpr double hsi_surface(const HsiQuadric& c, double h, double s) noexcept {
  return c[0] + c[1] * h + c[2] * s + c[3] * h * h + c[4] * h * s + c[5] * s * s;
}

struct HsiPlantOptions {
  double plant_min_saturation = 0.1;      // eq. 1: S > this ("01l" read 0.1)
  double plant_min_intensity = 0.05;      // eq. 1: I > this
  double non_plant_max_saturation = 0.1;  // eq. 2: S < this ("0l" read 0.1)
  double smooth_radius = 0.004;           // m, colour smoothing radius; 0 = raw colours
  [[nodiscard]] static const OptionTable<HsiPlantOptions>& table();
};

// Eq. 1 and eq. 2 on one HSI colour.
[[nodiscard]] bool hsi_is_plant(const Hsi& c, const HsiPlantOptions& options = {}) noexcept;
[[nodiscard]] bool hsi_is_non_plant(const Hsi& c, const HsiPlantOptions& options = {}) noexcept;

// Indices into the cloud, ascending. A point is in `plant` when eq. 1 holds,
// in `non_plant` when eq. 2 holds (both is possible), in `ambiguous` when
// neither does.
struct HsiSplit {
  std::vector<std::size_t> plant;
  std::vector<std::size_t> non_plant;
  std::vector<std::size_t> ambiguous;
  std::size_t both = 0;  // points in plant and in non_plant
};

// Throws tb::Error naming the value when the cloud has no colours or an
// option is outside its range.
[[nodiscard]] HsiSplit hsi_plant_split(const PointCloud& cloud, const HsiPlantOptions& options = {});

// The colours the test sees: each point's weighted mean RGB over the points
// within `radius` (see above); radius 0 returns the raw colours.
[[nodiscard]] std::vector<Eigen::Vector3f> smoothed_colours(const PointCloud& cloud, double radius);

// The catalogue entry (methods/stage/catalogue.cpp): the sample's cloud
// becomes the plant (eq. 1), parts "non_plant" (eq. 2) and "hsi_ambiguous"
// (neither) are set; colours, normals and labels travel with their points.
[[nodiscard]] Stage filter_hsi_plant_stage();

}  // namespace tb
