// lw.cross_section and lw.cutting_plane (eggplant-lw 2.2): exact cases on
// analytic ellipses first (flat: the full axes; bent: the arc length where
// lw.chord gives the chord), the paper's equations, the fallback of cutting
// planes that lie in the leaf and its sensitivity, the arched strap that
// defeats the PCA frame, key point modes on a cordate eggplant leaf,
// degenerate leaves, options and registration of the four plane-family
// methods.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>

#include "core/error.hpp"
#include "core/random.hpp"
#include "methods/common/pca.hpp"
#include "methods/lw/boundary_polygon.hpp"
#include "methods/lw/chord.hpp"
#include "methods/lw/cross_section.hpp"
#include "methods/lw/cutting_plane.hpp"
#include "methods/lw_leaves.hpp"
#include "support/errors.hpp"
#include "synthetic/analytic_leaf.hpp"
#include "synthetic/leaf_crops.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

Sample ellipse(double a, double b, double R, double inclination, double azimuth, std::size_t points = 4000,
               double noise = 0.0, std::uint64_t seed = 1) {
  EllipseLeafSpec e;
  e.semi_length = a;
  e.semi_width = b;
  e.bend_radius = R;
  e.inclination_deg = inclination;
  e.azimuth_deg = azimuth;
  e.centre = {0.3, -1.2, 0.8};
  e.points = points;
  e.noise_sd = noise;
  e.seed = seed;
  return make_ellipse_leaf(e, "ellipse");
}

Sample eggplant_leaf(std::uint64_t seed) {
  Rng rng(seed);
  LeafSpec spec = random_leaf_spec(Crop::Eggplant, rng);
  spec.petiole.reset();  // eggplant-lw 2.1: "the petiole was removed manually"
  const LeafModel m = build_leaf(spec);
  return test::sample_leaf_model(m, static_cast<std::size_t>(m.truth.at(Trait::LeafArea) * 1e6), 0.0, seed);
}

}  // namespace

// On a flat leaf the cut points, moved onto a plane perpendicular to the
// leaf through the chord, lie on the chord itself (the two planes meet in
// it): the polyline is the chord to rounding, 2a and 2b with the sample's
// key points at the tips and the width ends.
TEST(LwCrossSection, FlatEllipseGivesFullAxesInAnyPose) {
  const double a = 0.07, b = 0.03;
  for (double inc : {0.0, 25.0, 60.0, 89.0})
    for (double az : {0.0, 40.0, 200.0}) {
      const auto r = lw_cross_section(ellipse(a, b, INFINITY, inc, az));
      EXPECT_NEAR(r.leaf_length, 2 * a, 1e-9) << inc << " " << az;
      EXPECT_NEAR(r.leaf_width, 2 * b, 1e-9) << inc << " " << az;
      EXPECT_TRUE(r.key_points.length_from_sample && r.key_points.width_from_sample);
      EXPECT_GT(r.length_cut.slab_points, 50u);
      EXPECT_NEAR(r.length_normal.norm(), 1.0, 1e-12);
    }
}

// Bent developably onto an arc of radius R along the midrib, the leaf keeps
// its length 2a (the leaf_length truth): the length plane holds the midrib,
// the cut points slide onto the arc exactly (the surface is a cylinder along
// the cut's normal), and the polyline is inscribed in the arc, short by
// sum g^3 / (24 R^2) over its gaps g (a few mm at 4000 points: < 3e-5 m).
// lw.chord gives 2 R sin(a / R) for the same leaf. Both are correct
// answers, to different questions: how long the midrib is, and how far
// apart base and tip are. The width cut is the straight ruling at the
// centre: 2b.
TEST(LwCrossSection, BentEllipseGivesTheArcWhereTheChordGivesTheChord) {
  const double a = 0.08, b = 0.025, R = 0.1;
  for (double inc : {0.0, 30.0, 75.0}) {
    const Sample s = ellipse(a, b, R, inc, 10);
    const auto r = lw_cross_section(s);
    EXPECT_NEAR(r.leaf_length, 2 * a, 1e-4) << inc;
    EXPECT_NEAR(r.leaf_width, 2 * b, 2e-5) << inc;
    const auto chord = lw_chord(s);
    EXPECT_NEAR(chord.leaf_length, 2 * R * std::sin(a / R), 1e-12);
    EXPECT_GT(r.leaf_length - chord.leaf_length, 0.016);  // 2a - 2R sin(a/R) = 0.0165 m
  }
}

