// Sweeps of the leaf area and perimeter methods (methods/area/*) over
// synthetic ellipse leaves (synthetic/analytic_leaf.hpp: 14 x 7 cm, tilted
// 30 deg): noise 0 and 0.5 mm along the normal, 4000 to 50 000 points, flat
// and bent (R = 0.12 m), each method with an explicit tolerance; then each
// method's own parameters: GPT's pre-processing, mu, neighbours and radius
// (AreaGptSweep), the alpha radius of projection_2d (AreaAlphaSweep), the
// facet method's lambda, r, K and refinement (AreaFacetSweep). Every table
// is printed; the numbers are quoted in the methods' headers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "methods/area/boundary_edges.hpp"
#include "methods/area/boundary_polygon.hpp"
#include "methods/area/facet_delaunay.hpp"
#include "methods/area/gpt_mesh.hpp"
#include "methods/area/projection_2d.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kA = 0.07, kB = 0.035;

Sample leaf(std::size_t n, double noise, double R, std::uint64_t seed = 1) {
  EllipseLeafSpec e;
  e.semi_length = kA;
  e.semi_width = kB;
  e.bend_radius = R;
  e.inclination_deg = 30;
  e.azimuth_deg = 20;
  e.points = n;
  e.noise_sd = noise;
  e.seed = seed;
  return make_ellipse_leaf(e, "sweep");
}

// The leaf's shadow on its mean plane (area_exact_test.cpp).
double shadow(double R) {
  const double A = kPi * kA * kB;
  return std::isfinite(R) ? 2 * A * std::cyl_bessel_j(1.0, kA / R) / (kA / R) : A;
}

double rel(double value, double truth) { return value / truth - 1.0; }

}  // namespace

// Tolerances, and why (s = sqrt(A / n): 1.4 mm at 4000 points, 0.4 mm at
// 50 000):
//  - gpt_mesh (down-sampled to 2 s, MLS at 6 spacings): the voxel centroids
//    sit a quarter voxel inside the margin: -P s / (2 A) ~ -3 % at 4000,
//    -1 % at 50 000; the MLS takes 0.5 mm noise out. Within [-4 %, +2 %].
//  - perimeter.boundary_edges: margin polyline through the outer centroids
//    plus the rims of the few holes GPT leaves: within 15 %.
//  - projection_2d: the alpha outline inside the margin by under s / 2,
//    -P s / (4 A) ~ -1.5 % at 4000: within [-3 %, 0] of the shadow (the
//    bent leaf's shadow is 0.96 of its area at R = 0.12 m). Noise along
//    the normal projects away: within 0.5 % of the clean leaf.
//  - facet_delaunay: hull insets, seams between facets, dropped triangles,
//    each facet's own shadow on the bent leaf: within [-7 %, 0]; noise
//    within 1 % of the clean leaf.
//  - boundary_polygon: strip extremes short of the margin, tip chords and,
//    at 4000 points, strips widened to 4 median spacings: within [-4 %, 0]
//    clean. Noise is not harmless here: each quad's corners move along the
//    normal independently, by ~0.7 mm between strips 2 mm apart, which
//    tilts the quad (area / cos, ~+6 % for a quad's worth) and the area
//    rises to +3 to +4 % at 0.5 mm: within (clean, +5 %].
// Every method's error shrinks (or holds) with density except the
// perimeter's.
TEST(AreaSweep, NoiseDensityBending) {
  std::printf("[area sweep] n, noise mm, R: gpt, perimeter, projection (of the shadow), facet, boundary polygon (%%)\n");
  const double A = kPi * kA * kB, P = ellipse_perimeter(kA, kB);
  for (double R : {double(INFINITY), 0.12}) {
    std::vector<double> proj_err, facet_err;
    for (std::size_t n : {4000u, 20000u, 50000u}) {
      double clean_proj = 0, clean_facet = 0, clean_bp = 0;
      for (double noise : {0.0, 0.0005}) {
        const Sample s = leaf(n, noise, R);
        const auto e = perimeter_boundary_edges(s.cloud);
        const double g = rel(e.gpt.leaf_area, A);  // the mesh area.gpt_mesh measures
        const double per = rel(e.leaf_perimeter, P);
        const double proj_area = area_projection_2d(s.cloud).leaf_area;
        const double p = rel(proj_area, shadow(R));
        const double facet_area = area_facet_delaunay(s.cloud).leaf_area;
        const double f = rel(facet_area, A);
        const double bp = rel(area_boundary_polygon(s.cloud).leaf_area, A);
        std::printf("  %6zu %.1f %5g: %+6.2f %+6.2f %+6.2f %+6.2f %+6.2f\n", n, noise * 1e3, R, 100 * g, 100 * per,
                    100 * p, 100 * f, 100 * bp);
        EXPECT_GT(g, -0.04) << n << " " << noise << " " << R;
        EXPECT_LT(g, 0.02) << n << " " << noise << " " << R;
        EXPECT_LT(std::abs(per), 0.15) << n << " " << noise << " " << R;
        EXPECT_GT(p, -0.03) << n << " " << noise << " " << R;
        EXPECT_LT(p, 0.0) << n << " " << noise << " " << R;
        EXPECT_GT(f, -0.07) << n << " " << noise << " " << R;
        EXPECT_LT(f, 0.0) << n << " " << noise << " " << R;
        EXPECT_GT(bp, -0.04) << n << " " << noise << " " << R;
        EXPECT_LT(bp, noise > 0 ? 0.05 : 0.0) << n << " " << noise << " " << R;
        if (noise == 0.0) {
          clean_proj = proj_area, clean_facet = facet_area, clean_bp = bp;
          proj_err.push_back(p), facet_err.push_back(f);
        } else {
          EXPECT_NEAR(proj_area, clean_proj, 0.005 * clean_proj) << n << " " << R;
          EXPECT_NEAR(facet_area, clean_facet, 0.01 * clean_facet) << n << " " << R;
          EXPECT_GT(bp, clean_bp) << n << " " << R;  // the quads tilt with the noise
        }
      }
    }
    EXPECT_LT(proj_err[0], proj_err[2]) << R;  // closer to the shadow when denser
    EXPECT_LT(facet_err[0], facet_err[2]) << R;
  }
}

