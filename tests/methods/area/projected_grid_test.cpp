// area.projected_grid (lettuce-kinect 2.6.2, eq. 10): the grid count against
// the exact area of the union of the projected triangles (CGAL,
// synthetic/plant_truth.hpp) on overlapping triangles and on a lettuce's
// true blades, with its precision sweep; the lattice's anchoring and bias;
// then the whole method on a tilted disk and a lettuce against their exact
// projected area, the sample's up direction, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "core/random.hpp"
#include "harness/run.hpp"
#include "methods/area/projected_grid.hpp"
#include "methods/method.hpp"
#include "support/errors.hpp"
#include "synthetic/analytic_leaf.hpp"
#include "synthetic/plant.hpp"
#include "synthetic/plant_truth.hpp"
#include "synthetic/sensor_ideal.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

constexpr double kPi = std::numbers::pi;

// `n` random triangles (edges up to 2 cm, random heights and tilts) in a
// 6 cm square: a heap of overlaps, as a canopy's projection is.
TriangleMesh triangle_heap(int n, std::uint64_t seed) {
  Rng rng(seed);
  TriangleMesh m;
  for (int t = 0; t < n; ++t) {
    const Vec3 c(rng.uniform(0, 0.06), rng.uniform(0, 0.06), rng.uniform(0, 0.1));
    for (int k = 0; k < 3; ++k) m.vertices.push_back(c + Vec3(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01)));
    m.faces.push_back({3 * t, 3 * t + 1, 3 * t + 2});
  }
  return m;
}

double projected_perimeter(const TriangleMesh& m) {
  double p = 0;
  for (const auto& f : m.faces)
    for (int k = 0; k < 3; ++k) p += (m.vertices[f[k]] - m.vertices[f[(k + 1) % 3]]).head<2>().norm();
  return p;
}

}  // namespace

// The count is a Riemann sum of the union's indicator: a lattice cell
// (side p, centred on its point) that the union's boundary does not cross
// is wholly in or out, so |N p² - A| is at most the area within p / sqrt(2)
// of the boundary, <= sqrt(2) p L + pi p² / 2 per polygon, L the boundary's
// length (bounded here by the triangles' perimeters). 150 overlapping
// triangles against CGAL's exact union: within that bound at every
// precision, and in practice far inside it (the boundary errors have
// alternating signs): |error| < 0.2 % from p = 1 mm down.
TEST(PlantAreaProjectedGrid, CountMatchesTheExactUnionOfOverlappingTriangles) {
  const auto heap = triangle_heap(150, 4);
  const double exact = projected_union_area({&heap});
  double sum_of_areas = 0;
  for (const auto& f : heap.faces) {
    const Vec3 u = heap.vertices[f[1]] - heap.vertices[f[0]], v = heap.vertices[f[2]] - heap.vertices[f[0]];
    sum_of_areas += 0.5 * std::abs(u.x() * v.y() - u.y() * v.x());
  }
  ASSERT_LT(exact, 0.7 * sum_of_areas);  // the overlaps are real
  const double L = projected_perimeter(heap);
  for (const double p : {0.004, 0.002, 0.001, 0.0005, 0.00025}) {
    const auto g = projected_grid_area(heap, p, "test");
    EXPECT_LE(std::abs(g.area - exact), std::sqrt(2.0) * p * L + kPi * p * p / 2 * 150) << p;
    if (p <= 0.001) {
      EXPECT_LT(std::abs(g.area / exact - 1), 0.002) << p;
    }
  }
}

// The paper's precision study (Figure 9a): the error "almost stopped
// decreasing" below 0.001 m and was < 0.2 % there, against a 0.0001 m
// reference. Against the exact union of a day-50 lettuce's true blades
// (folds, overlaps and all): -0.005 % at 4 mm, +0.026 % at 1 mm, +0.007 %
// at 0.5 mm. The lattice is never this method's accuracy problem.
TEST(PlantAreaProjectedGrid, LettuceBladesAtThePapersPrecisionAreWithinPointTwoPercent) {
  Rng rng(7 + 50);
  const auto plant = build_plant(random_plant_spec({PlantKind::Lettuce, 50, 0}, rng));
  std::vector<const TriangleMesh*> blades;
  TriangleMesh all;
  for (const auto& l : plant.leaves) {
    blades.push_back(&l.blade);
    const auto base = static_cast<std::int32_t>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), l.blade.vertices.begin(), l.blade.vertices.end());
    for (auto f : l.blade.faces) all.faces.push_back({f[0] + base, f[1] + base, f[2] + base});
  }
  const double exact = projected_union_area(blades);
  EXPECT_NEAR(exact, plant.truth.at(Trait::ProjectedLeafArea), 1e-12);
  const double e4 = std::abs(projected_grid_area(all, 0.004, "test").area / exact - 1);
  const double e1 = std::abs(projected_grid_area(all, 0.001, "test").area / exact - 1);
  const double e05 = std::abs(projected_grid_area(all, 0.0005, "test").area / exact - 1);
  EXPECT_LT(e4, 0.002);
  EXPECT_LT(e1, 0.001);  // the paper's claim: < 0.2 %
  EXPECT_LT(e05, 0.001);
}