TEST(LwCuttingPlane, FlatEllipseFallsBackToTheCrossSectionPlane) {
  // The leaf point nearest each chord's midpoint lies in the leaf plane, so
  // the three points fix the leaf's own plane, not a cut: both cuts use the
  // cross-section plane, and give 2a and 2b as lw.cross_section does.
  const auto& m = builtin_methods().get("lw.cutting_plane");
  for (double inc : {0.0, 45.0, 80.0}) {
    const Sample s = ellipse(0.06, 0.03, INFINITY, inc, 120);
    const auto r = lw_cutting_plane(s);
    EXPECT_TRUE(r.length.fell_back && r.width.fell_back) << inc;
    EXPECT_GT(r.length.offset_angle_deg, 60.0);  // beside the chord, in the leaf's tangent plane
    EXPECT_NEAR(r.leaf_length, 0.12, 1e-9);
    EXPECT_NEAR(r.leaf_width, 0.06, 1e-9);
    const auto out = m.measure(s, {});
    ASSERT_EQ(out.notes.size(), 2u);
    EXPECT_EQ(out.notes[1],
              "plane perpendicular to the leaf used for the length and width (the three points fix no plane "
              "across the leaf)");
  }
}

// Eq. 3-6: p_target is the leaf point nearest the chord's midpoint (checked
// against a scan), the plane holds p_start, p_end and p_target. On a bent
// leaf the midpoint of the length chord lies R (1 - cos(a/R)) off the
// surface, the plane stands across the leaf (angle to uov near 90 deg) and
// the cut is the midrib: 2a as lw.cross_section. The width chord is the
// straight ruling at the centre, on the surface: collinear within a point
// spacing, so the width falls back.
TEST(LwCuttingPlane, BentEllipseFollowsEquationsThreeToSix) {
  const double a = 0.08, b = 0.025, R = 0.1;
  const Sample s = ellipse(a, b, R, 30, 10);
  const auto r = lw_cutting_plane(s);
  const auto& pts = s.cloud.points;
  const Vec3 center = 0.5 * (r.key_points.length_start + r.key_points.length_end);
  double best = INFINITY;
  for (const auto& p : pts) best = std::min(best, (p - center).norm());
  EXPECT_DOUBLE_EQ((r.length.target - center).norm(), best);
  EXPECT_NEAR(best, R * (1 - std::cos(a / R)), 1e-3);  // sagitta 30 mm, within a point spacing
  EXPECT_FALSE(r.length.fell_back);
  EXPECT_LT(r.length.offset_angle_deg, 5.0);  // across the chord, along the leaf's normal
  EXPECT_GT(r.length.plane_angle_deg, 85.0);
  const Vec3 d = r.key_points.length_end - r.key_points.length_start;
  EXPECT_NEAR(r.length.normal.dot(d.normalized()), 0.0, 1e-12);
  EXPECT_NEAR(r.length.normal.dot((r.length.target - r.key_points.length_start).normalized()), 0.0, 1e-12);
  EXPECT_NEAR(r.leaf_length, 2 * a, 1e-4);
  EXPECT_TRUE(r.width.fell_back);
  EXPECT_NEAR(r.leaf_width, 2 * b, 2e-5);
}

