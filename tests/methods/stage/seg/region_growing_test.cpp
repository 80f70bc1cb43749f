// seg.overlap_curvature and seg.region_growing (mvs-ornamentals II-F,
// III-C; corn-kinect's region growing): the curvature of constructed
// neighbourhoods (a plane, a right-angle crease, an isotropic blob), two
// touching leaves separated into two leaves matching the truth, our region
// growing against PCL's, errors, the stages' parts, and the whole chain
// seg.stem_don -> seg.overlap_curvature -> seg.region_growing on a
// synthetic Maranta plant and on the real labelled maize scans, scored by
// label (leaves found of leaves true, leaf and stem point precision and
// recall).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>
#include <sstream>
#include <tuple>

#include "core/random.hpp"
#include "methods/stage.hpp"
#include "methods/stage/seg/region_growing.hpp"
#include "methods/stage/seg/stem_don.hpp"
#include "support/errors.hpp"
#include "support/shared_data.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"

using namespace tb;
using tb::test::message_of;

namespace tb::test {

const PointCloud& maranta_plant() {
  static const PointCloud plant = [] {
    const SyntheticSample s = make_sample(find_preset("maranta-mvs"), 0, 1);
    // The paper's preprocessing (II-D) leaves the plant: here its labels do.
    std::vector<std::size_t> keep;
    for (std::size_t i = 0; i < s.scan.size(); ++i) {
      const int l = s.scan.labels[i];
      if (l == organ::stem || l == organ::petiole || organ::is_leaf(l)) keep.push_back(i);
    }
    return s.scan.subset(keep);
  }();
  return plant;
}

const std::vector<std::pair<std::string, PointCloud>>& real_maize() {
  static const std::vector<std::pair<std::string, PointCloud>> scans = [] {
    std::vector<std::pair<std::string, PointCloud>> out;
    const auto dir = data_root() / "real" / "maize-polycam-leafarea";
    if (!std::filesystem::is_directory(dir)) return out;
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".txt") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      std::ifstream in(f);
      PointCloud c;
      double x, y, z;
      int label;
      std::string line;
      while (std::getline(in, line)) {
        std::istringstream ls(line);
        if (ls >> x >> y >> z >> label) {
          c.points.emplace_back(x, y, z);
          c.labels.push_back(label);
        }
      }
      out.emplace_back(f.filename().string(), std::move(c));
    }
    return out;
  }();
  return scans;
}

}  // namespace tb::test

