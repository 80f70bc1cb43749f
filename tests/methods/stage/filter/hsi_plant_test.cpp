// filter.hsi_plant's models (lettuce-kinect 2.3, eq. 1-2): the HSI
// conversion against the textbook arccos form, the printed quadrics at hand
// values, constructed colours just either side of each surface and
// threshold, the region where both models hold, colour smoothing against
// its formula, errors, and a synthetic lettuce-kinect scan scored against
// its true labels as the paper's Table 1 (TPR, TNR per model).
//
// What the synthetic colours can and cannot test: the simulated RGB camera
// gives every material one colour, scaled by a brightness texture (leaf
// +-15 %, soil +-30 %) plus 2-level noise, without shading, white balance
// or the view-to-view colour inconsistency that 2.3 smooths against. Leaf
// (H 0.30, S 0.42, I 0.34) and stem lie far inside eq. 1, pot, turntable
// and backdrop are grey (S < 0.1), and only the soil comes near a surface
// (its brightest texels reach g's I bound). The scan therefore exercises
// six colour clusters, not the model's boundaries; those are tested on the
// constructed colours here.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <numbers>

#include "core/random.hpp"
#include "methods/stage/filter/hsi_plant.hpp"
#include "support/errors.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"
#include "support/lettuce_scans.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

constexpr double kPi = std::numbers::pi;

// Gonzalez & Woods' HSI to RGB (8-bit levels, fractional), sector by sector.
// Returns false when the colour is outside the RGB cube.
bool hsi_to_rgb(double h, double s, double i, double rgb[3]) {
  double deg = 360.0 * h;
  int sector = 0;
  if (deg >= 240.0) deg -= 240.0, sector = 2;
  else if (deg >= 120.0) deg -= 120.0, sector = 1;
  const double d = deg * kPi / 180.0;
  const double lo = i * (1.0 - s), hi = i * (1.0 + s * std::cos(d) / std::cos(kPi / 3.0 - d)), mid = 3.0 * i - lo - hi;
  double r, g, b;
  if (sector == 0) b = lo, r = hi, g = mid;
  else if (sector == 1) r = lo, g = hi, b = mid;
  else g = lo, b = hi, r = mid;
  rgb[0] = 255.0 * r, rgb[1] = 255.0 * g, rgb[2] = 255.0 * b;
  for (int k = 0; k < 3; ++k)
    if (rgb[k] < 0.0 || rgb[k] > 255.0) return false;
  return true;
}

Hsi via_rgb(double h, double s, double i) {
  double c[3];
  EXPECT_TRUE(hsi_to_rgb(h, s, i, c)) << h << " " << s << " " << i;
  return rgb_to_hsi(c[0], c[1], c[2]);
}

bool is_plant_label(int l) { return l == organ::stem || l == organ::petiole || organ::is_leaf(l); }

// Colour classes of the synthetic materials (synthetic/sensor_targets.cpp):
// leaf and stem green, soil brown, pot, turntable and backdrop grey.
enum class ColourClass { Green, Brown, Grey, Other };
ColourClass colour_class(const Rgb& c) {
  const int r = c.r, g = c.g, b = c.b;
  if (std::max({r, g, b}) - std::min({r, g, b}) <= 12) return ColourClass::Grey;
  if (g >= r && g >= b) return ColourClass::Green;
  if (r >= g && g >= b) return ColourClass::Brown;
  return ColourClass::Other;
}
ColourClass label_class(int l) {
  if (is_plant_label(l)) return ColourClass::Green;
  return l == organ::soil ? ColourClass::Brown : ColourClass::Grey;
}

}  // namespace


