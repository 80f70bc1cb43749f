// seg.corn_leaf_cut (corn-tof 2.3.3, Alg. 2-3): a constructed plant of a
// stem and four ribbon leaves in one vertical plane, two along the stem and
// two merged into a V at its top, is cut into its four leaves (true labels
// travel with the points); Alg. 3's second pass hands the part of one top
// leaf that Alg. 2 gave the other back across the y-z view; errors;
// synthetic V3 maize scored by the true labels (leaves found, purity),
// measured and bounded loosely.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "methods/stage.hpp"
#include "methods/stage/seg/corn_leaf_cut.hpp"
#include "support/corn_plants.hpp"
#include "support/errors.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A ribbon in the x-z plane from `base`, direction at `elev` degrees above
// +x (180 - elev: toward -x), length `len`, width `w` (in the plane), on a
// 1 mm grid, a little thickness in y so the slices see it.
void ribbon(PointCloud& c, Vec3 base, double elev_deg, double len, double w, int label) {
  const Vec3 t(std::cos(elev_deg * kDeg), 0, std::sin(elev_deg * kDeg)), n(-t.z(), 0, t.x());
  for (double s = 0; s <= len; s += 0.001)
    for (double v = -0.5 * w; v <= 0.5 * w + 1e-12; v += 0.001) {
      c.points.push_back(base + s * t + v * n);
      c.labels.push_back(label);
    }
}

// A ribbon in the y-z plane (x = 0) from `base` at `elev` degrees above +y.
void ribbon_yz(PointCloud& c, Vec3 base, double elev_deg, double s0, double s1, double w, int label) {
  const Vec3 t(0, std::cos(elev_deg * kDeg), std::sin(elev_deg * kDeg)), n(0, -t.z(), t.y());
  for (double s = s0; s <= s1 + 1e-12; s += 0.001)
    for (double v = -0.5 * w; v <= 0.5 * w + 1e-12; v += 0.001) {
      c.points.push_back(base + s * t + v * n);
      c.labels.push_back(label);
    }
}

PointCloud constructed_plant() {
  PointCloud c;
  for (const auto& p : tb::test::elliptic_cylinder(0.005, 0.004, 0.0, {0, 0}, 0.0, 0.1, 0.0005, 200))
    c.points.push_back(p), c.labels.push_back(organ::stem);
  ribbon(c, Vec3(-0.006, 0, 0.03), 150, 0.10, 0.016, organ::leaf(1));  // up-left
  ribbon(c, Vec3(0.006, 0, 0.06), 30, 0.10, 0.016, organ::leaf(2));    // up-right
  ribbon(c, Vec3(0, 0, 0.1), 120, 0.14, 0.016, organ::leaf(3));        // the V at the top
  ribbon(c, Vec3(0, 0, 0.1), 60, 0.14, 0.016, organ::leaf(4));
  return c;
}

// Per predicted leaf: its majority true label and the share of it.
std::vector<std::pair<int, double>> majorities(const Sample& s) {
  std::vector<std::pair<int, double>> out;
  for (const auto& [name, part] : s.parts) {
    if (!is_leaf_part(name)) continue;
    std::map<int, std::size_t> count;
    for (int l : part.labels) ++count[l];
    auto best = std::max_element(count.begin(), count.end(), [](auto& a, auto& b) { return a.second < b.second; });
    out.emplace_back(best->first, static_cast<double>(best->second) / part.size());
  }
  return out;
}

}  // namespace

TEST(StageCornLeafCut, ConstructedPlantIsCutIntoItsFourLeaves) {
  Sample s;
  s.level = Level::Plant;
  s.cloud = constructed_plant();
  const auto report = apply_stage(builtin_stages().get("seg.corn_leaf_cut"), s, {});
  for (const auto& n : report.notes) std::printf("[corn_leaf_cut] %s\n", n.c_str());
  const auto m = majorities(s);
  ASSERT_EQ(m.size(), 4u);
  // Numbered from the bottom by the lowest point; the two top leaves share
  // theirs (both leave the stem top), so their order is open.
  EXPECT_EQ(m[0].first, organ::leaf(1));
  EXPECT_EQ(m[1].first, organ::leaf(2));
  EXPECT_EQ(std::min(m[2].first, m[3].first), organ::leaf(3));
  EXPECT_EQ(std::max(m[2].first, m[3].first), organ::leaf(4));
  for (std::size_t k = 0; k < 4; ++k) EXPECT_GT(m[k].second, 0.97) << k;
  EXPECT_GE(report.values.at("cuts"), 1.0);
  // Leaf recall: each true leaf's points mostly land in its predicted leaf.
  std::map<int, std::size_t> total;
  for (int l : s.cloud.labels) ++total[l];
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& part = s.parts.at(leaf_part_name(static_cast<int>(k) + 1));
    std::size_t hit = 0;
    for (int l : part.labels) hit += l == m[k].first;
    EXPECT_GT(static_cast<double>(hit) / total[m[k].first], 0.9) << k;
  }
  const auto& stem = s.parts.at(kPartStem);
  std::size_t stem_hit = 0;
  for (int l : stem.labels) stem_hit += l == organ::stem;
  EXPECT_GT(static_cast<double>(stem_hit) / stem.size(), 0.9);
  EXPECT_GT(static_cast<double>(stem_hit) / total[organ::stem], 0.9);
}

