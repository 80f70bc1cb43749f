// volume.tetra_grid (lettuce-kinect 2.6.3, eq. 11): the grid count exact on
// a cubic lattice's cube, equal to a naive point-in-every-tetrahedron count
// for both tetrahedron sets, converging to the exact union volume (the sum
// of the short Delaunay tetrahedra, which do not overlap) with the lattice
// precision; then what it measures on leaves (nothing when flat, a shell
// when curved, the gap between two layers) and on a lettuce against
// volume_tissue; bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "core/random.hpp"
#include "harness/run.hpp"
#include "methods/common/delaunay_3d.hpp"
#include "methods/method.hpp"
#include "methods/volume/tetra_grid.hpp"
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

// Lattice points (integer multiples of p) in [lo, hi] along one axis.
std::size_t lattice_count(double lo, double hi, double p) {
  return static_cast<std::size_t>(std::floor(hi / p) - std::ceil(lo / p) + 1);
}

bool all_short(const std::vector<Vec3>& v, const std::array<std::uint32_t, 4>& t, double L) {
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (!((v[t[i]] - v[t[j]]).norm() < L)) return false;
  return true;
}

double signed_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

// The slow obvious count: every lattice point of the vertices' bounding box
// against every tetrahedron, by the signs of its four sub-volumes.
std::size_t naive_count(const std::vector<Vec3>& v, const std::vector<std::array<std::uint32_t, 4>>& tets, double p) {
  Vec3 lo = v[0], hi = v[0];
  for (const auto& x : v) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  std::size_t n = 0;
  for (double i = std::ceil(lo.x() / p); i <= std::floor(hi.x() / p); ++i)
    for (double j = std::ceil(lo.y() / p); j <= std::floor(hi.y() / p); ++j)
      for (double k = std::ceil(lo.z() / p); k <= std::floor(hi.z() / p); ++k) {
        const Vec3 q(i * p, j * p, k * p);
        for (const auto& t : tets) {
          const Vec3 &a = v[t[0]], &b = v[t[1]], &c = v[t[2]], &d = v[t[3]];
          const double s = signed_volume(a, b, c, d);
          if (s == 0) continue;
          const double w[4] = {signed_volume(q, b, c, d), signed_volume(a, q, c, d), signed_volume(a, b, q, d),
                               signed_volume(a, b, c, q)};
          if (std::all_of(w, w + 4, [&](double x) { return x * s >= 0; })) {
            ++n;
            break;
          }
        }
      }
  return n;
}

}  // namespace

// A cubic lattice of vertices (11³, h = 2 mm) with TetraEdgeLength 3.5 mm
// (> sqrt(3) h, the longest edge of a lattice cube): the short Delaunay
// tetrahedra tile the lattice's cube, and so do all 4-cliques (they stay
// inside it). The grid count is then the number of lattice points in the
// cube, per axis floor(hi / p) - ceil(lo / p) + 1, exactly, for both sets.
TEST(VolumeTetraGrid, CubeIsCountedExactly) {
  const double h = 0.002, p = 0.0005;
  const Vec3 o(0.01012, -0.03037, 0.20021);  // no lattice plane on a face
  const auto v = cubic_lattice(11, h, o);
  const Vec3 hi = o + Vec3::Constant(10 * h);
  const std::size_t exact = lattice_count(o.x(), hi.x(), p) * lattice_count(o.y(), hi.y(), p) * lattice_count(o.z(), hi.z(), p);
  for (const auto which : {TetraSet::Delaunay, TetraSet::AllCliques}) {
    const auto r = tetra_union_grid(v, 0.0035, p, which, 1e8, "test");
    EXPECT_EQ(r.grid_points, exact) << static_cast<int>(which);
    EXPECT_NEAR(r.volume, static_cast<double>(exact) * p * p * p, 1e-18);
  }
  // The count of the closed cube: 8000 cm³... (40 or 41 points per axis).
  EXPECT_NEAR(static_cast<double>(exact) * p * p * p / std::pow(10 * h, 3), 1.0, 3 * p / (10 * h));
}