TEST(StageHsi, ConversionMatchesTheArccosForm) {
  auto expect = [](Rgb c, double h, double s, double i) {
    const Hsi x = rgb_to_hsi(c);
    EXPECT_NEAR(x.h, h, 1e-12) << int(c.r) << "," << int(c.g) << "," << int(c.b);
    EXPECT_NEAR(x.s, s, 1e-12);
    EXPECT_NEAR(x.i, i, 1e-12);
  };
  expect({255, 0, 0}, 0.0, 1.0, 1.0 / 3.0);
  expect({0, 255, 0}, 1.0 / 3.0, 1.0, 1.0 / 3.0);
  expect({0, 0, 255}, 2.0 / 3.0, 1.0, 1.0 / 3.0);
  expect({255, 0, 255}, 5.0 / 6.0, 1.0, 2.0 / 3.0);
  expect({128, 128, 128}, 0.0, 0.0, 128.0 / 255.0);  // grey: H = 0 (ours)
  expect({0, 0, 0}, 0.0, 0.0, 0.0);                  // black: S = H = 0 (ours)
  expect({255, 255, 255}, 0.0, 0.0, 1.0);
  // Every other colour: theta = arccos(((R-G) + (R-B)) / 2 / sqrt((R-G)^2 + (R-B)(G-B))),
  // H = theta when B <= G, else 360 deg - theta.
  Rng rng(7);
  for (int k = 0; k < 20000; ++k) {
    const double r = rng.uniform(0, 255), g = rng.uniform(0, 255), b = rng.uniform(0, 255);
    const double num = 0.5 * ((r - g) + (r - b)), den = std::sqrt((r - g) * (r - g) + (r - b) * (g - b));
    const double theta = std::acos(std::clamp(num / den, -1.0, 1.0)) / (2 * kPi);
    const double h = b <= g ? theta : 1.0 - theta;
    const Hsi x = rgb_to_hsi(r, g, b);
    ASSERT_NEAR(std::fmod(x.h - h + 1.5, 1.0) - 0.5, 0.0, 1e-9) << r << " " << g << " " << b;
    ASSERT_GE(x.h, 0.0);
    ASSERT_LT(x.h, 1.0);
    ASSERT_NEAR(x.s, 1.0 - 3.0 * std::min({r, g, b}) / (r + g + b), 1e-12);
    ASSERT_NEAR(x.i, (r + g + b) / 765.0, 1e-12);
  }
  // The test's inverse round-trips.
  const Hsi back = via_rgb(0.3, 0.45, 0.3);
  EXPECT_NEAR(back.h, 0.3, 1e-12);
  EXPECT_NEAR(back.s, 0.45, 1e-12);
  EXPECT_NEAR(back.i, 0.3, 1e-12);
}

TEST(StageHsi, QuadricsAreThePrintedOnes) {
  // f = 1.114 - 4.9 H - 0.229 S + 6.066 H^2 - 0.1638 H S + 0.1852 S^2
  EXPECT_DOUBLE_EQ(hsi_surface(kHsiPlantSurface, 0, 0), 1.114);
  EXPECT_NEAR(hsi_surface(kHsiPlantSurface, 1, 1), 1.114 - 4.9 - 0.229 + 6.066 - 0.1638 + 0.1852, 1e-15);
  EXPECT_NEAR(hsi_surface(kHsiPlantSurface, 0.5, 0.2),
              1.114 - 4.9 * 0.5 - 0.229 * 0.2 + 6.066 * 0.25 - 0.1638 * 0.1 + 0.1852 * 0.04, 1e-15);
  // g = 0.6475 - 2.777 H - 0.2797 S + 3.714 H^2 + 0.1326 H S + 0.1133 S^2
  EXPECT_DOUBLE_EQ(hsi_surface(kHsiNonPlantSurface, 0, 0), 0.6475);
  EXPECT_NEAR(hsi_surface(kHsiNonPlantSurface, 0.5, 0.2),
              0.6475 - 2.777 * 0.5 - 0.2797 * 0.2 + 3.714 * 0.25 + 0.1326 * 0.1 + 0.1133 * 0.04, 1e-15);
  // Shape: both surfaces lowest near green-cyan hues (f near H = 0.40, g
  // near H = 0.37), high for red and magenta.
  EXPECT_LT(hsi_surface(kHsiPlantSurface, 0.40, 0.4), 0.1);
  EXPECT_GT(hsi_surface(kHsiPlantSurface, 0.05, 0.4), 0.8);
  EXPECT_LT(hsi_surface(kHsiNonPlantSurface, 0.37, 0.4), 0.1);
  EXPECT_GT(hsi_surface(kHsiNonPlantSurface, 0.08, 0.4), 0.3);
}

