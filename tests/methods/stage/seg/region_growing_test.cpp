// seg.region_growing (mvs-ornamentals II-F, III-C; corn-kinect's region
// growing): two touching leaves separated into two leaves matching the
// truth (after seg.overlap_curvature), our region growing against PCL's,
// errors, the stages' parts, and the whole chain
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
#include "methods/stage/seg/overlap_curvature.hpp"
#include "methods/stage/seg/region_growing.hpp"
#include "methods/stage/seg/stem_don.hpp"
#include "support/errors.hpp"
#include "support/shared_data.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"
#include "constructed_leaves.hpp"

using namespace tb;
using tb::test::message_of;
using tb::test::touching_leaves;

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

}  // namespace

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

TEST(StageRegionGrowing, ErrorsNameTheValue) {
  std::vector<Vec3> few(10, Vec3::Zero());
  for (int i = 0; i < 10; ++i) few[i] = Vec3(i, i * i, 0);
  RegionGrowingOptions g;
  EXPECT_EQ(message_of([&] { (void)grow_leaf_regions(few, g); }),
            "30 neighbours need at least 30 points, got 10");
  g.smoothness_deg = 0;
  EXPECT_EQ(message_of([&] { (void)grow_leaf_regions(few, g); }),
            "option smoothness_deg = 0 is outside its valid range (0, 90]");
  g = {};
  g.curvature_threshold = -1;
  EXPECT_EQ(message_of([&] { (void)grow_leaf_regions(few, g); }),
            "option curvature_threshold = -1 is outside its valid range (0, 1]");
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
