// stem.ransac_ellipse (corn-kinect eq. 1-2): eq. 1-2 on exact conics (origin
// inside and outside the ellipse), six-point fits on exact points with
// outliers, an elliptic cylinder with a leaf crossing its section (exact and
// noisy), seeds, errors, and synthetic corn-kinect stalks against the truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/random.hpp"
#include "harness/run.hpp"
#include "methods/method.hpp"
#include "methods/stage.hpp"
#include "methods/stem/ransac_ellipse.hpp"
#include "support/corn_plants.hpp"
#include "support/errors.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

// The conic A..E (F = 1) of the ellipse with centre c, semi-axes a, b, angle t.
void conic_of(Eigen::Vector2d c, double a, double b, double t, double q[5]) {
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(t).toRotationMatrix();
  const Eigen::Matrix2d m = r * Eigen::Vector2d(1 / (a * a), 1 / (b * b)).asDiagonal() * r.transpose();
  const double f = c.dot(m * c) - 1.0;
  const Eigen::Vector2d lin = -2.0 * m * c;
  q[0] = m(0, 0) / f, q[1] = 2 * m(0, 1) / f, q[2] = m(1, 1) / f, q[3] = lin.x() / f, q[4] = lin.y() / f;
}

}  // namespace

TEST(StemRansacEllipse, Equations1And2OnExactConics) {
  for (const auto& c : {Eigen::Vector2d(0.001, -0.002), Eigen::Vector2d(0.3, 0.2)}) {  // origin inside, outside
    for (double t : {0.0, 0.4, 1.3, -0.7}) {
      double q[5];
      conic_of(c, 0.02, 0.012, t, q);
      Ellipse2 e;
      ASSERT_TRUE(conic_ellipse(q, e));
      EXPECT_NEAR(e.centre.x(), c.x(), 1e-12);
      EXPECT_NEAR(e.centre.y(), c.y(), 1e-12);
      EXPECT_NEAR(e.major, 0.04, 1e-10);
      EXPECT_NEAR(e.minor, 0.024, 1e-10);
      EXPECT_NEAR(std::remainder(e.angle - t, std::numbers::pi), 0.0, 1e-8);
    }
  }
  const double hyperbola[5] = {1, 0, -1, 0, 0};
  Ellipse2 e;
  EXPECT_FALSE(conic_ellipse(hyperbola, e));
}

TEST(StemRansacEllipse, ExactPointsWithOutliersGiveTheExactEllipse) {
  Rng rng(3);
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k < 300; ++k) {
    const double t = rng.uniform(0, 2 * std::numbers::pi);
    const Eigen::Vector2d p(0.015 * std::cos(t), 0.011 * std::sin(t));
    pts.push_back(Eigen::Vector2d(0.4, 0.1) + Eigen::Rotation2Dd(0.3) * p);
  }
  for (int k = 0; k < 100; ++k) pts.emplace_back(0.4 + rng.uniform(-0.04, 0.04), 0.1 + rng.uniform(-0.04, 0.04));
  RansacEllipseOptions o;
  o.inlier_distance = 1e-6;  // exact points: a tight band, so no near fit catches more outliers
  const RansacEllipseResult r = ransac_ellipse_2d(pts, o, 5);
  EXPECT_GE(r.inliers, 300u);
  EXPECT_NEAR(r.ellipse.major, 0.030, 1e-9);
  EXPECT_NEAR(r.ellipse.minor, 0.022, 1e-9);
  EXPECT_NEAR(r.ellipse.centre.x(), 0.4, 1e-9);
  EXPECT_EQ(r.fits, 400u / 6);
  // Seeded: the same seed, the same fit.
  const RansacEllipseResult again = ransac_ellipse_2d(pts, o, 5);
  EXPECT_EQ(again.inliers, r.inliers);
  EXPECT_EQ(again.ellipse.major, r.ellipse.major);
}

TEST(StemRansacEllipse, CylinderWithALeafThroughTheSection) {
  // A 30 x 24 mm stalk with a leaf blade crossing the section at 2 cm.
  for (double sd : {0.0, 0.0003, 0.001}) {
    auto pts = tb::test::elliptic_cylinder(0.015, 0.012, 0.8, {0.05, 0.02}, 0.2, 0.3, 0.001, 180, sd, 11);
    Rng rng(2);
    for (int k = 0; k < 400; ++k) {
      const double s = rng.uniform(0.0, 0.1), w = rng.uniform(-0.01, 0.01);
      pts.emplace_back(0.05 + 0.016 + s, 0.02 + w, 0.2 + 0.015 + 0.3 * s + sd * rng.normal());
    }
    for (bool refine : {false, true}) {
      RansacEllipseOptions o;
      o.refine = refine;
      const RansacEllipseResult r = stem_ransac_ellipse(pts, o, 9);
      std::printf("[ransac_ellipse] noise %.1f mm, refine %d: %.3f x %.3f mm (true 30 x 24), %zu of %zu inliers, %zu "
                  "fits\n",
                  1e3 * sd, refine, 1e3 * r.ellipse.major, 1e3 * r.ellipse.minor, r.inliers, r.section_points, r.fits);
      const double tol = sd == 0.0 ? 1e-9 : (refine ? 3 * sd + 2e-4 : 6 * sd + 5e-4);
      EXPECT_NEAR(r.ellipse.major, 0.030, tol) << sd << refine;
      EXPECT_NEAR(r.ellipse.minor, 0.024, tol) << sd << refine;
      EXPECT_NEAR(r.section_z, 0.22, 5 * sd + 1e-12);  // 2 cm above the lowest (noisy) point
    }
  }
}