// Alg. 3 on its own: seen along the widest direction (x) the two top leaves
// overlap, and Alg. 2 gave leaf A the first 6 cm of leaf B. Across it (the
// y-z view) A's cloud is a V with an upward concavity at the stem top: the
// cut from the concavity to the stem top leaves B's stub as the piece nearer
// the stem top, which moves to B; B's own cloud is one straight ribbon with
// no concavity, so the reverse pass moves nothing.
TEST(StageCornLeafCut, SecondPassHandsTheOtherLeafsStubBack) {
  PointCloud c;
  const Vec3 top(0, 0, 0.1);
  // The leaves start 1 cm from the stem top: the stage gives the points
  // within 1.5 e3 of the centre line to the stem.
  ribbon_yz(c, top, 60, 0.01, 0.14, 0.016, organ::leaf(1));    // A, up and toward +y
  ribbon_yz(c, top, 120, 0.01, 0.059, 0.016, organ::leaf(2));  // B's stub, in A's cloud
  const std::size_t n_a = c.size();
  ribbon_yz(c, top, 120, 0.06, 0.14, 0.016, organ::leaf(2));  // the rest of B
  std::vector<std::size_t> a, b;
  for (std::size_t i = 0; i < c.size(); ++i) (i < n_a ? a : b).push_back(i);
  std::size_t stub = 0;
  for (auto i : a) stub += c.labels[i] == organ::leaf(2);
  const std::size_t moved = corn_leaf_second_pass(c.points, a, b, Vec3::UnitY(), top);
  std::printf("[corn_leaf_cut] second pass: %zu of %zu stub points moved\n", moved, stub);
  const auto share = [&](const std::vector<std::size_t>& idx, int label) {
    std::size_t hit = 0;
    for (auto i : idx) hit += c.labels[i] == label;
    return static_cast<double>(hit) / static_cast<double>(idx.size());
  };
  // Stub points on the 3 px cut line stay with A; A's points that moved are
  // those where the two arms overlap, within 2 cm of the stem top (the
  // inner corner of the V lies 1.6 cm above it).
  EXPECT_GT(share(a, organ::leaf(1)), 0.99);
  EXPECT_GT(share(b, organ::leaf(2)), 0.99);
  for (auto i : b) {
    if (c.labels[i] == organ::leaf(1)) {
      EXPECT_LT((c.points[i] - top).norm(), 0.02) << i;
    }
  }
  EXPECT_GT(static_cast<double>(moved), 0.9 * static_cast<double>(stub));
  EXPECT_TRUE(std::is_sorted(b.begin(), b.end()));
  EXPECT_EQ(a.size() + b.size(), c.size());
  EXPECT_EQ(corn_leaf_second_pass(c.points, b, a, Vec3::UnitY(), top), 0u);
}

// The stage with and without the second pass on the constructed plant: its
// leaves lie in one vertical plane, so the y-z views are edge-on lines with
// no concavity and Alg. 3 changes nothing.
TEST(StageCornLeafCut, SecondPassLeavesAPlanarPlantAlone) {
  const PointCloud c = constructed_plant();
  CornLeafCutOptions off;
  off.second_pass = false;
  const auto with = corn_leaf_cut(c.points), without = corn_leaf_cut(c.points, off);
  EXPECT_EQ(with.moved_points, 0u);
  EXPECT_EQ(with.leaves, without.leaves);
}

TEST(StageCornLeafCut, Errors) {
  Sample s;
  s.cloud.points = {Vec3::Zero(), Vec3::UnitX()};
  const auto& stage = builtin_stages().get("seg.corn_leaf_cut");
  EXPECT_EQ(message_of([&] { (void)apply_stage(stage, s, {}); }), "seg.corn_leaf_cut: need at least 5 plant points, got 2");
  CornLeafCutOptions o;
  o.cut_thickness = 0;
  EXPECT_EQ(message_of([&] { (void)corn_leaf_cut(constructed_plant().points, o); }),
            "option cut_thickness = 0 is outside its valid range [1, 100]");
  StageCall call;
  call.settings = {{"pixel", "2"}};
  EXPECT_NE(message_of([&] { (void)apply_stage(stage, s, call); }).find("pixel"), std::string::npos);
}

