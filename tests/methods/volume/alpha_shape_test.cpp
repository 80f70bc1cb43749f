// volume.alpha_shape (a baseline, not in the papers): exact on a cubic
// lattice on either side of its cells' circumradius; the convex hull's
// volume when alpha exceeds everything; monotone in alpha on a solid ball
// and cylinder, converging to the analytic volume; what a single-sided leaf
// encloses; a lettuce's alpha sweep against its envelope; CGAL's optimal
// alpha; bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "core/random.hpp"
#include "harness/run.hpp"
#include "methods/method.hpp"
#include "methods/volume/alpha_shape.hpp"
#include "methods/volume/convex_hull.hpp"
#include "support/errors.hpp"
#include "synthetic/analytic_leaf.hpp"
#include "synthetic/plant.hpp"
#include "synthetic/sensor_ideal.hpp"
#include "support/volume_shapes.hpp"

using namespace tb;
using tb::test::cubic_lattice;
using tb::test::ball_volume;
using tb::test::lettuce_organ_samples;
using tb::test::message_of;

namespace {

constexpr double kPi = std::numbers::pi;

// Uniform volume samples of the cylinder of radius r and height h.
std::vector<Vec3> cylinder_volume(double r, double h, std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec3> p;
  while (p.size() < n) {
    const double x = rng.uniform(-r, r), y = rng.uniform(-r, r);
    if (x * x + y * y <= r * r) p.emplace_back(x, y, rng.uniform(0, h));
  }
  return p;
}

}  // namespace

// Every Delaunay cell of a cubic lattice of spacing h has its vertices on
// the sphere of radius sqrt(3) h / 2 around its cube's centre: below that
// alpha no cell is solid (volume 0), above it every one is and the shape
// is the lattice's cube, exactly (11³ points, h = 2 mm: 8 cm³).
TEST(VolumeAlphaShape, CubicLatticeSwitchesFromNothingToTheCubeAtItsCellRadius) {
  const double h = 0.002, side = 10 * h;
  const auto p = cubic_lattice(11, h, {0.01, -0.03, 0.2});
  const double rc = std::sqrt(3.0) * h / 2;
  const auto v = alpha_shape_volumes(p, {0.5 * rc, 0.99 * rc, 1.01 * rc, 3 * rc, 100 * rc});
  EXPECT_EQ(v[0], 0.0);
  EXPECT_EQ(v[1], 0.0);
  for (std::size_t i = 2; i < v.size(); ++i) EXPECT_NEAR(v[i], side * side * side, 1e-12 * side * side * side) << i;
}

// Volume samples of a ball (R = 3 cm, sample spacing (V / n)^(1/3) = 1.8
// mm) and of a cylinder (r = 2 cm, h = 6 cm, 1.6 mm), 20000 each. The
// regularized alpha shapes are nested, so the volume never decreases with
// alpha and never exceeds the hull; at alpha = 100 m it is the hull. Not
// already at 1 m: flat slivers on the hull's boundary have circumradii
// beyond any plant's size (ball 0.999995, cylinder 0.9985 of the hull at
// 1 m). Around three sample spacings (5 mm) the shape holds 98.1 % (ball)
// and 96.4 % (cylinder: its rims erode more) of the hull; at half a
// spacing it is a sponge (< 5 %). Against the analytic
// volume the hull itself is 3 % short here (samples do not reach the
// surface), and so is every alpha shape.
TEST(VolumeAlphaShape, SolidsGrowMonotonicallyInAlphaUpToTheirHull) {
  struct Solid {
    std::vector<Vec3> points;
    double spacing;  // (V / n)^(1/3), m
  };
  const double R = 0.03, r = 0.02, h = 0.06;
  for (const auto& s : {Solid{ball_volume(R, 20000, 1), 0.0018}, Solid{cylinder_volume(r, h, 20000, 2), 0.0016}}) {
    const std::vector<double> alphas{0.5 * s.spacing, 0.002, 0.003, 0.005, 0.01, 0.02, 0.05, 1.0, 100.0};
    const auto v = alpha_shape_volumes(s.points, alphas);
    const double hull = volume_convex_hull(s.points).volume;
    for (std::size_t i = 1; i < v.size(); ++i) EXPECT_GE(v[i], v[i - 1]) << alphas[i];
    for (const double x : v) EXPECT_LE(x, hull * (1 + 1e-12));
    EXPECT_NEAR(v.back() / hull, 1.0, 1e-6);
    EXPECT_GT(v[7] / hull, 0.998);
    EXPECT_GT(v[3] / hull, 0.96);
    EXPECT_LT(v[0] / hull, 0.05);
  }
}

// A single-sided leaf (a one-layer surface sample, as every sensor gives)
// has no inside: the alpha shape of a flat, noise-free leaf encloses
// nothing (CGAL classifies its slivers exterior); with Gaussian noise of sd
// sigma along the normal it encloses the slab the noise spans, 4.3 sigma
// thick at sigma = 0.5 mm and the default alpha of 2 cm (3.9 sigma at
// 0.25 mm, 4.8 at 1 mm; 2.5 sigma at alpha = 2 mm): a noise measure, not a
// volume of the leaf or of the canopy.
TEST(VolumeAlphaShape, SingleSidedLeafEnclosesOnlyItsNoiseSlab) {
  EllipseLeafSpec e;
  e.semi_length = 0.08;
  e.semi_width = 0.04;
  e.inclination_deg = 25;
  e.azimuth_deg = 10;
  e.points = 20000;
  const double area = kPi * 0.08 * 0.04;
  const double clean = volume_alpha_shape(make_ellipse_leaf(e, "flat").cloud.points).volume;
  EXPECT_LT(clean, area * 1e-9);
  e.noise_sd = 0.0005;
  const double noisy = volume_alpha_shape(make_ellipse_leaf(e, "noisy").cloud.points).volume;
  EXPECT_NEAR(noisy / area / e.noise_sd, 4.3, 0.3);
}