TEST(StemRansacEllipse, Errors) {
  const std::vector<Vec3> few{{0, 0, 0}, {0.01, 0, 0}, {0, 0.01, 0}};
  EXPECT_EQ(message_of([&] { (void)stem_ransac_ellipse(few, {}, 1); }),
            "stem.ransac_ellipse: 0 points within 0.005 m of z = 0.0200 m (0.02 m above the lowest point), an ellipse "
            "fit needs 6");
  RansacEllipseOptions o;
  o.inlier_distance = 0;
  EXPECT_EQ(message_of([&] { (void)stem_ransac_ellipse(few, o, 1); }),
            "option inlier_distance = 0 is outside its valid range (0, 1]");
  std::vector<Eigen::Vector2d> line;
  for (int k = 0; k < 12; ++k) line.emplace_back(0.001 * k, 0.0);
  EXPECT_NE(message_of([&] { (void)ransac_ellipse_2d(line, {}, 1); }).find("is an ellipse"), std::string::npos);
}

// corn-kinect's plants (stalk axes 25-41 x 21-31 mm), ideal sensor: the
// stem part from the true labels; the truth is the section 2 cm above the
// stem base, where the method looks.
TEST(StemRansacEllipse, SyntheticCornKinectStalks) {
  for (int index = 0; index < 3; ++index) {
    const auto& p = tb::test::corn_plant("corn-kinect", index, SensorKind::Ideal, 2e5);
    Sample s;
    s.level = Level::Plant;
    s.cloud = p.plant;
    std::vector<std::size_t> stem;
    for (std::size_t i = 0; i < p.plant.size(); ++i)
      if (p.plant.labels[i] == organ::stem) stem.push_back(i);
    s.parts[kPartStem] = p.plant.subset(stem);
    MethodCall call;
    call.seed = 4;
    const auto m = builtin_methods().get("stem.ransac_ellipse").measure(s, call);
    const double tm = p.sample.model.truth.at(Trait::StemMajorAxis), tn = p.sample.model.truth.at(Trait::StemMinorAxis);
    const double em = m.values.at(Trait::StemMajorAxis), en = m.values.at(Trait::StemMinorAxis);
    std::printf("[ransac_ellipse] %s: major %.2f mm (true %.2f, %+.2f %%), minor %.2f mm (true %.2f, %+.2f %%); %s\n",
                p.sample.id.c_str(), 1e3 * em, 1e3 * tm, 100 * (em - tm) / tm, 1e3 * en, 1e3 * tn, 100 * (en - tn) / tn,
                m.notes.back().c_str());
    EXPECT_NEAR(em, tm, 0.02 * tm) << p.sample.id;
    EXPECT_NEAR(en, tn, 0.02 * tn) << p.sample.id;
  }
}

// The catalogue entry: the section and the fit in the details, the
// method's own refusals named by the harness.
TEST(StemRansacEllipse, CatalogueEntryDetailsAndMessages) {
  Sample s;
  s.level = Level::Plant;
  s.cloud.points = tb::test::elliptic_cylinder(0.015, 0.012, 0.8, {0.05, 0.02}, 0.2, 0.3, 0.001, 180);
  const auto& method = builtin_methods().get("stem.ransac_ellipse");
  MethodCall call;
  call.seed = 9;
  const Measurement m = method.measure(s, call);
  const RansacEllipseResult r = stem_ransac_ellipse(s.cloud.points, {}, 9);
  EXPECT_EQ(m.values.at(Trait::StemMajorAxis), r.ellipse.major);
  EXPECT_EQ(m.details.at("section_z_m"), r.section_z);
  EXPECT_EQ(m.details.at("section_points"), static_cast<double>(r.section_points));
  EXPECT_EQ(m.details.at("inliers"), static_cast<double>(r.inliers));
  EXPECT_EQ(m.details.at("fits"), static_cast<double>(r.fits));
  EXPECT_EQ(m.notes, std::vector<std::string>{"section of the whole cloud"});
  s.frame.up = Vec3::UnitX();
  EXPECT_EQ(run_one(method, s, call).error,
            "stem.ransac_ellipse: needs the stalk along z (z up); the sample's up is (1, 0, 0)");
  s.frame.up = Vec3::UnitZ();
  s.parts[kPartStem].points = {{0, 0, 0}, {0.01, 0, 0}, {0, 0.01, 0}};
  EXPECT_EQ(run_one(method, s, call).error,
            "stem.ransac_ellipse: 0 points within 0.005 m of z = 0.0200 m (0.02 m above the lowest point), an "
            "ellipse fit needs 6");
}
