// lw.boundary_polygon (corn-tof 2.4.2, Alg. 4): a hand-sized polygon, the
// flat ellipse whose polygon area is pi a b and whose half-perimeter is
// half the ellipse's perimeter (not 2a: a strap-leaf approximation), the
// strap leaf where it is the length, bending, density and strip width, and
// errors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/random.hpp"
#include "methods/lw/boundary_polygon.hpp"
#include "support/errors.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

constexpr double kPi = std::numbers::pi;

// Concentric rings of an ellipse, the outermost its boundary (720 points,
// 0.4 mm apart for a = 6 cm), tilted and moved.
PointCloud ellipse_rings(double a, double b) {
  PointCloud c;
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  for (int ring = 1; ring <= 40; ++ring)
    for (int k = 0; k < 720; ++k) {
      const double th = 2 * kPi * k / 720.0, f = ring / 40.0;
      c.points.push_back(rot * Vec3(f * a * std::cos(th), f * b * std::sin(th), 0) + Vec3(0.2, 0.1, 1.0));
    }
  return c;
}

Sample random_ellipse(double a, double b, double R, std::size_t points, std::uint64_t seed = 1) {
  EllipseLeafSpec e;
  e.semi_length = a;
  e.semi_width = b;
  e.bend_radius = R;
  e.inclination_deg = 35;
  e.azimuth_deg = 50;
  e.points = points;
  e.seed = seed;
  return make_ellipse_leaf(e, "x");
}

}  // namespace

TEST(LwBoundaryPolygon, HandPolygonFollowsAlgorithmFour) {
  // A diamond of four points, 2 cm by 1 cm, strips of 4 mm: strips 0, 2 and
  // the last hold points. Polygon: start (0,0), minima (0,0) (1,-.5) (2,0),
  // end (2,0), maxima back (2,0) (1,.5) (0,0): perimeter 4 sqrt(1.25) cm
  // (the repeated points add zero-length edges), area 1 cm^2.
  PointCloud c;
  c.points = {{0, 0, 0}, {0.01, -0.005, 0}, {0.01, 0.005, 0}, {0.02, 0, 0}};
  BoundaryPolygonOptions o;
  o.strip_width = 0.004;
  o.min_strip_spacings = 0;  // Alg. 4 as printed: four points are "sparse"
  const auto r = lw_boundary_polygon(c, o);
  EXPECT_EQ(r.strips, 3u);
  EXPECT_EQ(r.polygon.size(), 8u);
  EXPECT_NEAR(r.perimeter, 4 * std::sqrt(1.25) * 0.01, 1e-15);
  EXPECT_NEAR(r.leaf_length, 2 * std::sqrt(1.25) * 0.01, 1e-15);
  EXPECT_NEAR(r.leaf_area, 1e-4, 1e-18);
}

// The ellipse's boundary is in the cloud: every strip's extremes are on it,
// so the polygon is convex and inscribed in the ellipse. Its perimeter is
// then at most the ellipse's (convex curves: the inner one is shorter); it
// falls short by the chords cut across the margin, largest at the tips,
// where one strip spans a lateral rise of 2 b sqrt(2 t / a) = 7.7 mm: a
// circular segment of about kappa l^3 / 12 (kappa = a / b^2 = 67 /m) per
// tip edge, 2.5e-6 m^2 each; 4 of them are 0.2 % of the area, and the
// perimeter loses less. Half the perimeter is half the ellipse's, 1.21 x 2a
// at b = a / 2: the strap-leaf approximation is not the length of a broad
// leaf.
TEST(LwBoundaryPolygon, FlatEllipseAreaIsPiAbAndHalfPerimeterIsNotTheLength) {
  const double a = 0.06, b = 0.03;
  const auto r = lw_boundary_polygon(ellipse_rings(a, b));
  const double P = ellipse_perimeter(a, b), A = kPi * a * b;
  std::printf("[boundary polygon, rings] area %.6g (pi a b %.6g), half perimeter %.6g (P/2 %.6g, 2a %.6g)\n",
              r.leaf_area, A, r.leaf_length, P / 2, 2 * a);
  EXPECT_NEAR(r.leaf_area, A, 0.003 * A);
  EXPECT_LT(r.leaf_area, A);
  EXPECT_LE(r.leaf_length, P / 2);
  EXPECT_NEAR(r.leaf_length, P / 2, 0.002 * P / 2);
  EXPECT_GT(r.leaf_length, 1.2 * 2 * a);
}

// A random uniform sample: each strip's extremes fall short of the margin by
// about 1 / (rho t) (the mean gap to the first point of a strip-wide band),
// 0.06 mm at 50 000 points (rho = 8.8e6 /m^2), so the area loses about
// P x 0.06 mm = 0.3 % on the flanks, more where the margin crosses the
// strips obliquely near the tips, on top of the 0.2 % the tips' chords cut
// off (the rings case): measured 0.7 %, within 1.5 %. The perimeter gains
// the zigzag of those shortfalls between neighbouring strips, sqrt(t^2 +
// dv^2) per step with dv of the same size, and loses the inscribed chords:
// within 1 %. At 4000 points the shortfalls are 0.7 mm, a third of a strip,
// and the zigzag lengthens the perimeter by several per cent: a sparse cloud
// lengthens the half-perimeter, which converges from above with density.
TEST(LwBoundaryPolygon, DenseSampleConvergesSparseSampleZigzags) {
  const double a = 0.06, b = 0.03, P = ellipse_perimeter(a, b), A = kPi * a * b;
  const auto dense = lw_boundary_polygon(random_ellipse(a, b, INFINITY, 50000).cloud);
  EXPECT_LT(dense.leaf_area, A);
  EXPECT_GT(dense.leaf_area, 0.985 * A);
  EXPECT_NEAR(dense.leaf_length, P / 2, 0.01 * P / 2);
  std::vector<double> half;
  std::printf("[boundary polygon, density] points: half perimeter / (P/2), area / (pi a b)\n");
  for (std::size_t n : {4000u, 16000u, 64000u, 256000u}) {
    const auto r = lw_boundary_polygon(random_ellipse(a, b, INFINITY, n).cloud);
    std::printf("  %7zu: %.4f %.4f\n", n, r.leaf_length / (P / 2), r.leaf_area / A);
    EXPECT_GT(r.leaf_length, P / 2 * 0.99) << n;
    EXPECT_LT(r.leaf_area, A) << n;
    half.push_back(r.leaf_length);
  }
  EXPECT_GT(half[0], 1.03 * P / 2);  // 4000 points: the zigzag
  EXPECT_GT(half[0], half[1]);
  EXPECT_GT(half[1], half[2]);
}

