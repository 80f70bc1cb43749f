// The plane-family length and width methods (lw.cross_section,
// lw.cutting_plane, lw.chord, lw.boundary_polygon) side by side: sweeps over
// seeded random synthetic leaves with exact truth (analytic ellipses, flat
// and bent, noise-free and with 0.5 mm noise; parametric eggplant, Maranta
// and Dieffenbachia leaves, synthetic/leaf_crops), each printing its error
// table (min / mean / max, %) and asserting tolerances derived in its
// comment; then what the four share: the errors on degenerate leaves, the
// options' ranges, and their catalogue entries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/random.hpp"
#include "methods/lw/boundary_polygon.hpp"
#include "methods/lw/chord.hpp"
#include "methods/lw/cross_section.hpp"
#include "methods/lw/cutting_plane.hpp"
#include "support/errors.hpp"
#include "support/leaf_samples.hpp"
#include "synthetic/analytic_leaf.hpp"
#include "synthetic/leaf_crops.hpp"

using namespace tb;
using tb::test::ellipse_leaf;
using tb::test::message_of;

namespace {

struct ErrorSpread {
  double lo = INFINITY, hi = -INFINITY, sum = 0;
  int n = 0;
  void add(double x) {
    lo = std::min(lo, x), hi = std::max(hi, x), sum += x, ++n;
  }
};

void print(const std::string& title, const std::map<std::string, ErrorSpread>& table) {
  std::printf("[%s] relative error %%: min / mean / max\n", title.c_str());
  for (const auto& [k, r] : table)
    std::printf("  %-28s %+8.2f %+8.2f %+8.2f\n", k.c_str(), 100 * r.lo, 100 * r.sum / r.n, 100 * r.hi);
}

}  // namespace