// Both tetrahedron sets against the naive count on 24 random points in a
// 1.2 cm cube (TetraEdgeLength 8 mm): identical counts. The paper's set
// (every 4 points pairwise closer than 8 mm, overlaps allowed) holds the
// Delaunay subset and covers more.
TEST(VolumeTetraGrid, BothSetsMatchANaivePointInEveryTetrahedronCount) {
  Rng rng(12);
  std::vector<Vec3> v;
  for (int i = 0; i < 24; ++i) v.emplace_back(rng.uniform(0.1, 0.112), rng.uniform(-0.05, -0.038), rng.uniform(0, 0.012));
  const double L = 0.008, p = 0.0004;
  std::vector<std::array<std::uint32_t, 4>> cliques, delaunay;
  const auto n = static_cast<std::uint32_t>(v.size());
  for (std::uint32_t a = 0; a < n; ++a)
    for (std::uint32_t b = a + 1; b < n; ++b)
      for (std::uint32_t c = b + 1; c < n; ++c)
        for (std::uint32_t d = c + 1; d < n; ++d)
          if (all_short(v, {a, b, c, d}, L)) cliques.push_back({a, b, c, d});
  for (const auto& c : delaunay_3(v).cells)
    if (all_short(v, c, L)) delaunay.push_back(c);
  ASSERT_GT(cliques.size(), 3 * delaunay.size());
  const auto d = tetra_union_grid(v, L, p, TetraSet::Delaunay, 1e8, "test");
  const auto c = tetra_union_grid(v, L, p, TetraSet::AllCliques, 1e8, "test");
  EXPECT_EQ(d.tetrahedra, delaunay.size());
  EXPECT_EQ(c.tetrahedra, cliques.size());
  EXPECT_EQ(d.grid_points, naive_count(v, delaunay, p));
  EXPECT_EQ(c.grid_points, naive_count(v, cliques, p));
  EXPECT_GT(c.grid_points, d.grid_points);
}

// The short Delaunay tetrahedra do not overlap, so the volume of their
// union is the sum of theirs, exactly. On volume samples of a ball (R = 2
// cm, 3000 points, TetraEdgeLength 8 mm) the grid count converges to it:
// within the bound of a Riemann sum, sqrt(3) p S + ... (S the union's
// boundary area, the facets in one tetrahedron only), and in practice
// well inside: -2.7 % at 4 mm, -0.19 % at 2 mm, +0.015 % at 1 mm, +0.003 %
// at the paper's VolumePrecision of 0.5 mm (its Figure 9b: < 0.2 %).
TEST(VolumeTetraGrid, GridConvergesToTheExactUnionVolume) {
  const auto v = ball_volume(0.02, 3000, 5);
  const double L = 0.008;
  double exact = 0.0, boundary = 0.0;
  std::map<std::array<std::uint32_t, 3>, int> facets;
  for (const auto& c : delaunay_3(v).cells) {
    if (!all_short(v, c, L)) continue;
    exact += std::abs(signed_volume(v[c[0]], v[c[1]], v[c[2]], v[c[3]]));
    for (int k = 0; k < 4; ++k) {
      std::array<std::uint32_t, 3> f{c[(k + 1) % 4], c[(k + 2) % 4], c[(k + 3) % 4]};
      std::sort(f.begin(), f.end());
      ++facets[f];
    }
  }
  for (const auto& [f, count] : facets)
    if (count == 1) boundary += 0.5 * (v[f[1]] - v[f[0]]).cross(v[f[2]] - v[f[0]]).norm();
  EXPECT_NEAR(exact / (4.0 / 3.0 * kPi * 8e-6), 1.0, 0.1);  // most of the ball
  std::vector<double> errors;
  for (const double p : {0.004, 0.002, 0.001, 0.0005, 0.00025}) {
    const auto r = tetra_union_grid(v, L, p, TetraSet::Delaunay, 1e8, "test");
    EXPECT_LE(std::abs(r.volume - exact), std::sqrt(3.0) * p * boundary) << p;
    errors.push_back(std::abs(r.volume / exact - 1));
  }
  EXPECT_LT(errors[0], 0.03);
  EXPECT_LT(errors[3], 1e-4);
  EXPECT_LT(errors[4], errors[0]);
}

