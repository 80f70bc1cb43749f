// area.mesh_total (lettuce-kinect 2.4.2, 2.6.2): exact shapes first (a flat
// disk and ellipses at three PointSpacings, in any pose, bent developably),
// each error explained by two measured mechanisms, the down-sampling strip
// and the boundary smoothing; then a leaf scanned from both sides, noise,
// synthetic plants against their exact total_leaf_area, degenerate input
// and the registered adapter.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "core/random.hpp"
#include "methods/area/mesh_total.hpp"
#include "methods/common/point_index.hpp"
#include "methods/method.hpp"
#include "support/errors.hpp"
#include "synthetic/analytic_leaf.hpp"
#include "synthetic/plant.hpp"
#include "synthetic/sensor_ideal.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

constexpr double kPi = std::numbers::pi;

// Uniform points on the flat ellipse x²/a² + y²/b² <= 1 at height z.
std::vector<Vec3> flat_ellipse(double a, double b, std::size_t n, std::uint64_t seed, double z = 0.0) {
  Rng rng(seed);
  std::vector<Vec3> p;
  while (p.size() < n) {
    const double x = rng.uniform(-a, a), y = rng.uniform(-b, b);
    if (x * x / (a * a) + y * y / (b * b) <= 1) p.emplace_back(x, y, z);
  }
  return p;
}

MeshTotalOptions unsmoothed(double spacing = 0.002) {
  MeshTotalOptions o;
  o.point_spacing = spacing;
  o.tri_edge_length = 4 * spacing;  // the paper's ratio, 0.008 / 0.002
  o.boundary_smooth_radius = 0;
  return o;
}

std::vector<char> blade_faces(const PlantModel& plant) {
  std::vector<char> keep(plant.scene.face_label.size());
  for (std::size_t f = 0; f < keep.size(); ++f) keep[f] = organ::is_leaf(plant.scene.face_label[f]) ? 1 : 0;
  return keep;
}

}  // namespace

// The mesh stands on the down-sampled points, and a merged point is the
// centroid of the points it swallowed: along the margin those centroids lie
// inside the leaf, and the mesh's edge runs between them. The area lost is
// a strip along the perimeter P of width w; measured on disks of radius
// 3 and 5 cm and a 20 x 8 cm ellipse at PointSpacing s = 1, 2, 3 mm (about
// four input points per s²), w = 0.50-0.58 s: the model (A - area) / P =
// 0.54 s holds to +-0.1 s, whatever the shape and the scale. At the paper's
// s = 2 mm that is -4.2 % on a 5 cm disk, -7.7 % on a 3 cm one.
TEST(PlantAreaMeshTotal, FlatShapesLoseAStripOfHalfThePointSpacing) {
  for (const auto& [a, b] : {std::pair{0.05, 0.05}, std::pair{0.1, 0.04}, std::pair{0.03, 0.03}})
    for (const double s : {0.001, 0.002, 0.003}) {
      const double area = kPi * a * b, perimeter = ellipse_perimeter(a, b);
      const auto n = static_cast<std::size_t>(area / (0.25 * s * s));
      const auto r = area_mesh_total(flat_ellipse(a, b, n, 5), unsmoothed(s));
      const double w = (area - r.total_leaf_area) / perimeter;
      EXPECT_NEAR(w / s, 0.54, 0.1) << a << " x " << b << " at s = " << s;
      EXPECT_EQ(r.mesh.stats.components, 1u);
    }
}

// Boundary smoothing (BoundarySmoothR = 0.015 m) averages each margin point
// with its neighbours along the margin within R; on a circle of radius rho
// that pulls the margin in by about R² / (12 rho) (the tent-weighted mean
// of the chord sagittas): 0.375 mm on a 5 cm disk, 0.625 mm on a 3 cm one,
// so -1.5 % and -2.5 % more. Measured within 10 % of the model.
TEST(PlantAreaMeshTotal, BoundarySmoothingPullsAConvexMarginInByRSquaredOver12Rho) {
  for (const double rho : {0.03, 0.05}) {
    const auto pts = flat_ellipse(rho, rho, static_cast<std::size_t>(kPi * rho * rho / 1e-6), 2);
    const double raw = area_mesh_total(pts, unsmoothed()).total_leaf_area;
    const double smooth = area_mesh_total(pts).total_leaf_area;  // defaults: R = 0.015 m
    const double inset = (raw - smooth) / (2 * kPi * rho);
    const double R = MeshTotalOptions{}.boundary_smooth_radius;
    EXPECT_NEAR(inset, R * R / (12 * rho), 0.1 * R * R / (12 * rho)) << rho;
  }
}