// A day-71 lettuce (blades, petioles and stem, 0.25 points per mm², 41k
// points) against its volume_envelope (the convex hull of those organs'
// true meshes): the alpha sweep rises from a shell at the point spacing
// (0.3 % at 2 mm) to the hull (99.9 % of it at 2 m, the boundary slivers
// missing; the hull of the samples is 98.4 % of the envelope at this
// density). At the default 2 cm the shape spans
// the gaps between neighbouring leaves but not the rosette's bowls and the
// air around it: 40 % of the envelope; 79 % at 5 cm. (At 1 point per mm²
// the same sweep gives 0.8 %, 40.7 %, 79.8 %; it takes 7 s there.)
TEST(VolumeAlphaShape, LettuceSweepRisesFromAShellToTheEnvelope) {
  const auto [plant, cloud] = lettuce_organ_samples(71, 2.5e5);
  const double envelope = plant.truth.at(Trait::VolumeEnvelope);
  const auto v = alpha_shape_volumes(cloud.points, {0.002, 0.02, 0.05, 2.0});
  EXPECT_LT(v[0] / envelope, 0.01);
  EXPECT_NEAR(v[1] / envelope, 0.40, 0.02);
  EXPECT_NEAR(v[2] / envelope, 0.79, 0.02);
  EXPECT_NEAR(v[3] / volume_convex_hull(cloud.points).volume, 0.999, 1e-3);
  EXPECT_DOUBLE_EQ(volume_alpha_shape(cloud.points).volume, v[1]);  // the default alpha is 2 cm
}

// alpha = 0 asks CGAL for its optimal alpha: the smallest with every point
// on or inside the shape and one solid component. On a ball's volume
// samples (spacing 1.8 mm) that is 2.3 mm, and the shape, one solid, is
// still porous: 92.5 % of the hull.
TEST(VolumeAlphaShape, OptimalAlphaGivesOneSolid) {
  const double R = 0.03;
  AlphaShapeOptions o;
  o.alpha = 0;
  const auto points = ball_volume(R, 20000, 3);
  const auto r = volume_alpha_shape(points, o);
  EXPECT_EQ(r.solid_components, 1u);
  EXPECT_GT(r.alpha, 0.0018);
  EXPECT_LT(r.alpha, 2 * 0.0018);
  EXPECT_NEAR(r.volume / volume_convex_hull(points).volume, 0.925, 0.02);
}

TEST(VolumeAlphaShape, DegenerateInputAndOptionsNameTheMethod) {
  EXPECT_EQ(message_of([] { (void)volume_alpha_shape(std::vector<Vec3>(3, Vec3::Zero())); }),
            "need at least 4 points, got 3");
  std::vector<Vec3> flat;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) flat.emplace_back(0.125 * i, 0.25 * j, 0.125 * i + 0.5 * j);
  EXPECT_EQ(message_of([&] { (void)volume_alpha_shape(flat); }),
            "the 100 points are coplanar: no tetrahedron has volume");
  std::vector<Vec3> line;
  for (int i = 0; i < 10; ++i) line.emplace_back(0.01 * i, 0.0, 0.0);
  EXPECT_EQ(message_of([&] { (void)volume_alpha_shape(line); }),
            "the 10 points are collinear: no tetrahedron has volume");
  const auto ball = ball_volume(0.01, 100, 1);
  AlphaShapeOptions o;
  o.alpha = -1;
  EXPECT_EQ(message_of([&] { (void)volume_alpha_shape(ball, o); }),
            "option alpha = -1 is outside its valid range [0, 100]");
  EXPECT_EQ(message_of([&] { (void)alpha_shape_volumes(ball, {0.01, 0.0}); }),
            "alpha must be > 0 m in a sweep, got 0");
  auto bad = ball;
  bad[7].x() = std::nan("");
  EXPECT_EQ(message_of([&] { (void)volume_alpha_shape(bad); }).substr(0, 23), "a point is not finite (");
  const Method& m = builtin_methods().get("volume.alpha_shape");
  ASSERT_EQ(m.traits, std::vector<Trait>{Trait::VolumeEnvelope});
  Sample s;
  s.cloud.points = ball;
  MethodCall call;
  call.settings["alpha"] = "200";
  EXPECT_NE(message_of([&] { (void)m.measure(s, call); }).find("alpha"), std::string::npos);
  // What a user reads names the method.
  s.cloud.points = flat;
  EXPECT_EQ(run_one(m, s, {}).error, "volume.alpha_shape: the 100 points are coplanar: no tetrahedron has volume");
  s.cloud.points = line;
  EXPECT_EQ(run_one(m, s, {}).error, "volume.alpha_shape: the 10 points are collinear: no tetrahedron has volume");
}