namespace {

constexpr double kPi = std::numbers::pi;

// A rectangle in the plane through `origin` spanned by unit u, v, sampled
// on a jittered grid of step h with Gaussian noise along u x v.
void rectangle(PointCloud& c, Rng& rng, const Vec3& origin, const Vec3& u, const Vec3& v, double lu, double lv,
               double h, double noise, int label) {
  const Vec3 n = u.cross(v).normalized();
  for (int i = 0; i < static_cast<int>(lu / h); ++i)
    for (int j = 0; j < static_cast<int>(lv / h); ++j) {
      const double a = (i + 0.5 + rng.uniform(-0.3, 0.3)) * h, b = (j + 0.5 + rng.uniform(-0.3, 0.3)) * h;
      c.points.push_back(origin + a * u + b * v + noise * rng.normal() * n);
      c.labels.push_back(label);
    }
}

// Two leaves that touch: leaf 1 horizontal (0.12 x 0.06 m), leaf 2 (0.10 x
// 0.03 m) rising at `angle_deg` from a line across the middle of leaf 1,
// its lower edge resting on it (Fig. 5 (b1): leaves connecting with each
// other), 1.5 mm jittered grid, 0.1 mm noise.
PointCloud touching_leaves(std::uint64_t seed, double angle_deg = 40.0) {
  Rng rng(seed);
  PointCloud c;
  const double h = 0.0015, a = angle_deg * kPi / 180.0;
  rectangle(c, rng, Vec3(0, 0, 0), Vec3::UnitX(), Vec3::UnitY(), 0.12, 0.06, h, 0.0001, organ::leaf(1));
  rectangle(c, rng, Vec3(0.07, 0.015, 0.0), Vec3(std::cos(a), 0, std::sin(a)), Vec3::UnitY(), 0.10, 0.03, h, 0.0001,
            organ::leaf(2));
  return c;
}

struct LeafScore {
  int true_leaves = 0;
  int predicted = 0;
  int found = 0;          // true leaves with a predicted leaf of IoU >= 0.5
  double mean_iou = 0.0;  // over the found ones
};

// Predicted leaf parts against the true leaf labels of `truth` (the cloud
// before segmentation): a true leaf is found when a predicted leaf shares
// at least half of the union of both (IoU >= 0.5; at most one can).
LeafScore score_leaves(const Sample& s, const PointCloud& truth) {
  std::map<int, std::size_t> true_size;
  for (int l : truth.labels)
    if (organ::is_leaf(l)) ++true_size[l];
  LeafScore sc;
  sc.true_leaves = static_cast<int>(true_size.size());
  std::map<int, double> best;
  for (const auto& [name, part] : s.parts) {
    if (!is_leaf_part(name)) continue;
    ++sc.predicted;
    std::map<int, std::size_t> hist;
    for (int l : part.labels) ++hist[l];
    for (const auto& [l, inter] : hist) {
      if (!organ::is_leaf(l)) continue;
      const double iou = static_cast<double>(inter) /
                         static_cast<double>(part.size() + true_size[l] - inter);
      best[l] = std::max(best[l], iou);
    }
  }
  for (const auto& [l, iou] : best)
    if (iou >= 0.5) {
      ++sc.found;
      sc.mean_iou += iou;
    }
  if (sc.found) sc.mean_iou /= sc.found;
  return sc;
}

struct PointScore {
  double leaf_precision = 0, leaf_recall = 0, stem_precision = 0, stem_recall = 0;
};

// Leaf points = every leaf part; stem points = the stem part.
template <class IsStem, class IsLeaf>
PointScore score_points(const Sample& s, const PointCloud& truth, IsStem is_stem, IsLeaf is_leaf) {
  std::size_t true_stem = 0, true_leaf = 0;
  for (int l : truth.labels) {
    true_stem += is_stem(l);
    true_leaf += is_leaf(l);
  }
  std::size_t pred_leaf = 0, hit_leaf = 0, pred_stem = 0, hit_stem = 0;
  for (const auto& [name, part] : s.parts) {
    if (is_leaf_part(name)) {
      pred_leaf += part.size();
      for (int l : part.labels) hit_leaf += is_leaf(l);
    } else if (name == kPartStem) {
      pred_stem += part.size();
      for (int l : part.labels) hit_stem += is_stem(l);
    }
  }
  const auto ratio = [](std::size_t a, std::size_t b) { return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0; };
  return {ratio(hit_leaf, pred_leaf), ratio(hit_leaf, true_leaf), ratio(hit_stem, pred_stem), ratio(hit_stem, true_stem)};
}

void run_chain(Sample& s, const Settings& don = {}, const Settings& overlap = {}, const Settings& grow = {}) {
  const auto& reg = builtin_stages();
  StageCall a, b, c;
  a.settings = don;
  b.settings = overlap;
  c.settings = grow;
  (void)apply_stage(reg.get("seg.stem_don"), s, a);
  (void)apply_stage(reg.get("seg.overlap_curvature"), s, b);
  (void)apply_stage(reg.get("seg.region_growing"), s, c);
}

// Grid points of the square |x|, |y| <= 0.012 (step 0.5 mm) in the plane
// z = 0 (x >= 0 only when `half`), plus the vertical half-plane x = 0,
// z > 0 (and, with `cross`, z < 0): a fold (L), a leaf resting on
// another (T) or two crossing leaves (X), the origin on the contact line.
PointCloud junction(bool half, bool cross) {
  PointCloud c;
  const double h = 0.0005;
  for (int i = -24; i <= 24; ++i)
    for (int j = -24; j <= 24; ++j) {
      if (!(half && i < 0)) c.points.emplace_back(i * h, j * h, 0.0);
      if (i != 0 && (i > 0 || cross)) c.points.emplace_back(0.0, j * h, i * h);
    }
  return c;
}

std::size_t origin_index(const PointCloud& c) {
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c.points[i].isZero()) return i;
  return c.size();
}

}  // namespace

