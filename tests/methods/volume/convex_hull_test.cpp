// volume.convex_hull (a baseline, not in the papers): exact on a cube and
// on a prism whose rim vertices are given, converging from below on random
// cylinder samples, equal to PCL's (qhull's) hull volume on a sphere with
// the deficit an inscribed polyhedron must have, and against the synthetic
// lettuce's volume_envelope (the truth's own definition); then bad input.
#include <gtest/gtest.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/convex_hull.h>

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "core/random.hpp"
#include "harness/run.hpp"
#include "methods/method.hpp"
#include "methods/volume/convex_hull.hpp"
#include "support/errors.hpp"
#include "synthetic/plant.hpp"
#include "synthetic/sensor_ideal.hpp"
#include "support/quiet_stderr.hpp"
#include "support/volume_shapes.hpp"

using namespace tb;
using tb::test::QuietStderr;
using tb::test::lettuce_organ_samples;
using tb::test::message_of;

namespace {

constexpr double kPi = std::numbers::pi;


// Uniform points on the surface (surface = true) or in the volume of the
// cube [o, o + s]³, plus its 8 corners.
std::vector<Vec3> cube_points(double s, const Vec3& o, std::size_t n, bool surface, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec3> p;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 q(rng.uniform(0, s), rng.uniform(0, s), rng.uniform(0, s));
    if (surface) q[static_cast<int>(rng.below(3))] = rng.below(2) ? s : 0.0;
    p.push_back(o + q);
  }
  for (int c = 0; c < 8; ++c) p.push_back(o + s * Vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1));
  return p;
}

// Uniform points on the side and caps of the cylinder of radius r, height h.
std::vector<Vec3> cylinder_surface(double r, double h, std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec3> p;
  const double side = 2 * kPi * r * h, cap = kPi * r * r;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = rng.uniform(0, 2 * kPi);
    if (rng.uniform() * (side + 2 * cap) < side) {
      p.emplace_back(r * std::cos(t), r * std::sin(t), rng.uniform(0, h));
    } else {
      const double rho = r * std::sqrt(rng.uniform());
      p.emplace_back(rho * std::cos(t), rho * std::sin(t), rng.below(2) ? h : 0.0);
    }
  }
  return p;
}

// n points spread evenly on the sphere of radius R (Fibonacci lattice).
std::vector<Vec3> fibonacci_sphere(double R, std::size_t n) {
  std::vector<Vec3> p;
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 1 - (2 * static_cast<double>(i) + 1) / static_cast<double>(n), rho = std::sqrt(1 - z * z);
    p.emplace_back(R * rho * std::cos(golden * i), R * rho * std::sin(golden * i), R * z);
  }
  return p;
}

double qhull_volume(const std::vector<Vec3>& points) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : points) cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  pcl::ConvexHull<pcl::PointXYZ> hull;
  hull.setInputCloud(cloud);
  hull.setComputeAreaVolume(true);
  hull.setDimension(3);
  pcl::PointCloud<pcl::PointXYZ> out;
  const QuietStderr quiet;
  hull.reconstruct(out);
  return hull.getTotalVolume();
}

}  // namespace

// The cube's 8 corners among surface or volume samples: the hull is the cube.
TEST(VolumeConvexHull, CubeIsExact) {
  for (const bool surface : {true, false}) {
    const auto r = volume_convex_hull(cube_points(0.1, {0.3, -0.2, 0.05}, 5000, surface, 2));
    EXPECT_NEAR(r.volume, 1e-3, 1e-3 * 1e-12) << surface;
    EXPECT_EQ(r.hull_vertices, 8u) << surface;  // points on the faces are not extreme
  }
}

// A cylinder's rim given as 64 evenly spaced points on each end circle, and
// 3000 random points inside the prism they span: the hull is that prism,
// (N / 2) r² sin(2 pi / N) h, exactly. Random surface samples instead
// (side and caps): the hull converges to pi r² h from below: -0.45 % at
// 1e3 points, -0.018 % at 1e4, -0.0009 % at 1e5 (the hull's rims are the
// extreme side samples; their angular gaps and the heights they miss
// shrink with n).
TEST(VolumeConvexHull, CylinderRimGivesThePrismAndSamplesConvergeFromBelow) {
  const double r = 0.04, h = 0.1;
  const int N = 64;
  std::vector<Vec3> p;
  for (int k = 0; k < N; ++k)
    for (const double z : {0.0, h}) p.emplace_back(r * std::cos(2 * kPi * k / N), r * std::sin(2 * kPi * k / N), z);
  Rng rng(4);
  for (int i = 0; i < 3000; ++i) {
    const double t = rng.uniform(0, 2 * kPi), rho = 0.99 * r * std::cos(kPi / N) * std::sqrt(rng.uniform());
    p.emplace_back(rho * std::cos(t), rho * std::sin(t), rng.uniform(0, h));
  }
  const double prism = N / 2.0 * r * r * std::sin(2 * kPi / N) * h;
  EXPECT_NEAR(volume_convex_hull(p).volume, prism, prism * 1e-12);
  const double exact = kPi * r * r * h;
  double last = -1;
  for (const std::size_t n : {1000u, 10000u, 100000u}) {
    const double e = volume_convex_hull(cylinder_surface(r, h, n, 7)).volume / exact - 1;
    EXPECT_LT(e, 0.0) << n;
    if (last < 0) {
      EXPECT_GT(e, last) << n;
    }
    last = e;
  }
  EXPECT_GT(last, -2e-5);
}