// Synthetic V3 maize (ideal sensor, plant points only): leaves found (a
// true leaf counts as found when it is the majority of some predicted leaf
// holding at least half of its points), measured and bounded loosely.
TEST(StageCornLeafCut, SyntheticCornTofPlants) {
  int found = 0, total = 0;
  for (int index = 0; index < 3; ++index) {
    const auto& p = tb::test::corn_plant("corn-tof-v3", index, SensorKind::Ideal, 1e6);
    Sample s;
    s.level = Level::Plant;
    s.cloud = p.plant;
    CornLeafCutOptions o;
    const auto cut = corn_leaf_cut(s.cloud.points, o);
    std::map<int, std::size_t> size;
    for (int l : s.cloud.labels) ++size[l];
    int here = 0;
    for (const auto& leaf : cut.leaves) {
      std::map<int, std::size_t> count;
      for (auto i : leaf) ++count[s.cloud.labels[i]];
      auto best = std::max_element(count.begin(), count.end(), [](auto& a, auto& b) { return a.second < b.second; });
      if (organ::is_leaf(best->first) && 2 * best->second >= size[best->first]) ++here;
    }
    const int n = static_cast<int>(p.sample.model.leaves.size());
    std::printf("[corn_leaf_cut] %s: %zu predicted leaves, %d of %d true leaves found; %zu components, %zu cuts, %zu "
                "points moved by the second pass, %zu stem points, %zu unassigned of %zu\n",
                p.sample.id.c_str(), cut.leaves.size(), here, n, cut.components, cut.cuts, cut.moved_points,
                cut.stem.size(), cut.unassigned, s.cloud.size());
    found += here;
    total += n;
  }
  // Measured (seed 1): 8 of 15 true leaves found. The side view sees the
  // blades of the clean ideal scan nearly edge-on in places: thinner than
  // the 4 mm the opening (d3 = 20 px) keeps, so a third of the points fall
  // off every leaf pixel (8465 of 27166 unassigned on plant 1), leaves
  // break into pieces or vanish, and no clump is left to cut.
  std::printf("[corn_leaf_cut] corn-tof-v3 ideal: %d of %d true leaves found\n", found, total);
  EXPECT_GE(found, total / 3);
}

// The paper's sensor: the corn-tof-v3 preset's SR4000 turntable scan (72
// views), plant points by their true labels (the pot removal is another
// stage's). Measured, bounded loosely.
TEST(StageCornLeafCut, SyntheticCornTofSr4000Scans) {
  int found = 0, total = 0;
  for (int index = 0; index < 3; ++index) {
    const auto& p = tb::test::corn_plant("corn-tof-v3", index, SensorKind::Sr4000, 1e6);
    const auto cut = corn_leaf_cut(p.plant.points);
    std::map<int, std::size_t> size;
    for (int l : p.plant.labels) ++size[l];
    int here = 0;
    for (const auto& leaf : cut.leaves) {
      std::map<int, std::size_t> count;
      for (auto i : leaf) ++count[p.plant.labels[i]];
      auto best = std::max_element(count.begin(), count.end(), [](auto& a, auto& b) { return a.second < b.second; });
      if (organ::is_leaf(best->first) && 2 * best->second >= size[best->first]) ++here;
    }
    const int n = static_cast<int>(p.sample.model.leaves.size());
    std::printf("[corn_leaf_cut] %s SR4000: %zu predicted leaves, %d of %d true leaves found; %zu components, %zu "
                "cuts, %zu points moved by the second pass, %zu stem points, %zu unassigned of %zu\n",
                p.sample.id.c_str(), cut.leaves.size(), here, n, cut.components, cut.cuts, cut.moved_points,
                cut.stem.size(), cut.unassigned, p.plant.size());
    found += here;
    total += n;
  }
  // Measured (seed 1): 11 of 15 true leaves found, but 10-16 predicted
  // leaves per plant: ToF noise thickens the edge-on blades enough to
  // survive the opening, yet leaves still break into several components
  // and the top clump shows no upward concavity deep enough to cut (0 cuts).
  std::printf("[corn_leaf_cut] corn-tof-v3 SR4000: %d of %d true leaves found\n", found, total);
  EXPECT_GE(found, 1);
}