TEST(StageOverlapCurvature, PlaneBlobAndJunctionsAnalytic) {
  Rng rng(2);
  PointCloud plane;
  rectangle(plane, rng, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.05, 0.05, 0.001, 0.0, 1);
  const auto flat = point_curvature(plane.points, 20, false, "test");
  for (float s : flat) EXPECT_LT(s, 1e-9f);  // exactly planar neighbourhoods
  EXPECT_TRUE(remove_overlap_curvature(plane.points).overlap.empty());

  // An isotropic blob: s near its maximum 1/3, never above.
  PointCloud blob;
  for (int i = 0; i < 4000; ++i) blob.points.emplace_back(rng.normal(), rng.normal(), rng.normal());
  const auto round = point_curvature(blob.points, 20, false, "test");
  std::vector<float> sorted = round;
  std::nth_element(sorted.begin(), sorted.begin() + 2000, sorted.end());
  EXPECT_GT(sorted[2000], 0.15f);
  for (float s : round) EXPECT_LE(s, 1.0f / 3.0f + 1e-6f);
  const auto normalised = point_curvature(blob.points, 20, true, "test");
  for (std::size_t i = 0; i < round.size(); ++i) EXPECT_FLOAT_EQ(normalised[i], 3 * round[i]);

  // On the contact line a ball neighbourhood cuts discs and half-discs of
  // radius rho out of the planes; with E[x] = 4 rho / (3 pi) and E[x^2] =
  // rho^2 / 4 over a half-disc the covariance gives s exactly:
  //   L (two half-discs at 90 deg):       1/4, 1/8, 1/8 - (4/3pi)^2 / 2   s = 0.0852
  //   T (disc + half-disc, weights 2:1):  1/4, 1/6, 1/12 - (4/9pi)^2      s = 0.1319
  //   X (two discs):                      1/4, 1/8, 1/8                   s = 1/4
  // Normalised (x 3): 0.256, 0.396, 0.75 -- III-C's overlap points "lie in
  // [0.4, 0.6]", and its 0.3 keeps a fold and removes a leaf resting on or
  // crossing another.
  const double m = 4.0 / (3.0 * kPi);
  const double vx = 0.125 - 0.25 * m * m, cxz = -0.25 * m * m;  // L: var x = var z, cov(x, z)
  const double s_l = (vx + cxz) / (0.25 + 2 * vx);
  const double vz = 1.0 / 12.0 - m * m / 9.0;
  const double s_t = vz / (0.25 + 1.0 / 6.0 + vz);
  EXPECT_NEAR(s_l, 0.0852, 1e-4);
  EXPECT_NEAR(s_t, 0.1319, 1e-4);
  const int k = 700;  // a ball of ~6 mm over 0.5 mm steps: discs to ~1 %
  for (const auto& [half, cross, expected] :
       {std::tuple{true, false, s_l}, std::tuple{false, false, s_t}, std::tuple{false, true, 0.25}}) {
    const PointCloud c = junction(half, cross);
    const std::size_t o = origin_index(c);
    ASSERT_LT(o, c.size());
    const auto s = point_curvature(c.points, k, false, "test");
    EXPECT_NEAR(s[o], expected, 0.01) << half << cross;
    const OverlapCurvatureResult r = remove_overlap_curvature(c.points);
    const bool removed = std::binary_search(r.overlap.begin(), r.overlap.end(), o);
    EXPECT_EQ(removed, !half) << half << cross;  // the fold stays, T and X go
    // Far from the line every neighbourhood is planar: kept.
    for (auto i : r.overlap) EXPECT_LT(std::min(std::abs(c.points[i].x()), std::abs(c.points[i].z())), 0.003) << i;
  }
}