// What it measures on a leaf, whose tissue (0.3-0.6 mm for lettuce) no
// sensor sees: exactly flat points have no tetrahedron with volume (an
// error when they are exactly coplanar, 2e-5 mm when rounding tilts them);
// on a leaf bent onto an arc of radius R the tetrahedra span a shell
// proportional to the curvature (0.053 mm at R = 5 cm, 0.025 mm at 10 cm,
// 0.012 mm at 20 cm), thickened by noise (0.086 mm at 0.25 mm sd, 0.24 mm
// at 0.5 mm, R = 10 cm); two layers of points (a leaf seen from both sides)
// fill the gap between them: 0.9 x the gap for gaps of 3-6 mm, nothing
// beyond TetraEdgeLength (10 mm).
TEST(VolumeTetraGrid, OnLeavesItMeasuresAShellNotTissue) {
  TetraGridOptions delaunay;  // the measurements of the header's Delaunay set
  delaunay.tetrahedra = 0;
  EllipseLeafSpec e;
  e.semi_length = 0.06;
  e.semi_width = 0.03;
  e.points = 20000;
  const double area = kPi * 0.06 * 0.03;
  const auto flat = message_of([&] { (void)volume_tetra_grid(make_ellipse_leaf(e, "flat").cloud.points, delaunay); });
  EXPECT_EQ(flat.substr(0, 23), "volume.tetra_grid: the ");
  EXPECT_NE(flat.find(" points are coplanar: no tetrahedron has volume"), std::string::npos);
  e.inclination_deg = 30;
  e.azimuth_deg = 20;
  EXPECT_LT(volume_tetra_grid(make_ellipse_leaf(e, "tilted").cloud.points, delaunay).volume / area, 1e-7);
  e.bend_radius = 0.1;
  const double bent10 = volume_tetra_grid(make_ellipse_leaf(e, "bent").cloud.points, delaunay).volume / area;
  e.bend_radius = 0.05;
  const double bent5 = volume_tetra_grid(make_ellipse_leaf(e, "bent").cloud.points, delaunay).volume / area;
  EXPECT_GT(bent10, 0.0);
  EXPECT_LT(bent10, 5e-5);  // the leaf's own tissue would be 0.3-0.6 mm
  EXPECT_NEAR(bent5 / bent10, 2.0, 0.3);

  for (const double gap : {0.003, 0.004, 0.006, 0.01}) {
    EllipseLeafSpec top = e, bottom = e;
    top.bend_radius = bottom.bend_radius = INFINITY;
    top.centre = Vec3(0, 0, gap);
    bottom.seed = 2;
    auto p = make_ellipse_leaf(bottom, "bottom").cloud.points;
    const auto q = make_ellipse_leaf(top, "top").cloud.points;
    p.insert(p.end(), q.begin(), q.end());
    const double normal_gap = gap * std::cos(30 * kPi / 180);  // the layers are tilted by 30°: the gap is vertical
    const double thickness = volume_tetra_grid(p, delaunay).volume / area;
    if (gap < 0.008) {
      EXPECT_NEAR(thickness / normal_gap, 0.9, 0.05) << gap;
    } else {
      EXPECT_LT(thickness, 0.05 * normal_gap) << gap;
    }
  }
}