// The lattice is anchored at the origin (points at integer multiples of the
// spacing) and counts points on a triangle's edge as inside: a square on
// lattice lines, side 10 p, holds 11² points (21 % too many), the same
// square shifted by p / 2 exactly 10². Over random shifts the count is
// unbiased: the expected number of lattice points in a randomly placed
// region is its area / p².
TEST(PlantAreaProjectedGrid, LatticeIsAnchoredAtTheOriginAndUnbiasedOverShifts) {
  const double p = 0.001;
  auto square = [](double x0, double y0, double side) {
    TriangleMesh m;
    m.vertices = {{x0, y0, 0}, {x0 + side, y0, 0}, {x0 + side, y0 + side, 0}, {x0, y0 + side, 0}};
    m.faces = {{0, 1, 2}, {0, 2, 3}};
    return m;
  };
  EXPECT_EQ(projected_grid_area(square(0.0, 0.0, 10 * p), p, "test").grid_points, 121u);
  EXPECT_EQ(projected_grid_area(square(0.0005, 0.0005, 10 * p), p, "test").grid_points, 100u);
  EXPECT_EQ(projected_grid_area(square(0.0105, -0.0205, 10 * p), p, "test").grid_points, 100u);
  // A disk of radius 7.3 mm (a 64-gon) at 400 random shifts.
  TriangleMesh disk;
  disk.vertices.push_back(Vec3::Zero());
  for (int k = 0; k < 64; ++k)
    disk.vertices.emplace_back(0.0073 * std::cos(2 * kPi * k / 64), 0.0073 * std::sin(2 * kPi * k / 64), 0.0);
  for (int k = 0; k < 64; ++k) disk.faces.push_back({0, 1 + k, 1 + (k + 1) % 64});
  const double exact = projected_union_area({&disk});
  Rng rng(3);
  double sum = 0, sum2 = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    TriangleMesh shifted = disk;
    const Vec3 d(rng.uniform(0, p), rng.uniform(0, p), 0);
    for (auto& v : shifted.vertices) v += d;
    const double e = projected_grid_area(shifted, p, "test").area - exact;
    sum += e, sum2 += e * e;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_LT(std::abs(mean), 3 * sd / std::sqrt(n));
  EXPECT_GT(sd, 0.0);
}

TEST(PlantAreaProjectedGrid, VerticalTrianglesAndEmptyMeshesAddNothing) {
  TriangleMesh wall;
  wall.vertices = {{0, 0, 0}, {0.01, 0.01, 0}, {0.005, 0.005, 0.02}};
  wall.faces = {{0, 1, 2}};
  EXPECT_EQ(projected_grid_area(wall, 0.001, "test").grid_points, 0u);
  EXPECT_EQ(projected_grid_area(TriangleMesh{}, 0.001, "test").area, 0.0);
  EXPECT_EQ(message_of([&] { (void)projected_grid_area(wall, 0.0, "area.projected_grid"); }),
            "area.projected_grid: grid spacing must be > 0 m, got 0");
  TriangleMesh huge = wall;
  huge.vertices[1] = {10, 10, 0};
  EXPECT_EQ(message_of([&] { (void)projected_grid_area(huge, 1e-4, "area.projected_grid"); }),
            "area.projected_grid: a lattice of 100001 x 100001 points at spacing 0.0001 m is too large (at most 2^31)");
}