// The fallback rules of lw.cutting_plane (cutting_plane.hpp), over 30
// random leaves each of eggplant, Maranta and Dieffenbachia, noise-free and
// with 0.5 mm noise (binned at 5 mm so that the zigzag does not hide the
// plane's effect). Where a three-point plane tips into the leaf, either
// rule replaces it: the offset angle before cutting, the grazing test
// (slab twice the perpendicular plane's) after. With both, every cut is
// within 1 % noise-free and 1.5 % noisy whatever max_offset_angle_deg in
// 15-90 deg; lower thresholds only replace more planes (for no gain, and
// the paper's plane is the method), 90 leaves the grazing test alone. 30
// deg is where the offset rule still catches the flat leaves and rulings
// it exists for (LwCuttingPlane.FlatEllipseFallsBackToTheCrossSectionPlane,
// BentEllipseFollowsEquationsThreeToSix).
TEST(LwCuttingPlane, OffsetAngleSensitivity) {
  struct Tally {
    double worst = 0;
    int fell_back = 0;
  };
  std::map<std::pair<double, double>, Tally> tally;  // (noise, threshold)
  for (Crop crop : {Crop::Eggplant, Crop::Maranta, Crop::Dieffenbachia}) {
    Rng rng(derive_seed(4, crop_name(crop)));
    for (int i = 0; i < 30; ++i) {
      LeafSpec spec = random_leaf_spec(crop, rng);
      spec.petiole.reset();
      const LeafModel m = build_leaf(spec);
      const auto n = static_cast<std::size_t>(m.truth.at(Trait::LeafArea) * 1e6);
      const double L = m.truth.at(Trait::LeafLength), W = m.truth.at(Trait::LeafWidth);
      for (double noise : {0.0, 0.0005}) {
        const Sample s = test::sample_leaf_model(m, n, noise, 7 + i);
        for (double threshold : {15.0, 30.0, 90.0}) {
          CuttingPlaneOptions o;
          o.max_offset_angle_deg = threshold;
          o.bin_width = noise > 0 ? 0.005 : 0.0;
          const auto r = lw_cutting_plane(s, o);
          auto& t = tally[{noise, threshold}];
          t.worst = std::max({t.worst, std::abs(r.leaf_length / L - 1), std::abs(r.leaf_width / W - 1)});
          t.fell_back += r.length.fell_back + r.width.fell_back;
        }
      }
    }
  }
  for (const auto& [key, t] : tally)
    std::printf("[cutting plane] noise %.1f mm, max_offset_angle_deg %2.0f: worst |error| %.2f %%, %d of 180 cuts "
                "fell back\n",
                key.first * 1e3, key.second, 100 * t.worst, t.fell_back);
  const auto at = [&](double noise, double threshold) { return tally[std::make_pair(noise, threshold)]; };
  for (double threshold : {15.0, 30.0, 90.0}) {
    EXPECT_LT(at(0.0, threshold).worst, 0.01) << threshold;
    EXPECT_LT(at(0.0005, threshold).worst, 0.015) << threshold;
  }
  for (double noise : {0.0, 0.0005}) {
    EXPECT_GT(at(noise, 15.0).fell_back, at(noise, 30.0).fell_back);
    EXPECT_GT(at(noise, 30.0).fell_back, at(noise, 90.0).fell_back);
  }
}