TEST(StageHsi, ConstructedColoursEitherSideOfEachSurface) {
  constexpr double eps = 0.004;  // in I, S: about one 8-bit level
  int plant_pairs = 0, non_plant_pairs = 0;
  for (double h = 0.0; h < 1.0; h += 0.025)
    for (double s = 0.15; s <= 0.95; s += 0.1) {
      // Eq. 1's surface: I just above f is plant, just below is not.
      const double f = hsi_surface(kHsiPlantSurface, h, s);
      double rgb[3];
      if (f > 0.05 + eps && hsi_to_rgb(h, s, f + eps, rgb) && hsi_to_rgb(h, s, f - eps, rgb)) {
        EXPECT_TRUE(hsi_is_plant(via_rgb(h, s, f + eps))) << h << " " << s;
        EXPECT_FALSE(hsi_is_plant(via_rgb(h, s, f - eps))) << h << " " << s;
        ++plant_pairs;
      }
      // Eq. 2's surface: I just below g is non-plant, just above is not (S >= 0.1).
      const double g = hsi_surface(kHsiNonPlantSurface, h, s);
      if (g > eps && hsi_to_rgb(h, s, g + eps, rgb) && hsi_to_rgb(h, s, g - eps, rgb)) {
        EXPECT_TRUE(hsi_is_non_plant(via_rgb(h, s, g - eps))) << h << " " << s;
        EXPECT_FALSE(hsi_is_non_plant(via_rgb(h, s, g + eps))) << h << " " << s;
        ++non_plant_pairs;
      }
    }
  // Both surfaces are crossed over most of the hue circle.
  EXPECT_GT(plant_pairs, 120);
  EXPECT_GT(non_plant_pairs, 150);

  // The thresholds: S = 0.1 and I = 0.05 (eq. 1), S = 0.1 (eq. 2), at a
  // green hue where I is well above both surfaces.
  const double h = 0.3;
  EXPECT_TRUE(hsi_is_plant(via_rgb(h, 0.1 + eps, 0.4)));
  EXPECT_FALSE(hsi_is_plant(via_rgb(h, 0.1 - eps, 0.4)));
  EXPECT_TRUE(hsi_is_non_plant(via_rgb(h, 0.1 - eps, 0.4)));
  EXPECT_FALSE(hsi_is_non_plant(via_rgb(h, 0.1 + eps, 0.4)));
  // Deep green at S = 0.9: f < 0.05, so I = 0.05 is the bound.
  ASSERT_LT(hsi_surface(kHsiPlantSurface, 0.36, 0.9), 0.05 - eps);
  EXPECT_TRUE(hsi_is_plant(via_rgb(0.36, 0.9, 0.05 + eps)));
  EXPECT_FALSE(hsi_is_plant(via_rgb(0.36, 0.9, 0.05 - eps)));
  // The thresholds are options.
  HsiPlantOptions o;
  o.plant_min_saturation = 0.11;
  EXPECT_FALSE(hsi_is_plant(via_rgb(h, 0.105, 0.4), o));
}

TEST(StageHsi, ModelsOverlapForDarkCyanGreens) {
  // g > max(f, 0.05) for hues 0.35-0.63 (127-228 deg) at S >= 0.1, by up to
  // 0.04 in I: colours between the surfaces pass both models; outside that
  // band no colour does.
  double lo = 1, hi = 0, deepest = 0, highest = 0;
  for (double h = 0.0; h < 1.0; h += 0.001)
    for (double s = 0.1; s <= 1.0; s += 0.01) {
      const double floor = std::max(hsi_surface(kHsiPlantSurface, h, s), 0.05);
      const double g = hsi_surface(kHsiNonPlantSurface, h, s);
      if (g > floor)
        lo = std::min(lo, h), hi = std::max(hi, h), deepest = std::max(deepest, g - floor), highest = std::max(highest, g);
    }
  EXPECT_NEAR(lo, 0.354, 0.002);
  EXPECT_NEAR(hi, 0.633, 0.002);
  EXPECT_NEAR(deepest, 0.040, 0.001);
  EXPECT_LT(highest, 0.3);
  const double h = 0.495, s = 0.67, f = hsi_surface(kHsiPlantSurface, h, s), g = hsi_surface(kHsiNonPlantSurface, h, s);
  ASSERT_LT(std::max(f, 0.05), g);
  const Hsi c = via_rgb(h, s, 0.5 * (std::max(f, 0.05) + g));
  EXPECT_TRUE(hsi_is_plant(c));
  EXPECT_TRUE(hsi_is_non_plant(c));

  PointCloud cloud;
  double rgb[3];
  ASSERT_TRUE(hsi_to_rgb(h, s, 0.5 * (std::max(f, 0.05) + g), rgb));
  const auto level = [](double v) { return static_cast<std::uint8_t>(std::lround(v)); };
  cloud.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0), Vec3(4, 0, 0)};
  cloud.colors = {Rgb{70, 140, 50},   // leaf: plant
                  Rgb{40, 40, 42},    // pot: non-plant (S < 0.1)
                  Rgb{95, 70, 45},    // soil: non-plant (I < g)
                  Rgb{160, 100, 62},  // bright soil: between g and f, ambiguous
                  Rgb{level(rgb[0]), level(rgb[1]), level(rgb[2])}};  // both
  HsiPlantOptions raw;
  raw.smooth_radius = 0.0;
  const HsiSplit split = hsi_plant_split(cloud, raw);
  EXPECT_EQ(split.plant, (std::vector<std::size_t>{0, 4}));
  EXPECT_EQ(split.non_plant, (std::vector<std::size_t>{1, 2, 4}));
  EXPECT_EQ(split.ambiguous, (std::vector<std::size_t>{3}));
  EXPECT_EQ(split.both, 1u);
  // Points 1 m apart: the 4 mm smoothing sees each point alone.
  const HsiSplit smoothed = hsi_plant_split(cloud);
  EXPECT_EQ(smoothed.plant, split.plant);
  EXPECT_EQ(smoothed.non_plant, split.non_plant);
}