// GPT's sensitivity, shown rather than hidden (issue: "26 % low to twice
// too high, depending on settings and noise"), on the bent leaf at 20 000
// points:
//  - pre-processing: raw (no down-sampling, no smoothing, radius 10
//    spacings: a raw random sample has Delaunay edges beyond the default 3,
//    which on it loses 5 %) the clean leaf is fine, the 0.5 mm-noise leaf
//    far too high (the mesh zigzags through the
//    noise slab, 2 mm thick against 0.6 mm spacing: measured +170 %, about
//    +300 % at 50 000 points); down-sampling alone (2 spacings) is not
//    enough (still > +20 %); with the MLS smoothing as well (defaults, what
//    mvs-ornamentals calls necessary) within 3 %;
//  - PCL's tutorial settings (radius 0.025 m, mu 2.5, 100 neighbours) on
//    the raw clean cloud leave holes wherever a point has a close nearest
//    neighbour: more than 5 % low (performance.md: 26 % low);
//  - mu and the radius after down-sampling: mu 2.5 holes (low), mu 5 close,
//    and a long radius with mu 10 lets GPT overlap triangles (high).
TEST(AreaGptSweep, PreprocessingMuNeighboursRadius) {
  const double A = kPi * kA * kB;
  const Sample clean = leaf(20000, 0.0, 0.12), noisy = leaf(20000, 0.0005, 0.12);
  GptMeshOptions raw;
  raw.voxel_spacings = 0;
  raw.mls_spacings = 0;
  raw.radius_spacings = 10;  // a raw random sample has Delaunay edges beyond 3 spacings
  GptMeshOptions raw3 = raw;
  raw3.radius_spacings = 3;
  GptMeshOptions voxel_only;
  voxel_only.mls_spacings = 0;
  const double raw_clean = rel(area_gpt_mesh(clean.cloud, raw).leaf_area, A);
  const double raw3_clean = rel(area_gpt_mesh(clean.cloud, raw3).leaf_area, A);
  const double raw_noisy = rel(area_gpt_mesh(noisy.cloud, raw).leaf_area, A);
  const double voxel_noisy = rel(area_gpt_mesh(noisy.cloud, voxel_only).leaf_area, A);
  const double def_noisy = rel(area_gpt_mesh(noisy.cloud).leaf_area, A);
  GptMeshOptions tutorial = raw;
  tutorial.search_radius = 0.025;
  tutorial.mu = 2.5;
  tutorial.max_neighbours = 100;
  const double tut_clean = rel(area_gpt_mesh(clean.cloud, tutorial).leaf_area, A);
  std::printf("[gpt sweep] raw clean %+.2f%% (radius 3 spacings: %+.2f%%), raw 0.5 mm noise %+.2f%%, down-sampled "
              "only %+.2f%%, down-sampled + MLS (defaults) %+.2f%%, PCL tutorial settings on the raw clean leaf "
              "%+.2f%%\n",
              100 * raw_clean, 100 * raw3_clean, 100 * raw_noisy, 100 * voxel_noisy, 100 * def_noisy, 100 * tut_clean);
  EXPECT_LT(std::abs(raw_clean), 0.02);
  EXPECT_LT(raw3_clean, raw_clean - 0.02);  // the default radius is for down-sampled clouds
  EXPECT_GT(raw_noisy, 0.5);
  EXPECT_GT(voxel_noisy, 0.2);
  EXPECT_LT(std::abs(def_noisy), 0.03);
  EXPECT_LT(tut_clean, -0.05);

  std::printf("[gpt sweep] defaults pipeline, clean / noisy: mu, neighbours, radius spacings: area %%, perimeter %%\n");
  const double P = ellipse_perimeter(kA, kB);
  double mu25 = 0, mu5 = 0, overlap = 0;
  for (double mu : {2.5, 5.0, 10.0})
    for (int nn : {50, 200})
      for (double rs : {3.0, 10.0}) {
        GptMeshOptions o;
        o.mu = mu;
        o.max_neighbours = nn;
        o.radius_spacings = rs;
        const auto c = perimeter_boundary_edges(clean.cloud, o);
        const auto z = perimeter_boundary_edges(noisy.cloud, o);
        std::printf("  %4.1f %3d %4.1f: %+6.2f %+7.2f | %+6.2f %+7.2f\n", mu, nn, rs, 100 * rel(c.gpt.leaf_area, A),
                    100 * rel(c.leaf_perimeter, P), 100 * rel(z.gpt.leaf_area, A), 100 * rel(z.leaf_perimeter, P));
        const double err = rel(c.gpt.leaf_area, A);
        if (mu == 2.5 && nn == 50 && rs == 3.0) mu25 = err;
        if (mu == 5.0 && nn == 50 && rs == 3.0) mu5 = err;
        if (mu == 10.0 && nn == 200 && rs == 10.0) overlap = err;
      }
  EXPECT_LT(mu25, mu5);
  EXPECT_LT(std::abs(mu5), 0.02);
  EXPECT_GT(overlap, 0.03);
}

