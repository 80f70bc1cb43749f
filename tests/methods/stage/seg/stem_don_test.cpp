// seg.stem_don (mvs-ornamentals II-E, III-B): eq. 1 on constructed normals
// cases (a plane gives DoN 0 exactly; a thin tube does not), a plane with a
// thin vertical stem through it (stem points go to the stem part, the plane
// stays), the fill-back rule (only DoN-removed points within r4 come back),
// our implementation against PCL's classes, errors, the stage's parts and
// labels, and a synthetic Maranta plant and the real labelled maize scans
// scored against their labels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/random.hpp"
#include "methods/stage.hpp"
#include "methods/stage/seg/stem_don.hpp"
#include "support/errors.hpp"
#include "support/shared_data.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"

using namespace tb;
using tb::test::message_of;

namespace tb::test {
// The plant points (stem, petioles, leaves) of maranta-mvs sample 0, seed 1
// (region_growing_test.cpp).
const PointCloud& maranta_plant();
// The real labelled maize scans, empty when the data root is absent
// (region_growing_test.cpp).
const std::vector<std::pair<std::string, PointCloud>>& real_maize();
}  // namespace tb::test

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kPlane = 10, kTube = 1;  // labels of the constructed scene

// A horizontal square (side 0.2 m, z = 0) sampled on a jittered 2 mm grid
// and a vertical tube (radius 2 mm, a petiole's) from z = 0.01 to 0.15 m
// above its centre on a jittered 2 mm grid, labelled kPlane and kTube.
PointCloud plane_and_tube(std::uint64_t seed, double tube_radius = 0.002) {
  Rng rng(seed);
  PointCloud c;
  const double h = 0.002;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) {
      c.points.emplace_back(-0.1 + (i + 0.5 + rng.uniform(-0.3, 0.3)) * h, -0.1 + (j + 0.5 + rng.uniform(-0.3, 0.3)) * h,
                            0.0);
      c.labels.push_back(kPlane);
    }
  const int around = std::max(6, static_cast<int>(std::lround(2 * kPi * tube_radius / h)));
  for (double z = 0.01; z < 0.15; z += h)
    for (int k = 0; k < around; ++k) {
      const double th = 2 * kPi * (k + rng.uniform(-0.3, 0.3)) / around;
      c.points.emplace_back(0.03 + tube_radius * std::cos(th), 0.02 + tube_radius * std::sin(th),
                            z + rng.uniform(-0.3, 0.3) * h);
      c.labels.push_back(kTube);
    }
  return c;
}

struct Score {
  double precision = 0, recall = 0;
};

// Precision and recall of `predicted` (indices) against the points whose
// label satisfies `truth`.
template <class Pred>
Score score(const std::vector<int>& labels, const std::vector<std::size_t>& predicted, Pred truth) {
  std::size_t hit = 0, total = 0;
  for (auto i : predicted) hit += truth(labels[i]);
  for (int l : labels) total += truth(l);
  Score s;
  s.precision = predicted.empty() ? 0.0 : static_cast<double>(hit) / static_cast<double>(predicted.size());
  s.recall = total == 0 ? 0.0 : static_cast<double>(hit) / static_cast<double>(total);
  return s;
}

bool is_stem_label(int l) { return l == organ::stem || l == organ::petiole; }

}  // namespace

TEST(StageStemDon, PlaneHasZeroDonAndThinTubeDoesNot) {
  const PointCloud c = plane_and_tube(3);
  const double spacing = mean_point_spacing(c.points, "test");
  EXPECT_GT(spacing, 0.0018);  // the 2 mm step (measured 2.11 mm)
  EXPECT_LT(spacing, 0.0024);
  const double r1 = 2 * spacing, r2 = 2 * r1;
  const auto don = difference_of_normals(c.points, r1, r2, true);
  std::size_t far_plane = 0, tube = 0, tube_high = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vec3& p = c.points[i];
    const double to_tube = std::hypot(p.x() - 0.03, p.y() - 0.02);
    if (c.labels[i] == kPlane && to_tube > 0.002 + r2) {
      // Every neighbourhood of a plane point is in the plane: both normals
      // are +-z and eq. 1 gives 0 (to rounding).
      ++far_plane;
      ASSERT_FALSE(std::isnan(don[i])) << i;
      EXPECT_LT(don[i], 1e-6f) << i;
    }
    if (c.labels[i] == kTube && p.z() > 0.01 + r2 && p.z() < 0.15 - r2) {
      ++tube;
      tube_high += !(don[i] < 0.03f);  // NaN (too few neighbours) counts as not flat
    }
  }
  EXPECT_GT(far_plane, 9000u);
  // A 2 mm tube inside r2 ~ 6 mm spheres: its r2 neighbourhood is a short
  // rod whose cross-section has no preferred direction, so the two normals
  // disagree on most of it (measured: 0.95).
  EXPECT_GT(static_cast<double>(tube_high) / static_cast<double>(tube), 0.8) << tube_high << " of " << tube;
}