TEST(StageHsi, SmoothingIsTheWeightedMean) {
  PointCloud c;
  c.points = {Vec3(0, 0, 0), Vec3(0.002, 0, 0), Vec3(0.1, 0, 0)};
  c.colors = {Rgb{100, 0, 0}, Rgb{0, 200, 0}, Rgb{0, 0, 50}};
  const double r = 0.004, w = (1 - 0.25) * (1 - 0.25);  // (1 - d^2 / r^2)^2 at d = r / 2
  const auto s = smoothed_colours(c, r);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_NEAR(s[0].x(), 100.0 / (1 + w), 1e-4);
  EXPECT_NEAR(s[0].y(), 200.0 * w / (1 + w), 1e-4);
  EXPECT_NEAR(s[1].x(), 100.0 * w / (1 + w), 1e-4);
  EXPECT_NEAR(s[2].z(), 50.0, 1e-6);
  EXPECT_NEAR(s[2].x(), 0.0, 1e-6);
  const auto raw = smoothed_colours(c, 0.0);
  EXPECT_EQ(raw[1], Eigen::Vector3f(0, 200, 0));
}

TEST(StageHsi, SmoothingAgreesWithBruteForce) {
  // 3000 points in a 3 cm box, 4 mm radius: tens of neighbours each, across
  // cell boundaries of the grid.
  Rng rng(5);
  PointCloud c;
  for (int k = 0; k < 3000; ++k) {
    c.points.emplace_back(rng.uniform(-0.015, 0.015), rng.uniform(0.1, 0.13), rng.uniform(0, 0.03));
    c.colors.push_back(Rgb{static_cast<std::uint8_t>(rng.below(256)), static_cast<std::uint8_t>(rng.below(256)),
                           static_cast<std::uint8_t>(rng.below(256))});
  }
  const double r = 0.004;
  const auto s = smoothed_colours(c, r);
  for (std::size_t i = 0; i < c.size(); ++i) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double weight = 0;
    for (std::size_t j = 0; j < c.size(); ++j) {
      const double d2 = (c.points[j] - c.points[i]).squaredNorm();
      if (d2 >= r * r) continue;
      const double w = (1 - d2 / (r * r)) * (1 - d2 / (r * r));
      sum += w * Eigen::Vector3d(c.colors[j].r, c.colors[j].g, c.colors[j].b);
      weight += w;
    }
    ASSERT_LT((s[i].cast<double>() - sum / weight).norm(), 1e-3) << i;
  }
}

TEST(StageHsi, ErrorsNameTheStageAndTheValue) {
  PointCloud c;
  c.points = {Vec3(0, 0, 0)};
  EXPECT_EQ(message_of([&] { (void)hsi_plant_split(c); }),
            "the cloud has no colours (1 points); the HSI models need RGB");
  c.colors = {Rgb{1, 2, 3}};
  HsiPlantOptions o;
  o.smooth_radius = -1;
  EXPECT_EQ(message_of([&] { (void)hsi_plant_split(c, o); }),
            "option smooth_radius = -1 is outside its valid range [0, 0.1]");
  o = {};
  o.plant_min_intensity = 2;
  EXPECT_NE(message_of([&] { (void)hsi_plant_split(c, o); }).find("option plant_min_intensity = 2 "),
            std::string::npos);
}