// The alpha radius of projection_2d's outline, in sampling spacings, on the
// flat 20 000-point leaf: a radius below the largest empty disc of a random
// sample (about 2 spacings) cuts holes and notches, and the area rises
// steeply to 2 spacings; from 2.5 to 6 it is flat within 1 % (a convex
// ellipse has no concavity to fill). Default 3.
TEST(AreaAlphaSweep, AreaRisesThenFlattens) {
  const double A = kPi * kA * kB;
  const Sample s = leaf(20000, 0.0, INFINITY);
  std::printf("[alpha sweep] spacings: area %%\n");
  std::vector<double> area;
  const std::vector<double> spacings = {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 6.0};
  for (double k : spacings) {
    Projection2dOptions o;
    o.alpha_spacings = k;
    area.push_back(area_projection_2d(s.cloud, o).leaf_area);
    std::printf("  %.1f: %+6.2f\n", k, 100 * rel(area.back(), A));
  }
  EXPECT_LT(area[0], 0.97 * area[3]);
  for (std::size_t i = 1; i < area.size(); ++i) EXPECT_GE(area[i], area[i - 1] - 1e-12) << spacings[i];
  EXPECT_NEAR(area[6], area[3], 0.01 * area[3]);
  EXPECT_LT(area[6], A);
}

