// The slab polyline of lw.cross_section and lw.cutting_plane
// (methods/common/slab_polyline.hpp): exact cases on grids and arcs, the
// move onto the plane, binning, errors, the median spacing against a
// brute-force oracle, and the sensitivity sweep that the defaults
// (slab_spacings = 1, bin_width = 0) rest on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/random.hpp"
#include "methods/common/pca.hpp"
#include "methods/common/slab_polyline.hpp"
#include "methods/lw/cross_section.hpp"
#include "support/errors.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

constexpr const char* kWhat = "length";

SlabCut cut(const std::vector<Vec3>& pts, const Vec3& a, const Vec3& b, const Vec3& n, double h, double bin = 0.0,
            bool project = true, const Vec3& leaf_normal = Vec3::Zero()) {
  return slab_polyline(pts, a, b, n, {h, bin, project, leaf_normal}, "test", kWhat);
}

// Brute-force oracle of median_neighbour_spacing: the same strided queries,
// every other point examined.
double brute_median_spacing(const std::vector<Vec3>& pts) {
  const std::size_t n = pts.size(), queries = std::min<std::size_t>(n, 2048);
  std::vector<double> d;
  for (std::size_t q = 0; q < queries; ++q) {
    const std::size_t i = q * n / queries;
    double best = INFINITY;
    for (std::size_t j = 0; j < n; ++j) {
      const double dist = (pts[j] - pts[i]).norm();
      if (dist > 0.0 && dist < best) best = dist;
    }
    if (std::isfinite(best)) d.push_back(best);
  }
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

}  // namespace

TEST(LwPlaneSlab, FlatCutIsTheChordAndProjectionRemovesTheSlabScatter) {
  // Points at x = 0.5, 1.5, ... mm alternating y = +-0.4 mm around the cut
  // plane y = 0: on the plane the polyline is the chord; left where they are
  // every 1 mm step also crosses 0.8 mm of slab, sqrt(1 + 0.64) times longer.
  std::vector<Vec3> pts;
  for (int k = 0; k < 100; ++k) pts.push_back({(k + 0.5) * 1e-3, (k % 2 ? 0.4e-3 : -0.4e-3), 0.0});
  const Vec3 a(0, 0, 0), b(0.1, 0, 0), n(0, 1, 0);
  const auto on = cut(pts, a, b, n, 0.5e-3);
  EXPECT_EQ(on.slab_points, 100u);
  EXPECT_EQ(on.polyline.size(), 102u);
  EXPECT_NEAR(on.length, 0.1, 1e-15);
  const auto off = cut(pts, a, b, n, 0.5e-3, 0.0, false);
  // 99 inner steps of sqrt(1 + 0.8^2) mm, and the two half-millimetre end
  // steps to the key points, each sqrt(0.5^2 + 0.4^2) mm.
  EXPECT_NEAR(off.length, 99 * std::sqrt(1 + 0.64) * 1e-3 + 2 * std::sqrt(0.25 + 0.16) * 1e-3, 1e-15);
}

TEST(LwPlaneSlab, ArcCutIsTheInscribedPolyline) {
  // A strip bent onto a cylinder of radius R about the y axis; the cut by
  // the plane y = 0 through both ends of the midrib picks the row t = 0,
  // the polyline inscribed in the arc: N chords of 2 R sin(ds / 2R).
  const double R = 0.1, ds = 1e-3;
  const int N = 160;
  std::vector<Vec3> pts;
  for (int i = 0; i <= N; ++i)
    for (int j = -5; j <= 5; ++j) {
      const double s = -0.08 + i * ds;
      pts.push_back({R * std::sin(s / R), j * 1e-3, R * (1 - std::cos(s / R))});
    }
  const Vec3 a = pts.front() + Vec3(0, 5e-3, 0), b = pts.back() - Vec3(0, 5e-3, 0);  // rows t = 0
  const auto c = cut(pts, a, b, Vec3(0, 1, 0), 0.4e-3);
  EXPECT_EQ(c.slab_points, static_cast<std::size_t>(N - 1));  // the ends themselves are not strictly inside
  EXPECT_NEAR(c.length, N * 2 * R * std::sin(ds / (2 * R)), 1e-14);
  EXPECT_NEAR(c.length, 0.16, 0.16 * (ds / R) * (ds / R) / 24 * 1.01);  // inscribed: short by (ds/R)^2/24
}

