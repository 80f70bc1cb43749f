// Findings about the geodesic methods (eggplant-lw 2.2: lw.geodesic_dijkstra
// and our lw.geodesic_dijkstra_smoothed), measured on
// synthetic leaves with exact truth and asserted as findings, not hidden
// behind tolerances:
//   GeodesicZigzag       a shortest path through a noisy cloud zigzags
//                        through the noise and comes out too long
//                        (performance.md: 10-13 % at 0.5 mm); our smoothed
//                        variant removes it. Prints the table.
//   GeodesicSensitivity  the choice of k for the kNN graph: too small
//                        disconnects or detours, too large jumps across a
//                        leaf folded onto itself.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/random.hpp"
#include "methods/lw/geodesic_dijkstra.hpp"
#include "methods/lw/geodesic_dijkstra_smoothed.hpp"
#include "support/errors.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

constexpr double kPi = std::numbers::pi;

// A 12 x 6 cm elliptic leaf at `density` points/mm², flat or bent to a / R =
// 0.8 (the chord 10 % short of the arc), tilted, with normal noise.
Sample zigzag_leaf(bool bent, double density, double noise_mm, std::uint64_t seed) {
  EllipseLeafSpec spec;
  spec.semi_length = 0.06;
  spec.semi_width = 0.03;
  if (bent) spec.bend_radius = 0.075;
  spec.inclination_deg = 30;
  spec.azimuth_deg = 20;
  spec.noise_sd = noise_mm * 1e-3;
  spec.points = static_cast<std::size_t>(kPi * 60 * 30 * density);
  spec.seed = seed;
  return make_ellipse_leaf(spec, "zigzag");
}

// Mean relative error of length and width, over both traits.
double excess(const GeodesicResult& r, const Sample& s) {
  return 0.5 * (r.leaf_length / s.truth.at(Trait::LeafLength) - 1 + r.leaf_width / s.truth.at(Trait::LeafWidth) - 1);
}

// A leaf folded back onto itself: two parallel sheets `gap` apart joined by
// a half cylinder, points uniform by area at `density` points/mm², key points
// at the two free ends (start on one sheet, end on the other). The geodesic
// between them runs round the fold: 2 L + pi gap / 2.
Sample folded_leaf(double gap, double density, double noise_sd, std::uint64_t seed, double* geodesic) {
  const double L = 0.04, W = 0.03, fold = kPi * gap / 2, U = 2 * L + fold;
  const auto surface = [&](double u, double y, Vec3* normal) {
    if (u < L) {
      *normal = Vec3::UnitZ();
      return Vec3(u, y, 0);
    }
    if (u < L + fold) {
      const double phi = (u - L) / (gap / 2);
      *normal = Vec3(-std::sin(phi), 0, std::cos(phi));
      return Vec3(L + gap / 2 * std::sin(phi), y, gap / 2 - gap / 2 * std::cos(phi));
    }
    *normal = -Vec3::UnitZ();
    return Vec3(L - (u - L - fold), y, gap);
  };
  Sample s;
  s.id = "folded";
  Rng rng(seed);
  Vec3 n;
  const auto n_points = static_cast<std::size_t>(U * W * 1e6 * density);
  for (std::size_t i = 0; i < n_points; ++i) {
    Vec3 p = surface(rng.uniform(0, U), rng.uniform(0, W), &n);
    if (noise_sd > 0) p += rng.normal(0, noise_sd) * n;
    s.cloud.points.push_back(p);
  }
  s.key_points.base = surface(0, W / 2, &n);
  s.key_points.tip = surface(U, W / 2, &n);
  s.key_points.width_left = surface(L / 2, 0, &n);
  s.key_points.width_right = surface(L / 2, W, &n);
  for (const auto& k : {s.key_points.base, s.key_points.tip, s.key_points.width_left, s.key_points.width_right})
    s.cloud.points.push_back(*k);
  *geodesic = U;
  return s;
}

}  // namespace