// The facet method's parameters on the bent 20 000-point leaf (mvs-
// ornamentals III-D-3, Fig. 16-18):
//  - lambda (Fig. 18, [2, 10]; 3.0 best there): fewer triangles dropped as
//    it grows, so the area grows monotonically; on a clean synthetic leaf
//    there are no noise triangles to drop, so larger lambda is closer here
//    (Fig. 18's optimum at 3.0 comes from real margins' outliers);
//  - r (Fig. 16-17): fewer facets as it grows; more facets lose more area
//    at their seams than they gain in flatness: 61 facets at r = 1 cm on
//    this 14 cm leaf lose 10 %, 3 facets at 6.7 cm 4 % (the paper: accuracy
//    falls above 250 facets, on larger leaves);
//  - K: the neighbourhood of the normals; little effect on a clean leaf;
//  - the local k-means refinement (ours in detail): compact facets.
TEST(AreaFacetSweep, LambdaRadiusNeighboursRefinement) {
  const double A = kPi * kA * kB;
  const Sample s = leaf(20000, 0.0, 0.12);
  std::printf("[facet sweep] lambda: area %%, dropped triangles\n");
  double last = 0;
  for (double lambda : {2.0, 3.0, 5.0, 10.0}) {
    FacetDelaunayOptions o;
    o.lambda = lambda;
    const auto r = area_facet_delaunay(s.cloud, o);
    std::printf("  %4.1f: %+6.2f %zu\n", lambda, 100 * rel(r.leaf_area, A), r.dropped);
    EXPECT_GT(r.leaf_area, last) << lambda;
    EXPECT_LT(r.leaf_area, A) << lambda;
    last = r.leaf_area;
  }
  std::printf("[facet sweep] r (m): facets, area %%\n");
  std::size_t last_facets = SIZE_MAX;
  double many_facets = 0, few_facets = 0;
  for (double radius : {0.01, 0.027, 0.067, 0.18}) {
    FacetDelaunayOptions o;
    o.facet_radius = radius;
    const auto r = area_facet_delaunay(s.cloud, o);
    std::printf("  %5.3f: %4zu %+6.2f\n", radius, r.facets.size(), 100 * rel(r.leaf_area, A));
    EXPECT_LE(r.facets.size(), last_facets) << radius;
    EXPECT_GT(r.leaf_area, 0.85 * A) << radius;
    EXPECT_LT(r.leaf_area, A) << radius;
    if (radius == 0.01) many_facets = r.leaf_area;
    if (radius == 0.067) few_facets = r.leaf_area;
    last_facets = r.facets.size();
  }
  EXPECT_LT(many_facets, few_facets - 0.03 * A);
  std::printf("[facet sweep] K: facets, area %%; k-means rounds 0 vs 5\n");
  for (int k : {100, 150, 200}) {
    FacetDelaunayOptions o;
    o.neighbours = k;
    const auto r = area_facet_delaunay(s.cloud, o);
    std::printf("  K %3d: %4zu %+6.2f\n", k, r.facets.size(), 100 * rel(r.leaf_area, A));
    EXPECT_GT(r.leaf_area, 0.93 * A) << k;
  }
  for (int rounds : {0, 5}) {
    FacetDelaunayOptions o;
    o.kmeans_iterations = rounds;
    const auto r = area_facet_delaunay(s.cloud, o);
    std::printf("  k-means %d: %4zu facets %+6.2f\n", rounds, r.facets.size(), 100 * rel(r.leaf_area, A));
    EXPECT_GT(r.leaf_area, 0.93 * A) << rounds;
  }
}