// 40 random ellipses (a 4-10 cm, a/b 1.3-3, half bent with a/R 0.2-0.6, any
// pose), 4000 points each, every one noise-free and with 0.5 mm noise.
// Noise-free:
//   cross-section, cutting plane: flat leaves give the chord exactly (cut
//   points on the chord); bent ones the arc, short by sum g^3/(24 R^2) over
//   the polyline's gaps g (a few mm: < 0.05 %), within 0.2 %.
//   chord: exact, 2a / 2b flat, 2 R sin(a/R) bent (key points exact).
//   boundary polygon: the strip extremes fall short of the margin by about
//   d = pi a b / (n t) (0.3-1.8 mm here, n = 4000, t = 2 mm; the sparser
//   of these leaves get wider strips, 4 median spacings, and smaller
//   shortfalls, so the bounds below hold a fortiori), costing about
//   P d of area, up to twice that with the tips: area within [1 - 2 P d /
//   (pi a b) - 0.5 %, 1]; the half perimeter gains their zigzag, about
//   (d / t)^2 on the flanks, and is at least 0.99 x P/2, at most (1 + (d /
//   t)^2 + 2 %) x P/2; and always above 1.05 x 2a (a/b <= 3): not the length.
// Noisy (0.5 mm): the paper's neighbour sum is the noise zigzag, from +5 %
// on the sparsest leaves (4000 points on up to 240 cm^2, 2.5 mm apart, so
// cut points lie far apart along the cut next to 0.7 mm of noise between
// them) to +100 % on the densest (0.4 mm apart). 5 mm bins average the
// noise away where bins hold many points; on the sparsest leaves a bin next
// to an end key point may hold one point with its full noise (a 2.4 sigma
// outlier, 1.2 mm, measured), adding up to twice that over a 6 cm cut:
// within 3 %. The chord is unchanged (it reads only the key points).
TEST(LwPlaneSweep, AnalyticEllipses) {
  Rng rng(2027);
  std::map<std::string, ErrorSpread> clean, noisy;
  for (int i = 0; i < 40; ++i) {
    EllipseLeafSpec e;
    e.semi_length = rng.uniform(0.04, 0.10);
    e.semi_width = e.semi_length / rng.uniform(1.3, 3.0);
    if (i % 2) e.bend_radius = e.semi_length / rng.uniform(0.2, 0.6);
    e.inclination_deg = rng.uniform(0, 85);
    e.azimuth_deg = rng.uniform(0, 360);
    e.centre = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 1)};
    e.seed = 300 + i;
    const double a = e.semi_length, b = e.semi_width, R = e.bend_radius;
    const double P = ellipse_perimeter(a, b), A = std::numbers::pi * a * b;
    const double chord = std::isinf(R) ? 2 * a : 2 * R * std::sin(a / R);
    const Sample s = make_ellipse_leaf(e, "sweep");
    {
      const auto cs = lw_cross_section(s);
      const auto cp = lw_cutting_plane(s);
      const auto ch = lw_chord(s);
      const auto bp = lw_boundary_polygon(s.cloud);
      clean["cross_section length"].add(cs.leaf_length / (2 * a) - 1);
      clean["cross_section width"].add(cs.leaf_width / (2 * b) - 1);
      clean["cutting_plane length"].add(cp.leaf_length / (2 * a) - 1);
      clean["cutting_plane width"].add(cp.leaf_width / (2 * b) - 1);
      clean["chord length vs 2a"].add(ch.leaf_length / (2 * a) - 1);
      clean["boundary half-perim. vs 2a"].add(bp.leaf_length / (2 * a) - 1);
      clean["boundary half-perim. vs P/2"].add(bp.leaf_length / (P / 2) - 1);
      clean["boundary area"].add(bp.leaf_area / A - 1);
      // The continuation rule leaves no point of these cuts out.
      for (const auto* c : {&cs.length_cut, &cs.width_cut, &cp.length.cut, &cp.width.cut})
        EXPECT_EQ(c->branch_points, 0u) << i;
      EXPECT_NEAR(cs.leaf_length, 2 * a, 0.002 * 2 * a) << i;
      EXPECT_NEAR(cs.leaf_width, 2 * b, 0.002 * 2 * b) << i;
      EXPECT_NEAR(cp.leaf_length, 2 * a, 0.002 * 2 * a) << i;
      EXPECT_NEAR(cp.leaf_width, 2 * b, 0.002 * 2 * b) << i;
      EXPECT_NEAR(ch.leaf_length, chord, 1e-12) << i;
      EXPECT_NEAR(ch.leaf_width, 2 * b, 1e-12) << i;
      const double d = A / (4000 * 0.002);
      EXPECT_LE(bp.leaf_area, A) << i;
      EXPECT_GE(bp.leaf_area, A * (1 - 2 * P * d / A - 0.005)) << i;
      EXPECT_GE(bp.leaf_length, 0.99 * P / 2) << i;
      EXPECT_LE(bp.leaf_length, (1 + (d / 0.002) * (d / 0.002) + 0.02) * P / 2) << i;
      EXPECT_GT(bp.leaf_length, 1.05 * 2 * a) << i;
    }
    e.noise_sd = 0.0005;
    const Sample n = make_ellipse_leaf(e, "sweep-noisy");
    {
      const auto cs = lw_cross_section(n);
      CrossSectionOptions binned;
      binned.bin_width = 0.005;
      const auto csb = lw_cross_section(n, binned);
      CuttingPlaneOptions cbinned;
      cbinned.bin_width = 0.005;
      const auto cpb = lw_cutting_plane(n, cbinned);
      const auto cp = lw_cutting_plane(n);
      noisy["cross_section length"].add(cs.leaf_length / (2 * a) - 1);
      noisy["cross_section width"].add(cs.leaf_width / (2 * b) - 1);
      noisy["cutting_plane length"].add(cp.leaf_length / (2 * a) - 1);
      noisy["cutting_plane width"].add(cp.leaf_width / (2 * b) - 1);
      noisy["cross_section 5mm length"].add(csb.leaf_length / (2 * a) - 1);
      noisy["cross_section 5mm width"].add(csb.leaf_width / (2 * b) - 1);
      noisy["cutting_plane 5mm length"].add(cpb.leaf_length / (2 * a) - 1);
      noisy["cutting_plane 5mm width"].add(cpb.leaf_width / (2 * b) - 1);
      const auto bp = lw_boundary_polygon(n.cloud);
      noisy["boundary half-perim. vs P/2"].add(bp.leaf_length / (P / 2) - 1);
      noisy["boundary area"].add(bp.leaf_area / A - 1);
      // Of the noisy ones, at most a point or 0.2 % (noise beyond 4 sigma).
      for (const auto* c : {&cs.length_cut, &cs.width_cut, &cp.length.cut, &cp.width.cut})
        EXPECT_LE(c->branch_points, 1 + c->slab_points / 500) << i;
      EXPECT_GT(cs.leaf_length, 1.05 * 2 * a) << i;
      EXPECT_GT(cp.leaf_length, 1.05 * 2 * a) << i;
      for (double v : {csb.leaf_length / (2 * a), cpb.leaf_length / (2 * a)}) EXPECT_NEAR(v, 1.0, 0.03) << i;
      for (double v : {csb.leaf_width / (2 * b), cpb.leaf_width / (2 * b)}) EXPECT_NEAR(v, 1.0, 0.03) << i;
      EXPECT_EQ(lw_chord(n).leaf_length, lw_chord(s).leaf_length) << i;
    }
  }
  print("ellipses, noise-free, 4000 points", clean);
  print("ellipses, 0.5 mm noise, 4000 points", noisy);
}