// A flat leaf in the x-y plane (CGAL's 2-D Delaunay path) and the same leaf
// tilted and turned (3-D Delaunay of nearly coplanar points, slivers and
// all). The down-sampling depends on the pose (its Morton order follows the
// axes), so different points merge and the area moves by up to +-0.5 %
// (measured, four poses): no systematic effect, a jitter. Bent developably
// onto an arc (area preserved), the area stays within 1 % of the flat
// leaf's: the curvature (radius 10-15 cm over an 8 mm edge) costs nothing
// beyond that jitter.
TEST(PlantAreaMeshTotal, PoseAndDevelopableBendingLeaveTheAreaUnchanged) {
  auto leaf = [](double bend, double tilt, double azimuth) {
    EllipseLeafSpec e;
    e.semi_length = 0.1;
    e.semi_width = 0.04;
    e.bend_radius = bend;
    e.inclination_deg = tilt;
    e.azimuth_deg = azimuth;
    e.centre = {0.1, -0.2, 0.3};
    e.points = 30000;
    return make_ellipse_leaf(e, "leaf").cloud.points;
  };
  const double truth = kPi * 0.1 * 0.04;
  const double flat = area_mesh_total(leaf(INFINITY, 0, 0)).total_leaf_area;
  for (const auto& [tilt, azimuth] : {std::pair{10.0, 0.0}, std::pair{35.0, 70.0}, std::pair{60.0, 30.0}})
    EXPECT_NEAR(area_mesh_total(leaf(INFINITY, tilt, azimuth)).total_leaf_area / flat, 1.0, 0.006) << tilt;
  for (const double bend : {0.1, 0.15}) {
    const double bent = area_mesh_total(leaf(bend, 30, 20)).total_leaf_area;
    EXPECT_NEAR(bent / flat, 1.0, 0.01) << bend;
  }
  // The default pipeline on the 20 x 8 cm ellipse: strip and smoothing.
  EXPECT_NEAR(flat / truth - 1, -0.048, 0.01);
}

// A leaf scanned from both sides gives two layers of points (multi-view
// scans; lettuce-kinect removes them first with MIE, 2.4.1). Layers closer
// than PointSpacing (2 mm) are merged into one sheet by the down-sampling:
// one-sided area, as the trait wants. From 3 mm apart on, both layers are
// meshed: the area approaches twice the one-sided area (1.86 A at 3 mm,
// 1.98 A at 6 mm); at 2 mm it is in between. The method cannot tell one
// thick leaf from two layers; one-sided area holds only for one layer of
// points per leaf, or layers within PointSpacing of each other.
TEST(PlantAreaMeshTotal, LeafScannedFromBothSidesCountsOnceOnlyWithinPointSpacing) {
  const double a = 0.06, b = 0.03, area = kPi * a * b;
  auto two_layers = [&](double gap) {
    auto p = flat_ellipse(a, b, 20000, 1, 0.0);
    const auto q = flat_ellipse(a, b, 20000, 2, gap);
    p.insert(p.end(), q.begin(), q.end());
    for (auto& v : p) v = Vec3(v.x(), v.y() * std::cos(0.2) - v.z() * std::sin(0.2), v.y() * std::sin(0.2) + v.z() * std::cos(0.2));
    return area_mesh_total(p).total_leaf_area / area;
  };
  const double one = two_layers(0.0);  // both layers in one plane: one denser layer
  EXPECT_NEAR(two_layers(0.0005) / one, 1.0, 0.03);
  EXPECT_NEAR(two_layers(0.001) / one, 1.0, 0.03);
  EXPECT_GT(two_layers(0.003), 1.75);
  EXPECT_NEAR(two_layers(0.006), 1.95, 0.05);
}

// Noise along the normal: up to 0.75 mm (sd) the mesh is the noise-free
// one's within 2 % (the down-sampling averages ~ 8 points per merged one);
// at 1 mm the cloud is a slab as thick as PointSpacing, the triangles turn
// every way, the filters shred them, and a fifth of the area is lost. The
// paper denoises first (MIE, MLS with radius 0.01 m, 2.4.1); this method
// does not, so feed it clouds with noise below ~ PointSpacing / 3.
TEST(PlantAreaMeshTotal, NoiseBelowAThirdOfPointSpacingIsHarmlessAndAMillimetreIsNot) {
  auto leaf = [](double noise) {
    EllipseLeafSpec e;
    e.semi_length = 0.1;
    e.semi_width = 0.04;
    e.bend_radius = 0.15;
    e.inclination_deg = 30;
    e.points = 50000;
    e.noise_sd = noise;
    return area_mesh_total(make_ellipse_leaf(e, "leaf").cloud.points).total_leaf_area;
  };
  const double clean = leaf(0.0);
  for (const double noise : {0.00025, 0.0005, 0.00075}) EXPECT_NEAR(leaf(noise) / clean, 1.0, 0.02) << noise;
  EXPECT_LT(leaf(0.001) / clean, 0.9);
}

