// Sweeps of the leaf area and perimeter methods side by side (area.gpt_mesh,
// perimeter.boundary_edges, area.projection_2d, area.facet_delaunay,
// area.boundary_polygon) over synthetic ellipse leaves
// (tests/support/area_shapes.hpp: 14 x 7 cm, tilted 30 deg): noise 0 and
// 0.5 mm along the normal, 4000 to 50 000 points, flat and bent (R =
// 0.12 m), each method with an explicit tolerance. Each method's own
// parameter sweeps are in its test (AreaGptSweep in gpt_mesh_test.cpp,
// AreaAlphaSweep in projection_2d_test.cpp, AreaFacetSweep in
// facet_delaunay_test.cpp). Every table is printed; the numbers are quoted
// in the methods' headers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "methods/area/boundary_polygon.hpp"
#include "methods/area/facet_delaunay.hpp"
#include "methods/area/projection_2d.hpp"
#include "methods/perimeter/boundary_edges.hpp"
#include "support/area_shapes.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;
using namespace tb::test;

namespace {
constexpr double kPi = std::numbers::pi;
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
  const double A = kPi * kSweepA * kSweepB, P = ellipse_perimeter(kSweepA, kSweepB);
  for (double R : {double(INFINITY), 0.12}) {
    std::vector<double> proj_err, facet_err;
    for (std::size_t n : {4000u, 20000u, 50000u}) {
      double clean_proj = 0, clean_facet = 0, clean_bp = 0;
      for (double noise : {0.0, 0.0005}) {
        const Sample s = sweep_leaf(n, noise, R);
        const auto e = perimeter_boundary_edges(s.cloud);
        const double g = rel(e.gpt.leaf_area, A);  // the mesh area.gpt_mesh measures
        const double per = rel(e.leaf_perimeter, P);
        const double proj_area = area_projection_2d(s.cloud).leaf_area;
        const double p = rel(proj_area, sweep_shadow(R));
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