// Bent along its length onto radius R, the strips lie across the bend: the
// polygon's 3-D edges follow the margin, its quads the surface, short only
// by the chords between strips, (t / R)^2 / 24 ~ 1e-5. Area and half
// perimeter match the flat leaf's within the dense sample's tolerances;
// the half-perimeter is still not 2a.
TEST(LwBoundaryPolygon, BentEllipseFollowsTheBend) {
  const double a = 0.06, b = 0.03, P = ellipse_perimeter(a, b), A = kPi * a * b;
  const auto r = lw_boundary_polygon(random_ellipse(a, b, 0.1, 50000).cloud);
  EXPECT_LT(r.leaf_area, A);
  EXPECT_GT(r.leaf_area, 0.985 * A);
  EXPECT_NEAR(r.leaf_length, P / 2, 0.01 * P / 2);
  EXPECT_GT(r.leaf_length, 1.2 * 2 * a);
}

// A strap: b = a / 10. Half the perimeter is 2a E(e) = 1.016 x 2a: here the
// approximation is the length within 2 %, as corn-tof meant it for maize.
TEST(LwBoundaryPolygon, StrapLeafHalfPerimeterIsTheLength) {
  const double a = 0.15, b = 0.015;
  const auto r = lw_boundary_polygon(random_ellipse(a, b, INFINITY, 50000).cloud);
  EXPECT_NEAR(r.leaf_length, 2 * a, 0.02 * 2 * a);
  EXPECT_NEAR(ellipse_perimeter(a, b) / 2, 2 * a * 1.016, 1e-3 * 2 * a);
}

// t_x = 2 mm (corn-tof 3.4) on the dense flat ellipse against finer and
// coarser strips: finer ones hold fewer points each, so their extremes fall
// shorter of the margin and zigzag more (the half-perimeter falls
// monotonically with t, +12 % at 0.5 mm); coarser ones cut more off the
// tips (area -2 % at 8 mm). At 2 mm both are within 1 % at this density
// (about 8 points per mm^2): the paper's value suits dense MLS-resampled
// clouds, and sparser clouds want wider strips.
TEST(LwBoundaryPolygon, StripWidthSensitivity) {
  const double a = 0.06, b = 0.03, P = ellipse_perimeter(a, b), A = kPi * a * b;
  const Sample s = random_ellipse(a, b, INFINITY, 50000);
  std::printf("[boundary polygon, t_x] strip width: half perimeter / (P/2), area / (pi a b)\n");
  std::vector<double> half, area;
  for (double t : {0.0005, 0.001, 0.002, 0.004, 0.008}) {
    BoundaryPolygonOptions o;
    o.strip_width = t;
    const auto r = lw_boundary_polygon(s.cloud, o);
    std::printf("  %.1f mm: %.4f %.4f\n", t * 1e3, r.leaf_length / (P / 2), r.leaf_area / A);
    EXPECT_NEAR(r.leaf_area, A, 0.03 * A) << t;
    half.push_back(r.leaf_length);
    area.push_back(r.leaf_area);
  }
  for (std::size_t i = 1; i < half.size(); ++i) EXPECT_LT(half[i], half[i - 1]) << i;
  EXPECT_NEAR(half[2], P / 2, 0.01 * P / 2);
  EXPECT_NEAR(area[2], A, 0.01 * A);
  EXPECT_LT(area[4], area[2]);
}

TEST(LwBoundaryPolygon, ErrorsNameTheMethod) {
  PointCloud c;
  c.points = {{0, 0, 0}, {200, 0.5, 0}, {100, -0.5, 0}};
  BoundaryPolygonOptions o;
  o.strip_width = 1e-5;
  o.min_strip_spacings = 0;
  EXPECT_EQ(message_of([&] { (void)lw_boundary_polygon(c, o); }),
            "lw.boundary_polygon: strip_width 1e-05 m gives 2e+07 strips over the leaf's 200 m (at most 1e+07)");
  // Options outside their table's ranges, as a C++ caller may fill them in.
  o.strip_width = 0.0;
  EXPECT_EQ(message_of([&] { (void)lw_boundary_polygon(c, o); }),
            "option strip_width = 0 is outside its valid range [1e-05, 1]");
  o.strip_width = 1000;
  EXPECT_EQ(message_of([&] { (void)lw_boundary_polygon(c, o); }),
            "option strip_width = 1000 is outside its valid range [1e-05, 1]");
  // A leaf shorter than one strip: one strip, the polygon start, its
  // extremes, end.
  PointCloud short_leaf;
  short_leaf.points = {{0, 0, 0}, {0.2, 0.0005, 0}, {0.1, -0.0005, 0}};
  o.strip_width = 1.0;
  EXPECT_EQ(lw_boundary_polygon(short_leaf, o).strips, 1u);
}