// The whole method on a flat disk of radius 5 cm tilted by 40°: the exact
// projected area is pi R² cos 40°. The grid adds nothing measurable to its
// mesh's exact projection (< 0.2 %); the mesh's own losses (the
// down-sampling strip and the boundary smoothing, -5.9 % of the area on
// this disk, mesh_total_test.cpp) project with it.
TEST(PlantAreaProjectedGrid, TiltedDiskProjectsItsMeshWithTheMeshsLosses) {
  EllipseLeafSpec e;
  e.semi_length = 0.05;
  e.semi_width = 0.05;
  e.inclination_deg = 40;
  e.azimuth_deg = 15;
  e.points = 20000;
  const auto leaf = make_ellipse_leaf(e, "disk");
  const auto r = area_projected_grid(leaf.cloud.points);
  const double mesh_exact = projected_union_area({&r.mesh.mesh});
  EXPECT_NEAR(r.projected_leaf_area / mesh_exact, 1.0, 0.002);
  EXPECT_NEAR(mesh_exact / r.mesh.mesh.area(), std::cos(40 * kPi / 180), 1e-3);
  const double truth = kPi * 0.05 * 0.05 * std::cos(40 * kPi / 180);
  EXPECT_NEAR(r.projected_leaf_area / truth - 1, -0.059, 0.01);
}

// A day-71 lettuce (ideal sensor, blades only) against its exact projected
// leaf area: -2.1 % (day 50: -3.4 %, day 28: -7.1 %, the smaller rosette
// having more outline per area). The loss is the down-sampling strip and
// the smoothing along the rosette's outline only: the area the mesh loses
// where inner leaves touch (-11.5 % of the total leaf area) lies beneath
// other leaves and does not show from above.
TEST(PlantAreaProjectedGrid, LettuceLosesOnlyAlongItsOutline) {
  Rng rng(7 + 71);
  const auto plant = build_plant(random_plant_spec({PlantKind::Lettuce, 71, 0}, rng));
  std::vector<char> keep(plant.scene.face_label.size());
  for (std::size_t f = 0; f < keep.size(); ++f) keep[f] = organ::is_leaf(plant.scene.face_label[f]) ? 1 : 0;
  std::vector<std::int32_t> faces;
  const auto cloud = sample_faces(plant.scene, 1e6, 3, faces, &keep);
  const auto r = area_projected_grid(cloud.points);
  EXPECT_NEAR(r.projected_leaf_area / plant.truth.at(Trait::ProjectedLeafArea) - 1, -0.021, 0.01);
}

// The registered method projects along the sample's up (Sample::frame.up):
// an upright disk shows almost nothing along the default up = +z, and its
// whole area along its own normal.
TEST(PlantAreaProjectedGrid, RegisteredMethodProjectsAlongTheSamplesUp) {
  const Method& m = builtin_methods().get("area.projected_grid");
  ASSERT_EQ(m.traits, std::vector<Trait>{Trait::ProjectedLeafArea});
  EXPECT_EQ(m.level, Level::Plant);
  EllipseLeafSpec e;
  e.semi_length = 0.05;
  e.semi_width = 0.05;
  e.inclination_deg = 90;  // the blade stands upright: its normal is horizontal
  e.points = 20000;
  Sample s;
  s.level = Level::Plant;
  s.cloud = make_ellipse_leaf(e, "disk").cloud;
  s.cloud.labels.clear();
  const double upright = m.measure(s, {}).values.at(Trait::ProjectedLeafArea);
  EXPECT_LT(upright, 0.05 * kPi * 0.05 * 0.05);
  // Which horizontal axis the blade faces: its normal, from the mesh.
  const auto r = area_projected_grid(s.cloud.points);
  Vec3 normal = Vec3::Zero();
  for (const auto& f : r.mesh.mesh.faces)
    normal += (r.mesh.mesh.vertices[f[1]] - r.mesh.mesh.vertices[f[0]]).cross(r.mesh.mesh.vertices[f[2]] - r.mesh.mesh.vertices[f[0]]);
  s.frame.up = normal.normalized();
  const auto facing = m.measure(s, {});
  // Against the mesh of the unrotated points: the rotation changes which
  // points merge (+-0.6 %, mesh_total_test.cpp), the grid adds 0.2 %.
  EXPECT_NEAR(facing.values.at(Trait::ProjectedLeafArea) / r.mesh.mesh.area(), 1.0, 0.008);
  EXPECT_NE(facing.notes[1].find("rotated"), std::string::npos);
  EXPECT_DOUBLE_EQ(facing.details.at("lattice_points") * 0.001 * 0.001, facing.values.at(Trait::ProjectedLeafArea));
  s.frame.up = Vec3::Zero();
  EXPECT_EQ(message_of([&] { (void)m.measure(s, {}); }), "the sample's up direction (0, 0, 0) is not a direction");
  EXPECT_EQ(run_one(m, s, {}).error, "area.projected_grid: the sample's up direction (0, 0, 0) is not a direction");
  MethodCall bad;
  bad.settings["proj_area_precision"] = "0";
  s.frame.up = Vec3::UnitZ();
  EXPECT_NE(message_of([&] { (void)m.measure(s, bad); }).find("proj_area_precision"), std::string::npos);
}