// 15 random leaves each of eggplant, Maranta and Dieffenbachia (cupped,
// drooped, twisted, wavy within each crop's ranges; petiole removed as
// eggplant-lw 2.1 did), about one point per mm^2, sample key points.
// Noise-free:
//   cross-section, cutting plane lengths: the midrib of these leaves lies
//   nearly in one plane holding the normal, so within 0.5 %; widths: the
//   truth is the flattened width perpendicular to the midrib, the cut runs
//   through the width ends across a cupped, drooped surface, not
//   perpendicular to the midrib where the leaf twists: within 1.5 %.
//   chord: never longer than the surface (+0.2 % for waves, which stretch),
//   and at most 5 % shorter at these bends and cups.
//   boundary polygon: area within 6 % (the strips project onto the PCA
//   (u, v) plane to pick extremes; cupping across v is not followed); half
//   perimeter at least 1.1 x L on these broad leaves (L/W <= 2.8).
// Noisy (0.5 mm): paper's neighbour sum +20 % and more; with 5 mm bins
// length and width within [-0.5 %, +1.5 %].
TEST(LwPlaneSweep, CropLeaves) {
  for (Crop crop : {Crop::Eggplant, Crop::Maranta, Crop::Dieffenbachia}) {
    Rng rng(derive_seed(2027, crop_name(crop)));
    std::map<std::string, ErrorSpread> clean, noisy;
    for (int i = 0; i < 15; ++i) {
      LeafSpec spec = random_leaf_spec(crop, rng);
      spec.petiole.reset();
      const LeafModel m = build_leaf(spec);
      const double L = m.truth.at(Trait::LeafLength), W = m.truth.at(Trait::LeafWidth);
      const double A = m.truth.at(Trait::LeafArea);
      const auto points = static_cast<std::size_t>(A * 1e6);
      const Sample s = test::sample_leaf_model(m, points, 0.0, 40 + i);
      const auto cs = lw_cross_section(s);
      const auto cp = lw_cutting_plane(s);
      const auto ch = lw_chord(s);
      const auto bp = lw_boundary_polygon(s.cloud);
      clean["cross_section length"].add(cs.leaf_length / L - 1);
      clean["cross_section width"].add(cs.leaf_width / W - 1);
      clean["cutting_plane length"].add(cp.leaf_length / L - 1);
      clean["cutting_plane width"].add(cp.leaf_width / W - 1);
      clean["chord length"].add(ch.leaf_length / L - 1);
      clean["chord width"].add(ch.leaf_width / W - 1);
      clean["boundary half-perimeter"].add(bp.leaf_length / L - 1);
      clean["boundary area"].add(bp.leaf_area / A - 1);
      const std::string at = std::string(crop_name(crop)) + " #" + std::to_string(i);
      for (const auto* c : {&cs.length_cut, &cs.width_cut, &cp.length.cut, &cp.width.cut})
        EXPECT_EQ(c->branch_points, 0u) << at;
      for (double v : {cs.leaf_length / L, cp.leaf_length / L}) EXPECT_NEAR(v, 1.0, 0.005) << at;
      for (double v : {cs.leaf_width / W, cp.leaf_width / W}) EXPECT_NEAR(v, 1.0, 0.015) << at;
      for (double v : {ch.leaf_length / L, ch.leaf_width / W}) {
        EXPECT_LT(v, 1.002) << at;
        EXPECT_GT(v, 0.95) << at;
      }
      EXPECT_NEAR(bp.leaf_area / A, 1.0, 0.06) << at;
      EXPECT_GT(bp.leaf_length, 1.1 * L) << at;

      const Sample n = test::sample_leaf_model(m, points, 0.0005, 40 + i);
      CrossSectionOptions cso;
      cso.bin_width = 0.005;
      CuttingPlaneOptions cpo;
      cpo.bin_width = 0.005;
      const auto csn = lw_cross_section(n), csb = lw_cross_section(n, cso);
      const auto cpn = lw_cutting_plane(n), cpb = lw_cutting_plane(n, cpo);
      noisy["cross_section length"].add(csn.leaf_length / L - 1);
      noisy["cross_section width"].add(csn.leaf_width / W - 1);
      noisy["cutting_plane length"].add(cpn.leaf_length / L - 1);
      noisy["cutting_plane width"].add(cpn.leaf_width / W - 1);
      noisy["cross_section 5mm length"].add(csb.leaf_length / L - 1);
      noisy["cross_section 5mm width"].add(csb.leaf_width / W - 1);
      noisy["cutting_plane 5mm length"].add(cpb.leaf_length / L - 1);
      noisy["cutting_plane 5mm width"].add(cpb.leaf_width / W - 1);
      noisy["boundary area"].add(lw_boundary_polygon(n.cloud).leaf_area / A - 1);
      for (double v : {csn.leaf_length / L, cpn.leaf_length / L, csn.leaf_width / W, cpn.leaf_width / W})
        EXPECT_GT(v, 1.2) << at;
      for (double v : {csb.leaf_length / L, cpb.leaf_length / L, csb.leaf_width / W, cpb.leaf_width / W}) {
        EXPECT_GT(v, 0.995) << at;
        EXPECT_LT(v, 1.015) << at;
      }
    }
    print(std::string(crop_name(crop)) + ", noise-free, 1 point/mm^2", clean);
    print(std::string(crop_name(crop)) + ", 0.5 mm noise, 1 point/mm^2", noisy);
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
  Sample s = ellipse_leaf(0.06, 0.03, INFINITY, 0, 0);
  s.key_points.tip = s.key_points.base;
  // The method's own words; a run puts the id in front (with_owner).
  const auto in_a_run = [](const std::string& id, const Sample& leaf) {
    return with_owner(id, message_of([&] { (void)builtin_methods().get(id).measure(leaf, {}); }));
  };
  EXPECT_EQ(message_of([&] { (void)lw_cross_section(s); }), "length: the two key points coincide");
  EXPECT_EQ(message_of([&] { (void)lw_cutting_plane(s); }), "length: the two key points coincide");
  EXPECT_EQ(message_of([&] { (void)lw_chord(s); }), "length: the two key points coincide");
  for (const char* id : {"lw.cross_section", "lw.cutting_plane", "lw.chord"})
    EXPECT_EQ(in_a_run(id, s), std::string(id) + ": length: the two key points coincide");
  Sample off = ellipse_leaf(0.06, 0.03, INFINITY, 0, 0);
  *off.key_points.width_left += Vec3(0.5, 0, 0);
  *off.key_points.width_right += Vec3(0.5, 0, 0);
  EXPECT_EQ(message_of([&] { (void)lw_cross_section(off); }).rfind("lw.cross_section: width: no leaf point within", 0),
            0u);
  // A chord along the leaf normal: no plane holds both it and w.
  Sample up = ellipse_leaf(0.06, 0.03, INFINITY, 0, 0);
  up.key_points.tip = *up.key_points.base + Vec3(0, 0, 0.05);
  EXPECT_EQ(message_of([&] { (void)lw_cross_section(up); }),
            "length: the key points' chord is along the leaf normal w, the plane is undefined");
  EXPECT_EQ(in_a_run("lw.cross_section", up),
            "lw.cross_section: length: the key points' chord is along the leaf normal w, the plane is undefined");
}

TEST(LwPlane, OptionsOutOfRangeAreRefused) {
  const auto& reg = builtin_methods();
  const Sample s = ellipse_leaf(0.06, 0.03, INFINITY, 0, 0);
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
  const Sample s = ellipse_leaf(0.06, 0.03, 0.15, 20, 30);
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