TEST(LwPlaneSlab, SlidingWithinTheLeafPlaneKeepsTiltedCutsOnTheLine) {
  // A flat leaf z = 0 cut through the x axis by a plane 45 degrees to it:
  // the true cut is the x axis. Sliding parallel to the leaf lands every
  // slab point on it; orthogonal projection leaves them up to h / tan(45)
  // off it, and the zigzag lengthens the polyline.
  Rng rng(3);
  std::vector<Vec3> pts;
  for (int i = 0; i < 20000; ++i) pts.push_back({rng.uniform(0, 0.1), rng.uniform(-0.02, 0.02), 0.0});
  const double phi = std::numbers::pi / 4;
  const Vec3 n(0, std::sin(phi), std::cos(phi));
  const auto slide = cut(pts, {0, 0, 0}, {0.1, 0, 0}, n, 0.3e-3, 0.0, true, Vec3::UnitZ());
  EXPECT_NEAR(slide.length, 0.1, 1e-14);
  const auto ortho = cut(pts, {0, 0, 0}, {0.1, 0, 0}, n, 0.3e-3);
  EXPECT_GT(ortho.length, 0.1 * 1.05);
  EXPECT_EQ(message_of([&] { (void)cut(pts, {0, 0, 0}, {0.1, 0, 0}, Vec3::UnitZ(), 1e-3, 0, true, Vec3::UnitZ()); }),
            "test: length: the cutting plane is parallel to the leaf plane");
}

TEST(LwPlaneSlab, BinsReplaceTheirPointsByTheMean) {
  // Noise across the surface lies in the cut plane: z = +-1 mm alternating,
  // two points per 2 mm bin, whose means lie on the axis.
  std::vector<Vec3> pts;
  for (int k = 0; k < 100; ++k) pts.push_back({(k + 0.5) * 1e-3, 0.0, (k % 2 ? 1e-3 : -1e-3)});
  const Vec3 a(0, 0, 0), b(0.1, 0, 0), n(0, 1, 0);
  const auto raw = cut(pts, a, b, n, 0.5e-3);
  EXPECT_NEAR(raw.length, 99 * std::sqrt(1 + 4) * 1e-3 + 2 * std::sqrt(0.25 + 1) * 1e-3, 1e-15);
  const auto binned = cut(pts, a, b, n, 0.5e-3, 2e-3);
  EXPECT_EQ(binned.polyline.size(), 52u);  // start, 50 bin means, end
  EXPECT_NEAR(binned.length, 0.1, 1e-15);
}

TEST(LwPlaneSlab, BadCutsGiveClearErrors) {
  std::vector<Vec3> pts = {{0.01, 0, 0}, {0.02, 0, 0}};
  const Vec3 a(0, 0, 0), b(0.1, 0, 0);
  EXPECT_EQ(message_of([&] { (void)cut(pts, a, a, Vec3::UnitY(), 1e-3); }),
            "test: length: the two key points coincide at (0, 0, 0)");
  EXPECT_EQ(message_of([&] { (void)cut(pts, a, b, Vec3::UnitX(), 1e-3); }),
            "test: length: the cutting plane is undefined (its normal is zero or along the chord)");
  EXPECT_EQ(message_of([&] { (void)cut(pts, a, b, Vec3::Zero(), 1e-3); }),
            "test: length: the cutting plane is undefined (its normal is zero or along the chord)");
  EXPECT_EQ(message_of([&] { (void)cut(pts, a, b, Vec3::UnitY(), 0.0); }),
            "test: length: slab half-width must be > 0, got 0");
  EXPECT_EQ(message_of([&] { (void)cut(pts, a + Vec3(0, 0.01, 0), b + Vec3(0, 0.01, 0), Vec3::UnitY(), 1e-3); }),
            "test: length: no leaf point within 1 mm of the cutting plane between the key points (0.1 m apart)");
  // A normal with a trace along the chord is cleaned, not refused.
  EXPECT_NEAR(cut(pts, a, b, Vec3(1e-3, 1, 0), 1e-3).length, 0.1, 1e-15);
}

TEST(LwPlaneSlab, MedianSpacingMatchesBruteForce) {
  Rng rng(9);
  std::vector<std::vector<Vec3>> clouds;
  {  // flat rectangle, 5000 points
    std::vector<Vec3> c;
    for (int i = 0; i < 5000; ++i) c.push_back({rng.uniform(0, 0.1), rng.uniform(0, 0.03), 0.0});
    clouds.push_back(c);
  }
  {  // bent noisy ellipse leaf, tilted
    EllipseLeafSpec e;
    e.bend_radius = 0.08;
    e.noise_sd = 0.0005;
    e.inclination_deg = 50;
    e.points = 6000;
    clouds.push_back(make_ellipse_leaf(e, "x").cloud.points);
  }
  {  // every point twice: the nearest *distinct* neighbour counts
    auto c = make_ellipse_leaf({}, "x").cloud.points;
    const auto copy = c;
    c.insert(c.end(), copy.begin(), copy.end());
    clouds.push_back(c);
  }
  {  // fewer points than queries, and a sliver 100 times longer than wide
    std::vector<Vec3> c;
    for (int i = 0; i < 700; ++i) c.push_back({rng.uniform(0, 1.0), rng.uniform(0, 0.01), rng.uniform(0, 1e-4)});
    clouds.push_back(c);
  }
  for (std::size_t k = 0; k < clouds.size(); ++k) {
    const auto frame = pca_frame(clouds[k], "test");
    EXPECT_DOUBLE_EQ(median_neighbour_spacing(clouds[k], frame, "test"), brute_median_spacing(clouds[k])) << k;
  }
}