// A strap bent into an arch whose sagitta exceeds its width (b = 12 mm,
// a = 15 cm, R = 0.2 m: sagitta 54 mm). PCA's second axis is then the
// sagitta, its third (w) the width direction: eggplant-lw's frame ("u is
// the axis of leaf length, v ... width, w ... thickness") no longer holds.
// lw.cross_section's length plane, holding the chord and that w, misses the
// arch between its ends: no cut points, an error. lw.cutting_plane needs no
// frame (2.2: "the process of coordinate system transformation can be
// omitted"): the chord's midpoint lies under the arch's apex, the plane
// through the apex is the midrib's, and the cut gives 2a (the polyline is
// inscribed: short by (g/R)^2 / 24 over its gaps); the width falls back to
// the plane holding the leaf's normal at the centre, the true section: 2b.
TEST(LwCuttingPlane, ArchedStrapKeepsTheMidribWhereThePcaFrameFails) {
  EllipseLeafSpec e;
  e.semi_length = 0.15;
  e.semi_width = 0.012;
  e.bend_radius = 0.2;
  e.inclination_deg = 20;
  e.points = 20000;
  const Sample s = make_ellipse_leaf(e, "arch");
  const auto frame = pca_frame(s.cloud.points, "test");
  const Vec3 width_direction = (*s.key_points.width_right - *s.key_points.width_left).normalized();
  EXPECT_GT(std::abs(frame.axis(2).dot(width_direction)), 0.99);
  EXPECT_EQ(message_of([&] { (void)lw_cross_section(s); }).rfind("lw.cross_section: length: no leaf point within", 0),
            0u);
  const auto r = lw_cutting_plane(s);
  EXPECT_FALSE(r.length.fell_back);
  EXPECT_LT(r.length.offset_angle_deg, 2.0);
  EXPECT_NEAR(r.leaf_length, 0.3, 3e-4);
  EXPECT_TRUE(r.width.fell_back);
  EXPECT_NEAR(r.leaf_width, 0.024, 1e-4);
  EXPECT_NEAR(lw_chord(s).leaf_length, 2 * 0.2 * std::sin(0.15 / 0.2), 1e-12);  // 0.273 m: the chord
}

// eggplant-lw 2.1: "the point where the bounding box intersects with the u
// axis is not the petiole" on a cordate eggplant leaf, so p_lstart was
// picked by hand. The automatic rule takes the least-u point, the tip of a
// basal lobe beyond the junction in the notch, and every length method
// measures from there: longer than from the junction.
TEST(LwPlane, AutomaticLengthStartOnACordateLeafIsALobe) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    const Sample s = eggplant_leaf(seed);
    const Vec3 base = *s.key_points.base, tip = *s.key_points.tip;
    const double L = s.truth.at(Trait::LeafLength);
    CrossSectionOptions cs_auto;
    cs_auto.use_sample_key_points = false;
    CuttingPlaneOptions cp_auto;
    cp_auto.use_sample_key_points = false;
    ChordOptions ch_auto;
    ch_auto.use_sample_key_points = false;
    const auto cs = lw_cross_section(s), csa = lw_cross_section(s, cs_auto);
    const auto cp = lw_cutting_plane(s), cpa = lw_cutting_plane(s, cp_auto);
    const auto ch = lw_chord(s), cha = lw_chord(s, ch_auto);
    // Of the two automatic length ends, the one away from the tip (the PCA
    // axis has no sign) is a lobe: farther from the tip than the junction,
    // and not at it.
    const auto& k = cha.key_points;
    const Vec3 start = (k.length_start - tip).norm() > (k.length_end - tip).norm() ? k.length_start : k.length_end;
    // How far the lobe reaches past the junction along the midrib's chord:
    // the automatic chord is at least the sample chord plus that, less how
    // far the automatic tip end (the point of greatest u) falls short of the
    // tip (well under a millimetre); the surface lengths grow alike.
    const Vec3 along = (tip - base).normalized();
    const double past = (base - start).dot(along);
    std::printf("[eggplant %llu] L %.4f, lobe %.1f mm from the junction, %.1f mm past it; length sample / "
                "automatic: cross-section %.4f / %.4f, cutting plane %.4f / %.4f, chord %.4f / %.4f\n",
                static_cast<unsigned long long>(seed), L, 1e3 * (start - base).norm(), 1e3 * past, cs.leaf_length,
                csa.leaf_length, cp.leaf_length, cpa.leaf_length, ch.leaf_length, cha.leaf_length);
    EXPECT_GT((start - base).norm(), 0.01) << seed;
    EXPECT_GT(past, 0.0) << seed;
    // Longer by the reach past the junction and by the lobe's offset from
    // the midrib (1.6-11 mm on these leaves): at least 1 mm, far above the
    // automatic tip end's shortfall.
    const double longer = std::max(0.5 * past, 0.001);
    EXPECT_GT(csa.leaf_length, cs.leaf_length + longer) << seed;
    EXPECT_GT(cpa.leaf_length, cp.leaf_length + longer) << seed;
    EXPECT_GT(cha.leaf_length, ch.leaf_length + longer) << seed;
    EXPECT_NEAR(cs.leaf_length, L, 0.01 * L) << seed;  // from the junction: the truth
    EXPECT_EQ(cs.key_points.note(), "key points: from the sample");
    EXPECT_EQ(csa.key_points.note(), "key points: automatic (PCA box extremes, eggplant-lw 2.2)");
  }
}