TEST(StageOverlapCurvature, ErrorsNameTheStageAndTheValue) {
  std::vector<Vec3> few(10, Vec3::Zero());
  for (int i = 0; i < 10; ++i) few[i] = Vec3(i, i * i, 0);
  EXPECT_EQ(message_of([&] { (void)remove_overlap_curvature(few); }),
            "seg.overlap_curvature: k = 20 neighbours need at least 20 points, got 10");
  OverlapCurvatureOptions o;
  o.threshold = 1.5;
  EXPECT_EQ(message_of([&] { (void)remove_overlap_curvature(few, o); }),
            "seg.overlap_curvature: threshold must lie in (0, 1], got 1.5");
  o = {};
  o.neighbours = 2;
  EXPECT_EQ(message_of([&] { (void)remove_overlap_curvature(few, o); }),
            "seg.overlap_curvature: neighbours (k) must lie in [3, 1000], got 2");
  RegionGrowingOptions g;
  EXPECT_EQ(message_of([&] { (void)grow_leaf_regions(few, g); }),
            "seg.region_growing: 30 neighbours need at least 30 points, got 10");
  g.smoothness_deg = 0;
  EXPECT_EQ(message_of([&] { (void)grow_leaf_regions(few, g); }),
            "seg.region_growing: smoothness_deg must lie in (0, 90], got 0");
  g = {};
  g.curvature_threshold = -1;
  EXPECT_EQ(message_of([&] { (void)grow_leaf_regions(few, g); }),
            "seg.region_growing: curvature_threshold must lie in (0, 1], got -1");
}

TEST(StageRegionGrowing, TwoTouchingLeavesGiveTwoLeaves) {
  for (double angle : {40.0, 60.0, 90.0}) {
    const PointCloud c = touching_leaves(4, angle);
    Sample s;
    s.cloud = c;
    const auto& reg = builtin_stages();
    const StageReport ov = apply_stage(reg.get("seg.overlap_curvature"), s, {});
    ASSERT_TRUE(s.parts.count(kPartOverlap));
    const PointCloud& overlap = s.parts.at(kPartOverlap);
    // The removed points lie along the contact line x = 0.07, z = 0.
    std::size_t on_line = 0;
    for (const auto& p : overlap.points) on_line += std::hypot(p.x() - 0.07, p.z()) < 0.006;
    std::printf("angle %.0f: %zu overlap points, %zu on the contact line\n", angle, overlap.size(), on_line);
    ASSERT_FALSE(overlap.empty());
    EXPECT_GT(static_cast<double>(on_line) / static_cast<double>(overlap.size()), 0.9);
    (void)ov;
    const StageReport rg = apply_stage(reg.get("seg.region_growing"), s, {});
    EXPECT_EQ(s.cloud.size(), c.size());  // the canopy again
    EXPECT_FALSE(s.parts.count(kPartOverlap));
    const LeafScore sc = score_leaves(s, c);
    std::printf("angle %.0f: %d predicted, %d of %d found, mean IoU %.4f\n", angle, sc.predicted, sc.found,
                sc.true_leaves, sc.mean_iou);
    EXPECT_EQ(sc.predicted, 2) << angle;
    EXPECT_EQ(sc.found, 2) << angle;
    EXPECT_GT(sc.mean_iou, 0.96) << angle;  // measured 0.973, 0.988, 0.991
    // Largest first: leaf 1 (0.12 m long) is leaf_001.
    ASSERT_TRUE(s.parts.count("leaf_001"));
    std::size_t ones = 0;
    for (int l : s.parts.at("leaf_001").labels) ones += l == organ::leaf(1);
    EXPECT_GT(static_cast<double>(ones) / static_cast<double>(s.parts.at("leaf_001").size()), 0.95);
    (void)rg;
  }
}