// Table 1's indices on synthetic scans, plant model and non-plant model, by
// points. Positives of the plant model: stem, petiole and leaf points;
// positives of the non-plant model: pot, soil, turntable, backdrop.
//
// The simulated Kinect labels a mixed pixel (a depth edge) with its front
// surface but colours it with what the RGB camera sees at the pixel centre,
// so at every leaf edge over soil some points carry a leaf label and a soil
// colour (and the other way round). No colour model can get those right:
// the rates are given on all points and on the colour-consistent ones
// (colour class of the point = colour class of its label's material).
TEST(StageHsi, SyntheticLettuceScanAgainstTrueLabels) {
  for (int index : {0, 6}) {  // day 28 and day 70
    const auto& s = tb::test::lettuce_scan(index);
    ASSERT_TRUE(s.scan.has_colors());
    std::vector<char> consistent(s.scan.size());
    std::size_t inconsistent = 0;
    for (std::size_t i = 0; i < s.scan.size(); ++i) {
      consistent[i] = colour_class(s.scan.colors[i]) == label_class(s.scan.labels[i]);
      inconsistent += !consistent[i];
    }
    for (double radius : {0.004, 0.0}) {
      HsiPlantOptions o;
      o.smooth_radius = radius;
      const HsiSplit split = hsi_plant_split(s.scan, o);
      std::vector<char> in_plant(s.scan.size(), 0), in_non(s.scan.size(), 0);
      for (auto i : split.plant) in_plant[i] = 1;
      for (auto i : split.non_plant) in_non[i] = 1;
      // [all points, colour-consistent points]
      std::array<double, 2> pos{}, neg{}, tp_plant{}, tn_plant{}, tp_non{}, tn_non{};
      for (std::size_t i = 0; i < s.scan.size(); ++i)
        for (int subset = 0; subset < 2; ++subset) {
          if (subset == 1 && !consistent[i]) continue;
          if (is_plant_label(s.scan.labels[i])) {
            pos[subset] += 1, tp_plant[subset] += in_plant[i], tn_non[subset] += !in_non[i];
          } else {
            neg[subset] += 1, tn_plant[subset] += !in_plant[i], tp_non[subset] += in_non[i];
          }
        }
      for (int subset = 0; subset < 2; ++subset) {
        const double plant_tpr = tp_plant[subset] / pos[subset], plant_tnr = tn_plant[subset] / neg[subset];
        const double non_tpr = tp_non[subset] / neg[subset], non_tnr = tn_non[subset] / pos[subset];
        std::printf("[hsi] %s (%zu points, %.0f plant) smooth %.3f m, %s: plant TPR %.4f TNR %.4f, non-plant "
                    "TPR %.4f TNR %.4f\n",
                    s.id.c_str(), s.scan.size(), pos[0], radius,
                    subset == 0 ? "all points" : "colour-consistent", plant_tpr, plant_tnr, non_tpr, non_tnr);
        if (subset == 1) {
          // Away from the mixed pixels the synthetic colours sit far from
          // the surfaces (top of the file): the raw colours are all right
          // (measured 1.0000). Smoothing mixes colours across a leaf's edge
          // over soil and costs up to 0.2 % (measured 0.9980 at day 28).
          const double bound = radius > 0 ? 0.997 : 0.9999;
          EXPECT_GT(plant_tpr, bound) << s.id;
          EXPECT_GT(plant_tnr, bound) << s.id;
          EXPECT_GT(non_tpr, bound) << s.id;
          EXPECT_GT(non_tnr, bound) << s.id;
        } else {
          // All points: the mixed pixels (0.6-0.9 % of the scan) are lost
          // to either model; measured plant TPR 0.947-0.992.
          EXPECT_GT(plant_tpr, 0.94) << s.id;
          EXPECT_GT(non_tpr, 0.98) << s.id;
        }
      }
      std::printf("[hsi]   colour-inconsistent (mixed) points %zu (%.2f %%); ambiguous %zu, both %zu\n", inconsistent,
                  100.0 * inconsistent / s.scan.size(), split.ambiguous.size(), split.both);
    }
  }
}