TEST(LwPlane, DegenerateLeavesGiveClearErrors) {
  const auto with = [](std::vector<Vec3> pts) {
    Sample s;
    s.cloud.points = std::move(pts);
    return s;
  };
  const Sample two = with({{0, 0, 0}, {1, 0, 0}});
  const Sample same = with(std::vector<Vec3>(50, Vec3(0.1, 0.2, 0.3)));
  std::vector<Vec3> line;
  for (int i = 0; i < 20; ++i) line.push_back(Vec3(1, 2, 3) * (0.01 * i));
  const Sample collinear = with(line);
  const std::vector<std::pair<std::string, std::function<void(const Sample&)>>> methods = {
      {"lw.cross_section", [](const Sample& s) { (void)lw_cross_section(s); }},
      {"lw.cutting_plane", [](const Sample& s) { (void)lw_cutting_plane(s); }},
      {"lw.boundary_polygon", [](const Sample& s) { (void)lw_boundary_polygon(s.cloud); }},
      {"lw.chord", [](const Sample& s) { (void)lw_chord(s); }},
  };
  for (const auto& [id, f] : methods) {
    EXPECT_EQ(message_of([&] { f(two); }), id + ": need at least 3 points, got 2");
    EXPECT_EQ(message_of([&] { f(Sample{}); }), id + ": need at least 3 points, got 0");
    EXPECT_EQ(message_of([&] { f(same); }), id + ": all 50 points coincide");
    EXPECT_EQ(message_of([&] { f(collinear); }).rfind(id + ": the 20 points are collinear", 0), 0u) << id;
    // Through the registry the same errors reach the harness.
    EXPECT_EQ(message_of([&] { (void)builtin_methods().get(id).measure(two, {}); }),
              id + ": need at least 3 points, got 2");
  }
  // Sample key points that coincide, or lie off the leaf.
  Sample s = ellipse(0.06, 0.03, INFINITY, 0, 0);
  s.key_points.tip = s.key_points.base;
  EXPECT_EQ(message_of([&] { (void)lw_cross_section(s); }), "lw.cross_section: length: the two key points coincide");
  EXPECT_EQ(message_of([&] { (void)lw_cutting_plane(s); }), "lw.cutting_plane: length: the two key points coincide");
  EXPECT_EQ(message_of([&] { (void)lw_chord(s); }), "lw.chord: length: the two key points coincide");
  Sample off = ellipse(0.06, 0.03, INFINITY, 0, 0);
  *off.key_points.width_left += Vec3(0.5, 0, 0);
  *off.key_points.width_right += Vec3(0.5, 0, 0);
  EXPECT_EQ(message_of([&] { (void)lw_cross_section(off); }).rfind("lw.cross_section: width: no leaf point within", 0),
            0u);
  // A chord along the leaf normal: no plane holds both it and w.
  Sample up = ellipse(0.06, 0.03, INFINITY, 0, 0);
  up.key_points.tip = *up.key_points.base + Vec3(0, 0, 0.05);
  EXPECT_EQ(message_of([&] { (void)lw_cross_section(up); }),
            "lw.cross_section: length: the key points' chord is along the leaf normal w, the plane is undefined");
}