TEST(StageStemDon, DonIsHalfTheNormalDifferenceOnAFold) {
  // A sharp fold: the plane z = 0 for x < 0 and a plane rising at 60 deg for
  // x > 0, densely sampled. At the fold line the r1 and r2 neighbourhoods
  // both straddle the fold; far from it both are single planes (DoN 0).
  PointCloud c;
  const double h = 0.0005, rise = 60.0 * kPi / 180.0;
  for (int i = -100; i <= 100; ++i)
    for (int j = -40; j <= 40; ++j) {
      const double s = i * h, y = j * h;
      c.points.push_back(s < 0 ? Vec3(s, y, 0) : Vec3(s * std::cos(rise), y, s * std::sin(rise)));
    }
  const auto don = difference_of_normals(c.points, 0.002, 0.004, false);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vec3& p = c.points[i];
    const double s = p.x() < 0 ? p.x() : std::hypot(p.x(), p.z());
    if (std::abs(p.y()) < 0.015 && std::abs(s) > 0.0045 && std::abs(s) < 0.045) {
      EXPECT_LT(don[i], 1e-6f) << i;
    }
    // eq. 1 is bounded by sqrt(2)/2 (normals on the same side first).
    EXPECT_LE(don[i], 0.70711f);
  }
}

TEST(StageStemDon, PlaneAndTubeSeparated) {
  PointCloud c = plane_and_tube(5);
  const StemDonResult r = remove_stems_don(c.points);
  const Score stem = score(c.labels, r.stem, [](int l) { return l == kTube; });
  const Score leaf = score(c.labels, r.leaf, [](int l) { return l == kPlane; });
  // Measured: stem precision 1.000, recall 0.943 (the tube's lowest r4 =
  // r2 above the plane is filled back, as the paper's rule does with stem
  // ends near leaves); every plane point kept.
  EXPECT_GT(stem.precision, 0.99);
  EXPECT_GT(stem.recall, 0.90);
  EXPECT_GT(leaf.recall, 0.999);
  EXPECT_EQ(r.leaf.size() + r.stem.size(), c.size());
  EXPECT_GE(r.clusters_kept, 1u);
  EXPECT_DOUBLE_EQ(r.r2, 2 * r.r1);
  EXPECT_DOUBLE_EQ(r.r3, r.r2);
  EXPECT_DOUBLE_EQ(r.r4, r.r2);
}

TEST(StageStemDon, FillBackReturnsOnlyDonRemovedPointsWithinR4) {
  PointCloud c = plane_and_tube(7);
  StemDonOptions none;
  none.r4_factor = 0;  // no fill-back
  const StemDonResult a = remove_stems_don(c.points, none);
  const StemDonResult b = remove_stems_don(c.points);
  EXPECT_EQ(a.filled_back, 0u);
  // Without fill-back the canopy is exactly the kept clusters; with it,
  // those plus the filled-back points, each within r4 of the former.
  EXPECT_EQ(a.leaf.size(), a.don_leaf - a.fragments_removed);
  EXPECT_EQ(b.leaf.size(), a.leaf.size() + b.filled_back);
  EXPECT_TRUE(std::includes(b.leaf.begin(), b.leaf.end(), a.leaf.begin(), a.leaf.end()));
  std::vector<std::size_t> added;
  std::set_difference(b.leaf.begin(), b.leaf.end(), a.leaf.begin(), a.leaf.end(), std::back_inserter(added));
  ASSERT_EQ(added.size(), b.filled_back);
  for (auto i : added) {
    EXPECT_FALSE(b.don[i] < 0.03f) << i;  // a DoN stem candidate
    double nearest = 1e9;
    for (auto j : a.leaf) nearest = std::min(nearest, (c.points[i] - c.points[j]).norm());
    EXPECT_LT(nearest, b.r4) << i;
  }
  // Fragments never come back: they are > r3 = r4 from the canopy.
  StemDonOptions two = StemDonOptions{};
  two.fill_passes = 3;
  const StemDonResult m = remove_stems_don(c.points, two);
  EXPECT_GE(m.leaf.size(), b.leaf.size());
}