// Synthetic plants (ideal sensor, 1 point per mm² on the blades only)
// against their exact total_leaf_area. Where the leaves stand apart
// (maize V3, dieffenbachia) the loss is the down-sampling strip along the
// leaf margins, a little wider than on the flat shapes (curved, serrated
// margins): w = 0.6-0.8 s, i.e. -13 % on narrow maize blades (perimeter /
// area = 100 /m), -4 % on broad dieffenbachia leaves.
TEST(PlantAreaMeshTotal, PlantsWithSeparateLeavesLoseTheMarginStrip) {
  for (const auto kind : {PlantKind::Maize, PlantKind::Dieffenbachia}) {
    Rng rng(3);
    const auto plant = build_plant(random_plant_spec({kind, 50, 0}, rng));
    const auto keep = blade_faces(plant);
    std::vector<std::int32_t> faces;
    const auto cloud = sample_faces(plant.scene, 1e6, 3, faces, &keep);
    double perimeter = 0.0;
    for (const auto& l : plant.leaves) perimeter += l.truth.at(Trait::LeafPerimeter);
    const double truth = plant.truth.at(Trait::TotalLeafArea);
    const double area = area_mesh_total(cloud.points, unsmoothed()).total_leaf_area;
    const double w = (truth - area) / perimeter;
    EXPECT_GT(w, 0.6 * 0.002) << static_cast<int>(kind);
    EXPECT_LT(w, 0.8 * 0.002) << static_cast<int>(kind);
  }
}

// A lettuce at day 71 (17 leaves, a head of stacked inner leaves): -11.5 %
// against total_leaf_area, of which the margin strip is ~ 4 %. The rest is
// lost where leaves lie within a few mm of each other: their points fall
// inside each other's triangles' enclosing balls (which rejects those
// triangles), or are merged into one sheet by the down-sampling (one area
// for two leaves). Per leaf, the loss follows the share of its points with
// another leaf within 2 mm (r > 0.8): leaves that stand free (< 5 %) lose
// < 10 %, the innermost ones 20-30 %.
TEST(PlantAreaMeshTotal, LettuceLosesAreaWhereLeavesTouch) {
  Rng rng(7 + 71);
  const auto plant = build_plant(random_plant_spec({PlantKind::Lettuce, 71, 0}, rng));
  const auto keep = blade_faces(plant);
  std::vector<std::int32_t> faces;
  const auto cloud = sample_faces(plant.scene, 1e6, 3, faces, &keep);
  const auto r = area_mesh_total(cloud.points);
  const double truth = plant.truth.at(Trait::TotalLeafArea);
  EXPECT_NEAR(r.total_leaf_area / truth - 1, -0.115, 0.02);

  // Each mesh triangle to the leaf of the cloud point nearest its first
  // vertex; each leaf's share of points with another leaf within 2 mm.
  const PointIndex index(cloud.points, 16);
  auto nearest_label = [&](const Vec3& p) {
    int label = 0;
    double best = INFINITY;
    index.for_each_within(p, 0.003 * 0.003, [&](std::uint32_t j, double d) {
      if (d < best) best = d, label = cloud.labels[j];
      return true;
    });
    return label;
  };
  std::map<int, double> mesh_area;
  const auto& m = r.mesh.mesh;
  for (const auto& f : m.faces)
    mesh_area[nearest_label(m.vertices[f[0]])] +=
        0.5 * (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]).norm();
  std::map<int, std::pair<double, double>> close;  // label -> (points, points near another leaf)
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    bool near_other = false;
    index.for_each_within(cloud.points[i], 0.002 * 0.002, [&](std::uint32_t j, double) {
      near_other = cloud.labels[j] != cloud.labels[i];
      return !near_other;
    });
    auto& c = close[cloud.labels[i]];
    c.first += 1, c.second += near_other ? 1 : 0;
  }
  std::vector<double> share, loss;
  for (std::size_t i = 0; i < plant.leaves.size(); ++i) {
    const int label = organ::leaf(static_cast<int>(i) + 1);
    share.push_back(close[label].second / close[label].first);
    loss.push_back(1 - mesh_area[label] / plant.leaves[i].truth.at(Trait::LeafArea));
    if (share.back() < 0.05) {
      EXPECT_LT(loss.back(), 0.10) << "leaf " << i;
    }
  }
  const double n = static_cast<double>(share.size());
  double ms = 0, ml = 0;
  for (std::size_t i = 0; i < share.size(); ++i) ms += share[i] / n, ml += loss[i] / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < share.size(); ++i) {
    sxy += (share[i] - ms) * (loss[i] - ml);
    sxx += (share[i] - ms) * (share[i] - ms);
    syy += (loss[i] - ml) * (loss[i] - ml);
  }
  EXPECT_GT(sxy / std::sqrt(sxx * syy), 0.8);
}