TEST(LwPlaneSlab, MedianSpacingOfAUniformSampleFollowsPoisson) {
  // Uniform points of density rho on a plane: nearest-neighbour distances
  // have P(d > r) = exp(-pi rho r^2), median sqrt(ln 2 / (pi rho)). Edge
  // points (about 3 % within one spacing of the border) lengthen it by < 1 %;
  // 2048 queries give the median to about 2 %.
  Rng rng(4);
  std::vector<Vec3> pts;
  const double side = 0.1;
  const std::size_t n = 20000;
  for (std::size_t i = 0; i < n; ++i) pts.push_back({rng.uniform(0, side), rng.uniform(0, side), 0.0});
  const double rho = static_cast<double>(n) / (side * side);
  const double expected = std::sqrt(std::log(2.0) / (std::numbers::pi * rho));
  EXPECT_NEAR(median_neighbour_spacing(pts, pca_frame(pts, "test"), "test"), expected, 0.05 * expected);
}

// The sensitivity sweep behind the defaults. Ellipse leaves a = 6 cm,
// b = 3 cm, 4000 points (about 1.2 mm apart), flat and bent (R = 12 cm),
// 10 seeds each; lw.cross_section with sample key points, mean relative
// error of length and width.
//   Noise-free, the slab half-width hardly matters: the cut points lie on
//   the true cut, and the polyline errs only by chords across its gaps,
//   L g^2 / (24 R^2) for gaps g of a few mm: < 1e-4. Within 0.1 % for
//   multiples 0.25-2 and every bin width. At 4 spacings (h = 2.2 mm) the
//   bend across the width slab shows: its points sit up to h^2 / (2R) =
//   0.02 mm off the cut, about 0.3 mm apart along it, +0.2 % (within 0.5 %).
//   With 0.5 mm noise the paper's neighbour sum (bin_width = 0) is the
//   noise zigzag: neighbours about Δt = s^2 / (2h) apart along the cut
//   differ by ~ 0.7 mm across it, so the length grows with the slab
//   (measured: +4 % at 0.25 spacings, +31 % at 1, +190 % at 4). The default
//   1 spacing puts about one cut point per mean spacing along the cut (the
//   cut is resolved as finely as the cloud), and de-noising is left to the
//   bin_width option, off by default so that the default is the paper's
//   method: 5 mm bins bring every case within 1 %.
TEST(LwPlaneSlab, SensitivityOfSlabAndBinWidth) {
  std::printf("[sensitivity] lw.cross_section, mean error %% over 10 leaves (length / width)\n");
  std::printf("  noise   bend   k    | bin 0           | bin 2 mm        | bin 5 mm\n");
  for (double noise : {0.0, 0.0005})
    for (double R : {double(INFINITY), 0.12}) {
      std::vector<double> raw_length;  // bin 0, by k
      for (double k : {0.25, 0.5, 1.0, 2.0, 4.0}) {
        std::printf("  %.1fmm  %-5s %4.2f |", noise * 1e3, std::isinf(R) ? "flat" : "bent", k);
        for (double bin : {0.0, 0.002, 0.005}) {
          double el = 0, ew = 0;
          for (int i = 0; i < 10; ++i) {
            EllipseLeafSpec e;
            e.semi_length = 0.06;
            e.semi_width = 0.03;
            e.bend_radius = R;
            e.noise_sd = noise;
            e.inclination_deg = 30;
            e.azimuth_deg = 20;
            e.seed = 10 + i;
            const Sample s = make_ellipse_leaf(e, "x");
            CrossSectionOptions o;
            o.slab_spacings = k;
            o.bin_width = bin;
            const auto r = lw_cross_section(s, o);
            el += (r.leaf_length / 0.12 - 1) / 10;
            ew += (r.leaf_width / 0.06 - 1) / 10;
          }
          std::printf(" %+7.2f %+7.2f |", 100 * el, 100 * ew);
          if (noise == 0.0) {
            const double tol = k <= 2.0 ? 1e-3 : 5e-3;
            EXPECT_LT(std::abs(el), tol) << k << " " << bin;
            EXPECT_LT(std::abs(ew), tol) << k << " " << bin;
          } else if (bin == 0.005) {
            EXPECT_LT(std::abs(el), 0.01) << k;
            EXPECT_LT(std::abs(ew), 0.01) << k;
          }
          if (bin == 0.0) raw_length.push_back(el);
        }
        std::printf("\n");
      }
      if (noise > 0.0) {
        // The zigzag grows with the slab: the reason the default is not wider.
        for (std::size_t i = 1; i < raw_length.size(); ++i) EXPECT_GT(raw_length[i], raw_length[i - 1]);
        EXPECT_GT(raw_length[2], 0.15);  // k = 1: the paper's method on raw noisy points
      }
    }
}