TEST(StageStemDon, OursAgreesWithPcl) {
  PointCloud c = plane_and_tube(9);
  const StemDonResult ours = remove_stems_don(c.points);
  const StemDonResult pcl = remove_stems_don_pcl(c.points);
  EXPECT_DOUBLE_EQ(ours.r1, pcl.r1);
  std::size_t differ = 0, don_differ = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const bool a = std::isnan(ours.don[i]), b = std::isnan(pcl.don[i]);
    EXPECT_EQ(a, b) << i;
    if (!a && !b) don_differ += std::abs(ours.don[i] - pcl.don[i]) > 1e-3f;
  }
  std::vector<std::size_t> sym;
  std::set_symmetric_difference(ours.stem.begin(), ours.stem.end(), pcl.stem.begin(), pcl.stem.end(),
                                std::back_inserter(sym));
  differ = sym.size();
  // Float against double at the radius boundaries: a handful of points.
  EXPECT_LT(don_differ, c.size() / 200) << don_differ;
  EXPECT_LT(differ, c.size() / 200) << differ;
}

TEST(StageStemDon, ErrorsNameTheStageAndTheValue) {
  const PointCloud c = plane_and_tube(1);
  std::vector<Vec3> few(c.points.begin(), c.points.begin() + 150);
  EXPECT_EQ(message_of([&] { (void)remove_stems_don(few); }),
            "need at least min_cluster = 200 points (and 3 for a normal), got 150");
  StemDonOptions bad;
  bad.threshold = 0;
  EXPECT_EQ(message_of([&] { (void)remove_stems_don(c.points, bad); }),
            "option threshold = 0 is outside its valid range (0, 1]");
  bad = {};
  bad.r2_factor = 1.0;
  EXPECT_EQ(message_of([&] { (void)remove_stems_don(c.points, bad); }),
            "option r2_factor = 1 is outside its valid range (1, 100]");
  std::vector<Vec3> same(300, Vec3(1, 2, 3));
  EXPECT_EQ(message_of([&] { (void)remove_stems_don(same); }),
            "the average point distance is 0 m (coincident points?): no radius to work at");
  std::vector<Vec3> nan = few;
  nan.resize(300, Vec3::Zero());
  nan[17] = Vec3(0, std::nan(""), 0);
  EXPECT_EQ(message_of([&] { (void)remove_stems_don(nan); }), "point 17 is not finite");
  EXPECT_EQ(message_of([&] { (void)difference_of_normals(c.points, 0.004, 0.002, true); }),
            "the DoN radii must satisfy 0 < r1 < r2, got r1 = 0.004 m, r2 = 0.002 m");
  // The stage checks settings before any work.
  Sample s;
  s.cloud = c;
  StageCall call;
  call.settings["threshold"] = "2";
  EXPECT_NE(message_of([&] { (void)apply_stage(builtin_stages().get("seg.stem_don"), s, call); }).find("threshold"),
            std::string::npos);
}

TEST(StageStemDon, StageSetsPartsWithLabels) {
  Sample s;
  s.cloud = plane_and_tube(11);
  const std::size_t n = s.cloud.size();
  const Stage& stage = builtin_stages().get("seg.stem_don");
  EXPECT_EQ(stage.citation.paper, "mvs-ornamentals");
  const StageReport rep = apply_stage(stage, s, {});
  ASSERT_TRUE(s.parts.count(kPartStem));
  const PointCloud& stem = s.parts.at(kPartStem);
  EXPECT_EQ(stem.size() + s.cloud.size(), n);
  ASSERT_EQ(stem.labels.size(), stem.size());
  ASSERT_EQ(s.cloud.labels.size(), s.cloud.size());
  std::size_t tube_in_stem = 0;
  for (int l : stem.labels) tube_in_stem += l == kTube;
  EXPECT_GT(static_cast<double>(tube_in_stem) / static_cast<double>(stem.size()), 0.99);
  EXPECT_DOUBLE_EQ(rep.values.at("threshold"), 0.03);
  // A Dieffenbachia sample gets the paper's 0.09 unless set.
  Sample d;
  d.cloud = plane_and_tube(11);
  d.species = "dieffenbachia_picta";
  EXPECT_DOUBLE_EQ(apply_stage(stage, d, {}).values.at("threshold"), 0.09);
  StageCall call;
  call.settings["threshold"] = "0.05";
  Sample e;
  e.cloud = plane_and_tube(11);
  e.species = "dieffenbachia_picta";
  EXPECT_DOUBLE_EQ(apply_stage(stage, e, call).values.at("threshold"), 0.05);
}