TEST(PlantAreaMeshTotal, DegenerateInputNamesTheMethod) {
  EXPECT_EQ(message_of([] { (void)area_mesh_total(std::vector<Vec3>{Vec3::Zero(), Vec3::UnitX()}); }),
            "area.mesh_total: need at least 3 points, got 2");
  std::vector<Vec3> line;
  for (int i = 0; i < 100; ++i) line.emplace_back(0.001 * i, 0.0, 0.0);
  const auto collinear = message_of([&] { (void)area_mesh_total(line); });
  EXPECT_EQ(collinear.substr(0, 86),
            "area.mesh_total: no triangle with edges shorter than tri_edge_length 0.008 m and an em");
  EXPECT_NE(collinear.find("(points too sparse, or collinear)"), std::string::npos);
  std::vector<Vec3> sparse;  // a 1 cm grid: every edge is longer than 8 mm
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) sparse.emplace_back(0.01 * i, 0.01 * j, 0.0);
  EXPECT_NE(message_of([&] { (void)area_mesh_total(sparse); }).find("area.mesh_total: no triangle"),
            std::string::npos);
  auto nan = flat_ellipse(0.02, 0.01, 100, 1);
  nan[5].y() = std::nan("");
  EXPECT_EQ(message_of([&] { (void)area_mesh_total(nan); }).substr(0, 40), "area.mesh_total: a point is not finite (");
  MeshTotalOptions o;
  o.point_spacing = -0.002;
  EXPECT_EQ(message_of([&] { (void)area_mesh_total(nan, o); }),
            "option point_spacing = -0.002 is outside its valid range [1e-05, 0.05]");
}

// The registered method measures the plant points of a labelled scan
// (leaves, stem, petioles; pot, soil and turntable dropped), blades_only
// the leaves alone; an unlabelled cloud is measured whole.
TEST(PlantAreaMeshTotal, RegisteredMethodSelectsThePlantPoints) {
  const Method& m = builtin_methods().get("area.mesh_total");
  EXPECT_EQ(m.level, Level::Plant);
  ASSERT_EQ(m.traits, std::vector<Trait>{Trait::TotalLeafArea});
  Rng rng(11);
  auto spec = random_plant_spec({PlantKind::Lettuce, 35, 0}, rng);
  spec.backdrop = false;  // the lab wall: labelled background, dropped anyway, but 1e6 points
  const auto plant = build_plant(spec);
  Sample s;
  s.level = Level::Plant;
  s.cloud = sample_ideal(plant.scene, {.density = 4e5, .colours = false, .seed = 2});
  const auto all = m.measure(s, {});
  MethodCall blades;
  blades.settings["blades_only"] = "true";
  const auto only = m.measure(s, blades);
  std::vector<Vec3> leaf_points;
  for (std::size_t i = 0; i < s.cloud.size(); ++i)
    if (organ::is_leaf(s.cloud.labels[i])) leaf_points.push_back(s.cloud.points[i]);
  EXPECT_DOUBLE_EQ(only.values.at(Trait::TotalLeafArea), area_mesh_total(leaf_points).total_leaf_area);
  EXPECT_GT(all.values.at(Trait::TotalLeafArea), only.values.at(Trait::TotalLeafArea));  // + stem
  EXPECT_NE(all.notes.front().find("stem (1)"), std::string::npos);
  EXPECT_EQ(only.details.at("plant_points"), static_cast<double>(leaf_points.size()));
  EXPECT_EQ(only.details.at("cloud_points"), static_cast<double>(s.cloud.size()));
  EXPECT_GT(all.details.at("plant_points"), only.details.at("plant_points"));
  EXPECT_EQ(only.details.at("mesh_input_points"), static_cast<double>(leaf_points.size()));
  Sample unlabelled;
  unlabelled.cloud.points = leaf_points;
  EXPECT_DOUBLE_EQ(m.measure(unlabelled, {}).values.at(Trait::TotalLeafArea),
                   only.values.at(Trait::TotalLeafArea));
}
