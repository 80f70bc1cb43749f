// The key points of eggplant-lw 2.2 (methods/common/key_points.hpp) as the
// length methods use them: on a cordate eggplant leaf the automatic length
// start is a basal lobe, not the petiole junction, and every length method
// measures from there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "core/random.hpp"
#include "methods/lw/chord.hpp"
#include "methods/lw/cross_section.hpp"
#include "methods/lw/cutting_plane.hpp"
#include "support/leaf_samples.hpp"
#include "synthetic/leaf_crops.hpp"

using namespace tb;

namespace {

Sample eggplant_leaf(std::uint64_t seed) {
  Rng rng(seed);
  LeafSpec spec = random_leaf_spec(Crop::Eggplant, rng);
  spec.petiole.reset();  // eggplant-lw 2.1: "the petiole was removed manually"
  const LeafModel m = build_leaf(spec);
  return test::sample_leaf_model(m, static_cast<std::size_t>(m.truth.at(Trait::LeafArea) * 1e6), 0.0, seed);
}

}  // namespace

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