TEST(StageStemDon, SyntheticMarantaScoredByLabel) {
  const PointCloud& plant = tb::test::maranta_plant();
  std::size_t stem_true = 0;
  for (int l : plant.labels) stem_true += is_stem_label(l);
  for (const double threshold : {0.03, 0.09}) {
    StemDonOptions o;
    o.threshold = threshold;
    const StemDonResult r = remove_stems_don(plant.points, o);
    const Score stem = score(plant.labels, r.stem, is_stem_label);
    const Score leaf = score(plant.labels, r.leaf, organ::is_leaf);
    std::printf("maranta-mvs, threshold %.2f: %zu points (%zu stem/petiole), spacing %.5f m; DoN leaf %zu (%.3f); stem "
                "precision %.3f recall %.3f; leaf precision %.3f recall %.3f\n",
                threshold, plant.size(), stem_true, r.spacing, r.don_leaf,
                static_cast<double>(r.don_leaf) / static_cast<double>(plant.size()), stem.precision, stem.recall,
                leaf.precision, leaf.recall);
    // Measured, threshold 0.03 (the paper's Maranta value): 3.8 % of the
    // points flat after the DoN (the paper: 19.4 %), the canopy 17 % of the
    // leaf points, all of them leaf; every stem point removed. At 0.09: stem
    // precision 0.83, recall 0.96, leaf precision 0.997, recall 0.99.
    EXPECT_GT(leaf.precision, 0.99) << threshold;
    EXPECT_GT(stem.recall, 0.9) << threshold;
    EXPECT_GT(leaf.recall, threshold < 0.05 ? 0.1 : 0.95) << threshold;
    if (threshold > 0.05) {
      EXPECT_GT(stem.precision, 0.7);
    }
  }
}

TEST(StageStemDon, RealMaizeScoredByLabel) {
  const auto& scans = tb::test::real_maize();
  if (scans.empty()) GTEST_SKIP() << "maize-polycam-leafarea not found under " << tb::test::data_root();
  for (const auto& [name, c] : scans)
    for (const double threshold : {0.03, 0.09}) {
      StemDonOptions o;
      o.threshold = threshold;
      const StemDonResult r = remove_stems_don(c.points, o);
      const Score stem = score(c.labels, r.stem, [](int l) { return l == 1; });
      const Score leaf = score(c.labels, r.leaf, [](int l) { return l >= 2; });
      std::printf("%s, threshold %.2f: %zu points, spacing %.5f m; stem precision %.3f recall %.3f; leaf precision "
                  "%.3f recall %.3f\n",
                  name.c_str(), threshold, c.size(), r.spacing, stem.precision, stem.recall, leaf.precision,
                  leaf.recall);
      // Measured: at 0.03 no leaf-candidate cluster reaches 200 points on
      // these sparse clouds (spacing 4-5 mm): everything is stem. At 0.09
      // the canopy is leaf at precision 0.91-0.96 and holds 55-66 % of the
      // leaf points; the stem part holds 47-74 % of the stem at precision
      // 0.12-0.18 (most of it is leaf).
      if (threshold < 0.05) {
        EXPECT_TRUE(r.leaf.empty()) << name;
      } else {
        EXPECT_GT(leaf.precision, 0.9) << name;
        EXPECT_GT(leaf.recall, 0.5) << name;
        EXPECT_GT(stem.recall, 0.4) << name;
      }
    }
}

TEST(StageStemDonSweep, DISABLED_Print) {
  const auto run = [](const char* name, const PointCloud& c, auto is_stem) {
    for (double f : {2.0, 4.0, 8.0})
      for (double t : {0.03, 0.09, 0.2}) {
        StemDonOptions o;
        o.r1_factor = f;
        o.threshold = t;
        const StemDonResult r = remove_stems_don(c.points, o);
        const Score stem = score(c.labels, r.stem, is_stem);
        const Score leaf = score(c.labels, r.leaf, [&](int l) { return !is_stem(l); });
        std::printf("%s r1=%gs t=%g: DoN leaf %.3f, clusters %zu; stem P %.3f R %.3f leaf P %.3f R %.3f\n", name, f, t,
                    double(r.don_leaf) / c.size(), r.clusters_kept, stem.precision, stem.recall, leaf.precision,
                    leaf.recall);
      }
  };
  run("maranta", tb::test::maranta_plant(), is_stem_label);
  const auto& scans = tb::test::real_maize();
  if (!scans.empty()) run("maize1", scans[0].second, [](int l) { return l == 1; });
  if (scans.size() > 3) run("maize6", scans[3].second, [](int l) { return l == 1; });
}