// The table: relative error of leaf length and width (mean of both) against
// the exact truth, per method, noise level, shape and density; two seeds per
// cell. Key points from the sample, snapped to the nearest point as the
// methods do (which alone makes a few tenths of a per cent short).
TEST(GeodesicZigzag, NoiseMakesPathsLongerAndSmoothingRemovesIt) {
  const double noises[] = {0.0, 0.25, 0.5, 1.0, 2.0, 3.0};
  const double densities[] = {1.0, 4.0};
  SmoothedGeodesicOptions cloud_only;
  cloud_only.smoothing_passes = 1;
  cloud_only.path_smoothing_vertices = 0;
  SmoothedGeodesicOptions both;
  both.smoothing_passes = 1;
  std::printf(
      "\nNoise zigzag: error of leaf length and width (mean), k = 8, 12 x 6 cm ellipse\n"
      "%-5s %8s %9s | %10s %10s %10s %10s\n",
      "shape", "pts/mm2", "noise mm", "dijkstra", "smoothed", "cloud-only", "cloud+path");
  for (bool bent : {false, true})
    for (double density : densities) {
      double dijkstra_at[6] = {}, smoothed_at[6] = {}, cloud_at[6] = {};
      for (int i = 0; i < 6; ++i) {
        double d = 0, s = 0, c = 0, b = 0;
        for (std::uint64_t seed : {1u, 2u}) {
          const Sample leaf = zigzag_leaf(bent, density, noises[i], seed);
          d += excess(lw_geodesic_dijkstra(leaf), leaf) / 2;
          s += excess(lw_geodesic_dijkstra_smoothed(leaf), leaf) / 2;
          c += excess(lw_geodesic_dijkstra_smoothed(leaf, cloud_only), leaf) / 2;
          b += excess(lw_geodesic_dijkstra_smoothed(leaf, both), leaf) / 2;
        }
        dijkstra_at[i] = d, smoothed_at[i] = s, cloud_at[i] = c;
        std::printf("%-5s %8.0f %9.2f | %+9.2f%% %+9.2f%% %+9.2f%% %+9.2f%%\n", bent ? "bent" : "flat", density,
                    noises[i], 100 * d, 100 * s, 100 * c, 100 * b);
        // Our smoothed variant: within 2 % at every noise level.
        EXPECT_LT(std::abs(s), 0.02) << (bent ? "bent " : "flat ") << density << " " << noises[i];
      }
      const std::string cell = std::string(bent ? "bent" : "flat") + " at " + std::to_string(density) + " points/mm²";
      // Noise free: the graph stretch of k = 8, a few per cent.
      EXPECT_GT(dijkstra_at[0], 0.02) << cell;
      EXPECT_LT(dijkstra_at[0], 0.06) << cell;
      // The zigzag exists: over 5 % at 0.5 mm, clearly more than the stretch,
      // and growing with the noise up to 1 mm.
      EXPECT_GT(dijkstra_at[2], 0.05) << cell;
      EXPECT_GT(dijkstra_at[2], dijkstra_at[0] + 0.03) << cell;
      EXPECT_GT(dijkstra_at[1], dijkstra_at[0]) << cell;
      EXPECT_GT(dijkstra_at[2], dijkstra_at[1]) << cell;
      EXPECT_GT(dijkstra_at[3], dijkstra_at[2]) << cell;
      // The smoothed variant removes it ...
      EXPECT_LT(smoothed_at[2], dijkstra_at[2] - 0.05) << cell;
      // ... and so does the cloud projection alone at 0.5 mm, down to the
      // stretch of the noise-free graph, which it does not touch.
      EXPECT_LT(cloud_at[2], dijkstra_at[2] - 0.03) << cell;
      EXPECT_NEAR(cloud_at[2], dijkstra_at[0], 0.015) << cell;
    }
}

// Too few neighbours: the graph falls apart, or its paths detour. More
// neighbours: less stretch (the shortcut risk is the next test).
TEST(GeodesicSensitivity, FewNeighboursDisconnectOrDetour) {
  const Sample leaf = zigzag_leaf(false, 2.0, 0.0, 7);
  GeodesicOptions o;
  o.neighbours = 2;
  EXPECT_NE(message_of([&] { (void)lw_geodesic_dijkstra(leaf, o); })
                .find("key points are not connected in the symmetric 2-NN graph"),
            std::string::npos);
  std::printf("\nGraph stretch on a clean flat leaf, 2 points/mm² (error of length and width, mean):\n");
  double previous = 1.0;
  for (int k : {4, 6, 8, 10, 12, 16, 24}) {
    o.neighbours = k;
    const double e = excess(lw_geodesic_dijkstra(leaf, o), leaf);
    std::printf("  k = %2d: %+6.2f%%\n", k, 100 * e);
    EXPECT_LT(e, previous) << k;
    previous = e;
    if (k == 4) {
      EXPECT_GT(e, 0.10);
    }
    if (k == 6) {
      EXPECT_GT(e, 0.05);
    }
    if (k == 8) {
      EXPECT_LT(e, 0.06);
    }
    if (k == 16) {
      EXPECT_LT(e, 0.02);
    }
  }
}

// Too many neighbours: on a leaf folded back onto itself (sheets 2 mm apart
// at 4 points/mm², i.e. 4 point spacings) a kNN graph with k >= 10 gains
// edges across the gap and the "geodesic" jumps it. k = 8 is the largest k
// that never did (5 seeds when it was chosen); our default. With 0.5 mm of
// noise the sheets' tails touch and every k jumps: a folded, noisy leaf is
// out of reach of any graph geodesic (eggplant-lw 3 excluded rolled leaves).
TEST(GeodesicSensitivity, ManyNeighboursJumpAFold) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    double geodesic = 0;
    const Sample clean = folded_leaf(0.002, 4.0, 0.0, seed, &geodesic);
    GeodesicOptions o;
    o.neighbours = 8;
    const double k8 = lw_geodesic_dijkstra(clean, o).leaf_length;
    EXPECT_GT(k8, geodesic) << seed;  // round the fold
    EXPECT_LT(k8, geodesic * 1.06) << seed;
    o.neighbours = 16;
    EXPECT_LT(lw_geodesic_dijkstra(clean, o).leaf_length, geodesic * 0.6) << seed;  // across the gap
    const Sample noisy = folded_leaf(0.002, 4.0, 0.0005, seed, &geodesic);
    for (int k : {4, 8}) {
      o.neighbours = k;
      EXPECT_LT(lw_geodesic_dijkstra(noisy, o).leaf_length, geodesic * 0.2) << seed << " k " << k;
    }
  }
}