// A lettuce (ideal sensor, 1 point per mm², blades, petioles and stem)
// against its volume_tissue (blade area x thickness + petioles): the
// Delaunay set gives 1.27 times the tissue at day 28 (1.81 at day 50, 1.68
// at day 71), and the paper's overlapping set 30 % more (20 % at days 50
// and 71). What fills it is the shell of the leaves'
// curvature and the air between stacked inner leaves closer than 8 mm, not
// tissue (the points lie on the surfaces); that it lands near the tissue
// volume is a coincidence of lettuce geometry, which a per-plant factor
// (the paper's fitted models) absorbs. On noisy scans the shell thickens
// with the noise (see the header).
TEST(VolumeTetraGrid, LettuceMeasuresItsShellAgainstTheTissueVolume) {
  const auto [plant, cloud] = lettuce_organ_samples(28, 1e6);
  const double tissue = plant.truth.at(Trait::VolumeTissue);
  TetraGridOptions delaunay;
  delaunay.tetrahedra = 0;
  const auto d = volume_tetra_grid(cloud.points, delaunay);
  TetraGridOptions all;  // the default: the paper's overlapping set
  EXPECT_EQ(all.tetrahedra, 1);
  const auto c = volume_tetra_grid(cloud.points, all);
  EXPECT_NEAR(d.volume / tissue, 1.27, 0.1);
  EXPECT_NEAR(c.volume / d.volume, 1.30, 0.05);
  EXPECT_LT(d.volume, 0.2 * plant.truth.at(Trait::VolumeEnvelope));
}

TEST(VolumeTetraGrid, DegenerateInputAndOptionsNameTheMethod) {
  const auto ball = ball_volume(0.01, 200, 1);
  EXPECT_EQ(message_of([&] { (void)tetra_union_grid(std::vector<Vec3>(3, Vec3::Zero()), 0.008, 0.0005, TetraSet::Delaunay, 1e8, "volume.tetra_grid"); }),
            "volume.tetra_grid: need at least 4 points, got 3");
  EXPECT_EQ(message_of([&] { (void)tetra_union_grid(ball, 0.008, 0.0, TetraSet::Delaunay, 1e8, "volume.tetra_grid"); }),
            "volume.tetra_grid: volume_precision must be > 0 m, got 0");
  EXPECT_EQ(message_of([&] { (void)tetra_union_grid(ball, 0.02, 0.0005, TetraSet::AllCliques, 1000, "volume.tetra_grid"); }),
            "volume.tetra_grid: more than max_tetrahedra 1e+03 tetrahedra of pairwise close points (the paper's "
            "overlapping set); use tetrahedra=0 or fewer points");
  std::vector<Vec3> far = ball;
  far.push_back(Vec3(2.0, 2.0, 2.0));
  EXPECT_EQ(message_of([&] { (void)tetra_union_grid(far, 0.008, 1e-5, TetraSet::Delaunay, 1e8, "volume.tetra_grid"); })
                .substr(0, 32),
            "volume.tetra_grid: a lattice of ");
  auto err = [&](auto set) {
    TetraGridOptions o;
    set(o);
    return message_of([&] { (void)volume_tetra_grid(ball, o); });
  };
  EXPECT_EQ(err([](auto& o) { o.tetra_edge_length = 0; }),
            "option tetra_edge_length = 0 is outside its valid range [1e-05, 0.2]");
  EXPECT_EQ(err([](auto& o) { o.volume_precision = 0.1; }),
            "option volume_precision = 0.1 is outside its valid range [1e-05, 0.05]");
  EXPECT_EQ(err([](auto& o) { o.tetrahedra = 2; }), "option tetrahedra = 2 is outside its valid range [0, 1]");
  EXPECT_EQ(err([](auto& o) { o.max_tetrahedra = 0; }),
            "option max_tetrahedra = 0 is outside its valid range [1, 10000000000]");
  EXPECT_EQ(err([](auto& o) { o.point_spacing = 1; }),
            "option point_spacing = 1 is outside its valid range [1e-05, 0.05]");
  const Method& m = builtin_methods().get("volume.tetra_grid");
  ASSERT_EQ(m.traits, std::vector<Trait>{Trait::VolumeTissue});
  EXPECT_EQ(m.level, Level::Plant);
  // What a user reads names the method.
  Sample s;
  s.cloud.points = ball;
  EXPECT_EQ(run_one(m, s, {.settings = {{"tetrahedra", "2"}}}).error,
            "volume.tetra_grid: option tetrahedra = 2 is outside its valid range [0, 1]");
}