TEST(LwPlane, OptionsOutOfRangeAreRefused) {
  const auto& reg = builtin_methods();
  const Sample s = ellipse(0.06, 0.03, INFINITY, 0, 0);
  const auto err = [&](const std::string& id, const std::string& key, const std::string& value) {
    MethodCall c;
    c.settings[key] = value;
    // The harness names the method (with_owner), as a run shows it.
    return with_owner(id, message_of([&] { (void)reg.get(id).measure(s, c); }));
  };
  EXPECT_EQ(err("lw.cross_section", "slab_spacings", "0"),
            "lw.cross_section: option slab_spacings = 0 is outside its valid range [0.1, 20]");
  EXPECT_EQ(err("lw.cross_section", "slab_half_width", "-0.001"),
            "lw.cross_section: option slab_half_width = -0.001 is outside its valid range [0, 1]");
  EXPECT_EQ(err("lw.cutting_plane", "bin_width", "2"),
            "lw.cutting_plane: option bin_width = 2 is outside its valid range [0, 1]");
  EXPECT_EQ(err("lw.cutting_plane", "max_offset_angle_deg", "91"),
            "lw.cutting_plane: option max_offset_angle_deg = 91 is outside its valid range [0, 90]");
  EXPECT_EQ(err("lw.boundary_polygon", "strip_width", "0"),
            "lw.boundary_polygon: option strip_width = 0 is outside its valid range [1e-05, 1]");
  EXPECT_EQ(err("lw.chord", "use_sample_key_points", "maybe"),
            "lw.chord: option use_sample_key_points expects true or false, got 'maybe'");
  EXPECT_EQ(err("lw.chord", "slab_spacings", "1"),
            "lw.chord: unknown option 'slab_spacings' (known: use_sample_key_points)");
  EXPECT_EQ(err("lw.boundary_polygon", "use_sample_key_points", "true"),
            "lw.boundary_polygon: unknown option 'use_sample_key_points' (known: strip_width, min_strip_spacings)");
  // In range, the options take effect.
  MethodCall fixed;
  fixed.settings = {{"slab_half_width", "0.002"}, {"bin_width", "0.005"}, {"project_to_plane", "false"}};
  EXPECT_NEAR(reg.get("lw.cross_section").measure(s, fixed).values.at(Trait::LeafLength), 0.12, 0.002);
}

TEST(LwPlane, FourMethodsRegisteredWithCitationsTraitsAndNotes) {
  const auto& reg = builtin_methods();
  const Sample s = ellipse(0.06, 0.03, 0.15, 20, 30);
  struct Expect {
    const char* id;
    const char* paper;
    std::vector<Trait> traits;
  };
  for (const auto& e : {Expect{"lw.cross_section", "eggplant-lw", {Trait::LeafLength, Trait::LeafWidth}},
                        Expect{"lw.cutting_plane", "eggplant-lw", {Trait::LeafLength, Trait::LeafWidth}},
                        Expect{"lw.boundary_polygon", "corn-tof", {Trait::LeafLength, Trait::LeafArea}},
                        Expect{"lw.chord", "eggplant-lw", {Trait::LeafLength, Trait::LeafWidth}}}) {
    const Method* m = reg.find(e.id);
    ASSERT_NE(m, nullptr) << e.id;
    EXPECT_EQ(m->citation.paper, e.paper);
    EXPECT_FALSE(m->citation.section.empty());
    EXPECT_EQ(m->traits, e.traits);
    EXPECT_TRUE(m->deterministic);
    const auto out = m->measure(s, {});
    for (Trait t : e.traits) EXPECT_GT(out.values.at(t), 0.0) << e.id;
    if (std::string(e.id) != "lw.boundary_polygon") {
      ASSERT_FALSE(out.notes.empty()) << e.id;
      EXPECT_EQ(out.notes[0], "key points: from the sample") << e.id;
      MethodCall automatic;
      automatic.settings["use_sample_key_points"] = "false";
      EXPECT_EQ(m->measure(s, automatic).notes[0], "key points: automatic (PCA box extremes, eggplant-lw 2.2)");
    }
    // Same sample, same numbers.
    EXPECT_EQ(m->measure(s, {}).values, out.values);
  }
  EXPECT_EQ(reg.get("lw.cross_section").citation.text(), "eggplant-lw 2.2, Fig. 5a");
  EXPECT_EQ(reg.get("lw.boundary_polygon").citation.text(), "corn-tof 2.4.2, Alg. 4");
}
