// area.projection_2d (methods/area/projection_2d.hpp): the alpha radius of
// its outline (AreaAlphaSweep), options checked against their table, and
// the catalogue entry's details. The analytic cases it shares with the
// other leaf methods are in leaf_exact_sweep_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "harness/run.hpp"
#include "methods/area/projection_2d.hpp"
#include "support/area_shapes.hpp"
#include "support/errors.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;
using namespace tb::test;

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

// The alpha radius of projection_2d's outline, in sampling spacings, on the
// flat 20 000-point leaf: a radius below the largest empty disc of a random
// sample (about 2 spacings) cuts holes and notches, and the area rises
// steeply to 2 spacings; from 2.5 to 6 it is flat within 1 % (a convex
// ellipse has no concavity to fill). Default 3.
TEST(AreaAlphaSweep, AreaRisesThenFlattens) {
  const double A = kPi * kSweepA * kSweepB;
  const Sample s = sweep_leaf(20000, 0.0, INFINITY);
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

TEST(AreaProjection2d, BadOptionsThrowNamingTheValue) {
  const PointCloud c = grid(21, 11, 0.001);
  Projection2dOptions p;
  p.alpha_spacings = 0.1;
  EXPECT_EQ(message_of([&] { (void)area_projection_2d(c, p); }),
            "option alpha_spacings = 0.1 is outside its valid range [0.5, 1000]");
  p = {};
  p.alpha_radius = std::nan("");
  EXPECT_EQ(message_of([&] { (void)area_projection_2d(c, p); }),
            "option alpha_radius = nan is outside its valid range [0, 10]");
  Sample s;
  s.cloud = c;
  EXPECT_EQ(run_one(builtin_methods().get("area.projection_2d"), s, {.settings = {{"alpha_spacings", "0.1"}}}).error,
            "area.projection_2d: option alpha_spacings = 0.1 is outside its valid range [0.5, 1000]");
}

// The catalogue entry's typed extras are the free function's: on the
// tilted 2 x 1 cm grid the outline is the rectangle.
TEST(AreaProjection2d, CatalogueEntryReportsTheOutlineInItsDetails) {
  Sample s;
  s.cloud = grid(21, 11, 0.001);
  const auto r = area_projection_2d(s.cloud);
  const Measurement m = builtin_methods().get("area.projection_2d").measure(s, {});
  EXPECT_DOUBLE_EQ(m.values.at(Trait::LeafArea), r.leaf_area);
  EXPECT_EQ(m.details.at("alpha_radius_m"), r.alpha_radius);
  EXPECT_EQ(m.details.at("outline_edges"), 60.0);  // 2 x (20 + 10) grid steps
  EXPECT_NEAR(m.details.at("outline_perimeter_m"), 0.06, 1e-12);
}