TEST(StageRegionGrowing, AssignRadiusZeroDropsOverlapAsThePaper) {
  const PointCloud c = touching_leaves(8, 60.0);
  Sample s;
  s.cloud = c;
  const auto& reg = builtin_stages();
  (void)apply_stage(reg.get("seg.overlap_curvature"), s, {});
  const std::size_t overlap = s.parts.at(kPartOverlap).size(), kept = s.cloud.size();
  StageCall call;
  call.settings["assign_radius"] = "0";
  const StageReport r = apply_stage(reg.get("seg.region_growing"), s, call);
  EXPECT_EQ(s.cloud.size(), kept);  // the overlap-free canopy
  ASSERT_TRUE(s.parts.count(kPartOverlap));
  EXPECT_EQ(s.parts.at(kPartOverlap).size(), overlap);
  std::size_t in_leaves = 0;
  for (const auto& [name, part] : s.parts)
    if (is_leaf_part(name)) in_leaves += part.size();
  const std::size_t unsegmented = s.parts.count(kPartUnsegmented) ? s.parts.at(kPartUnsegmented).size() : 0;
  EXPECT_EQ(in_leaves + unsegmented, kept);
  EXPECT_DOUBLE_EQ(r.values.at("assigned_points"), 0.0);
  EXPECT_DOUBLE_EQ(r.values.at("leaves"), 2.0);
}

TEST(StageRegionGrowing, OursAgreesWithPcl) {
  const PointCloud c = touching_leaves(6, 40.0);
  const OverlapCurvatureResult ov = remove_overlap_curvature(c.points);
  const PointCloud kept = c.subset(ov.kept);
  const LeafRegions ours = grow_leaf_regions(kept.points);
  const LeafRegions pcl = grow_leaf_regions_pcl(kept.points);
  ASSERT_EQ(ours.regions.size(), pcl.regions.size());
  for (std::size_t r = 0; r < ours.regions.size(); ++r) {
    std::vector<std::size_t> common;
    std::set_intersection(ours.regions[r].begin(), ours.regions[r].end(), pcl.regions[r].begin(),
                          pcl.regions[r].end(), std::back_inserter(common));
    const double iou = static_cast<double>(common.size()) /
                       static_cast<double>(ours.regions[r].size() + pcl.regions[r].size() - common.size());
    EXPECT_GT(iou, 0.98) << r;
  }
}

TEST(StageRegionGrowing, SyntheticMarantaChain) {
  const PointCloud& plant = tb::test::maranta_plant();
  for (const char* threshold : {"0.03", "0.09"}) {
    Sample s;
    s.cloud = plant;
    s.species = "maranta_arundinacea";
    run_chain(s, {{"threshold", threshold}});
    const LeafScore sc = score_leaves(s, plant);
    const PointScore ps = score_points(
        s, plant, [](int l) { return l == organ::stem || l == organ::petiole; }, organ::is_leaf);
    std::printf("maranta-mvs chain, DoN threshold %s: %d predicted leaves, %d of %d found (IoU %.3f); leaf P %.3f R "
                "%.3f, stem P %.3f R %.3f\n",
                threshold, sc.predicted, sc.found, sc.true_leaves, sc.mean_iou, ps.leaf_precision, ps.leaf_recall,
                ps.stem_precision, ps.stem_recall);
    EXPECT_EQ(sc.true_leaves, 23);
    EXPECT_GT(ps.leaf_precision, 0.95) << threshold;
    EXPECT_GT(ps.stem_recall, 0.85) << threshold;
    if (std::string(threshold) == "0.09") {
      EXPECT_GE(sc.found, 12);
      EXPECT_GT(ps.leaf_recall, 0.85);
      EXPECT_GT(ps.stem_precision, 0.5);
    }
  }
}