// A polyhedron inscribed in a sphere through n evenly spread vertices has
// about 2n facets; were they equilateral with circumradius rho, rho² =
// 8 pi R² / (3 sqrt(3) n), the shell between facet and sphere would be
// 3 rho² / (8 R) deep on average and the hull would fall short of the ball
// by sqrt(3) pi / n. Unequal facets reach deeper, so that is a lower bound:
// Fibonacci spheres of 500-20000 points fall short by 1.065-1.085 times it
// (the 1 / n law holds). The volume equals qhull's (PCL ConvexHull) on the
// same float-rounded coordinates to 1e-8 (qhull merges nearly coplanar
// facets within its own precision: 4e-9 at 500 points).
TEST(VolumeConvexHull, SphereFallsShortAsAnInscribedPolyhedronMustAndMatchesQhull) {
  const double R = 0.07, ball = 4.0 / 3.0 * kPi * R * R * R;
  for (const std::size_t n : {500u, 2000u, 20000u}) {
    auto p = fibonacci_sphere(R, n);
    for (auto& v : p) v = v.cast<float>().cast<double>();
    const double v = volume_convex_hull(p).volume;
    const double deficit = 1 - v / ball, model = std::sqrt(3.0) * kPi / static_cast<double>(n);
    EXPECT_GT(deficit / model, 1.0) << n;
    EXPECT_LT(deficit / model, 1.1) << n;
    EXPECT_NEAR(v / qhull_volume(p), 1.0, 1e-8) << n;
  }
}

// The synthetic truth's volume_envelope is the convex hull of the true
// meshes of blades, petioles and stem above the soil (plant_truth.hpp).
// Surface samples of those organs lie inside it, so the method can only
// fall short, by the sampling's miss at the extreme vertices: -0.6 % on a
// day-71 lettuce at 1 point per mm².
TEST(VolumeConvexHull, LettuceFallsJustShortOfItsEnvelope) {
  const auto [plant, cloud] = lettuce_organ_samples(71, 1e6);
  const double truth = plant.truth.at(Trait::VolumeEnvelope);
  const double v = volume_convex_hull(cloud.points).volume;
  EXPECT_LE(v, truth * (1 + 1e-9));
  EXPECT_GT(v, truth * 0.985);
}

TEST(VolumeConvexHull, DegenerateInputNamesTheMethod) {
  EXPECT_EQ(message_of([] { (void)volume_convex_hull(std::vector<Vec3>(3, Vec3::Zero())); }),
            "need at least 4 points, got 3");
  std::vector<Vec3> flat;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) flat.emplace_back(0.125 * i, 0.25 * j, 0.125 * i + 0.5 * j);  // a tilted plane, exact in binary
  EXPECT_EQ(message_of([&] { (void)volume_convex_hull(flat); }),
            "the 100 points are coplanar: the hull has no volume");
  std::vector<Vec3> same(10, Vec3(1, 2, 3));
  EXPECT_EQ(message_of([&] { (void)volume_convex_hull(same); }),
            "the 10 points are coplanar: the hull has no volume");
  auto nan = cube_points(0.1, Vec3::Zero(), 10, false, 1);
  nan[3].z() = INFINITY;
  EXPECT_EQ(message_of([&] { (void)volume_convex_hull(nan); }).substr(0, 23), "a point is not finite (");
  // What a user reads names the method.
  Sample s;
  s.cloud.points = flat;
  EXPECT_EQ(run_one(builtin_methods().get("volume.convex_hull"), s, {}).error,
            "volume.convex_hull: the 100 points are coplanar: the hull has no volume");
}

TEST(VolumeConvexHull, RegisteredMethodEstimatesTheEnvelope) {
  const Method& m = builtin_methods().get("volume.convex_hull");
  ASSERT_EQ(m.traits, std::vector<Trait>{Trait::VolumeEnvelope});
  EXPECT_EQ(m.level, Level::Plant);
  Sample s;
  s.cloud.points = cube_points(0.1, Vec3::Zero(), 1000, false, 1);
  s.cloud.labels.assign(s.cloud.points.size(), 2);  // all leaf
  s.cloud.labels[0] = organ::pot;                   // an interior point: dropped, no change
  const Measurement out = m.measure(s, {});
  EXPECT_NEAR(out.values.at(Trait::VolumeEnvelope), 1e-3, 1e-15);
  EXPECT_EQ(out.details.at("plant_points"), static_cast<double>(s.cloud.size() - 1));
  EXPECT_EQ(out.details.at("cloud_points"), static_cast<double>(s.cloud.size()));
  std::vector<Vec3> kept(s.cloud.points.begin() + 1, s.cloud.points.end());
  const auto r = volume_convex_hull(kept);
  EXPECT_EQ(out.details.at("hull_vertices"), static_cast<double>(r.hull_vertices));
  EXPECT_EQ(out.details.at("hull_faces"), static_cast<double>(r.hull_faces));
}