TEST(StageRegionGrowing, RealMaizeChain) {
  const auto& scans = tb::test::real_maize();
  if (scans.empty()) GTEST_SKIP() << "maize-polycam-leafarea not found under " << tb::test::data_root();
  for (const auto& [name, c] : scans)
    for (const char* threshold : {"0.03", "0.09", "0.2"}) {
      Sample s;
      s.cloud = c;
      std::string error;
      try {
        run_chain(s, {{"threshold", threshold}});
      } catch (const Error& e) {
        error = e.what();
      }
      const LeafScore sc = score_leaves(s, c);
      const PointScore ps = score_points(s, c, [](int l) { return l == 1; }, [](int l) { return l >= 2; });
      std::printf("%s chain, DoN threshold %s: %d predicted leaves, %d of %d found (IoU %.3f); leaf P %.3f R %.3f, "
                  "stem P %.3f R %.3f %s\n",
                  name.c_str(), threshold, sc.predicted, sc.found, sc.true_leaves, sc.mean_iou, ps.leaf_precision,
                  ps.leaf_recall, ps.stem_precision, ps.stem_recall, error.c_str());
      // Measured (2 mm-scale Polycam clouds of 5.5-9k points, spacing 4-5
      // mm): at the paper's 0.03 the DoN leaves no cluster of 200 points,
      // so the canopy is empty and the overlap stage refuses it; at 0.09
      // the predicted leaf points are all leaf (precision 1.000) but the
      // sparse, narrow blades give at most 1 leaf of 5-7 at IoU >= 0.5.
      if (std::string(threshold) == "0.03") {
        EXPECT_NE(error.find("got 0"), std::string::npos) << name;
      } else {
        EXPECT_TRUE(error.empty()) << name << ": " << error;
        EXPECT_GT(ps.leaf_precision, 0.95) << name;
        EXPECT_GT(ps.leaf_recall, 0.15) << name;
      }
    }
}

TEST(StageRegionGrowingSweep, DISABLED_Print) {
  const auto& reg = builtin_stages();
  const auto sweep = [&](const char* name, const Sample& base, const PointCloud& truth) {
    for (const char* nb : {"10", "30"})
      for (const char* ang : {"3", "5", "10"})
        for (const char* cu : {"0.01", "0.02", "0.05"}) {
          Sample s = base;
          StageCall c;
          c.settings = {{"neighbours", nb}, {"smoothness_deg", ang}, {"curvature_threshold", cu}};
          (void)apply_stage(reg.get("seg.region_growing"), s, c);
          const LeafScore sc = score_leaves(s, truth);
          std::printf("%s nb=%s ang=%s curv=%s: %d predicted, %d of %d found (IoU %.3f)\n", name, nb, ang, cu,
                      sc.predicted, sc.found, sc.true_leaves, sc.mean_iou);
        }
  };
  for (double angle : {40.0, 60.0, 90.0}) {
    const PointCloud c = touching_leaves(4, angle);
    Sample s;
    s.cloud = c;
    (void)apply_stage(reg.get("seg.overlap_curvature"), s, {});
    sweep("touch40", s, c);
  }
  for (const char* t : {"0.09"}) {
    if (!std::getenv("SWEEP_MARANTA")) break;
    const PointCloud& plant = tb::test::maranta_plant();
    Sample s;
    s.cloud = plant;
    StageCall a;
    a.settings["threshold"] = t;
    (void)apply_stage(reg.get("seg.stem_don"), s, a);
    const auto rep = apply_stage(reg.get("seg.overlap_curvature"), s, {});
    std::printf("maranta t=%s: canopy %zu, overlap %g\n", t, s.cloud.size(), rep.values.at("overlap_points"));
    sweep("maranta", s, plant);
  }
}
