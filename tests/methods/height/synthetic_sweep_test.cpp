// The height methods on synthetic plants against their truth: maize of both
// corn presets (height.extent, height.stem), and lettuce-kinect scans
// through the HSI models and the pot cone (height.relative,
// height.absolute_soil, height.absolute_plant_bottom).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "methods/height/absolute_plant_bottom.hpp"
#include "methods/height/absolute_soil.hpp"
#include "methods/height/relative.hpp"
#include "methods/method.hpp"
#include "methods/stage.hpp"
#include "methods/stage/filter/hsi_plant.hpp"
#include "methods/stage/seg/pot_cone.hpp"
#include "support/corn_plants.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/scene.hpp"
#include "support/lettuce_scans.hpp"

using namespace tb;

namespace {

double measure(const char* id, const Sample& s, Settings settings = {}) {
  MethodCall call;
  call.settings = std::move(settings);
  const auto& m = builtin_methods().get(id);
  return m.measure(s, call).values.at(m.traits.front());
}

}  // namespace

// Synthetic maize, ideal sensor, plant points only (stem, leaves,
// petioles): height.extent from the lower plant against height_extent;
// height.stem from the true leaf labels against stem_height.
TEST(HeightCorn, SyntheticMaizeAgainstTruth) {
  for (const char* preset : {"corn-tof-v3", "corn-kinect"}) {
    for (int index = 0; index < 3; ++index) {
      const double density = std::string(preset) == "corn-kinect" ? 2e5 : 1e6;
      const auto& p = tb::test::corn_plant(preset, index, SensorKind::Ideal, density);
      Sample s;
      s.level = Level::Plant;
      s.cloud = p.plant;
      const double ext_true = p.sample.model.truth.at(Trait::HeightExtent);
      const double ext_z = measure("height.extent", s);
      const double ext_lower = measure("height.extent", s, {{"lower_height", "0.1"}});
      std::vector<std::size_t> stem;
      for (std::size_t i = 0; i < p.plant.size(); ++i)
        if (p.plant.labels[i] == organ::stem) stem.push_back(i);
      s.parts[kPartStem] = p.plant.subset(stem);
      const double ext = measure("height.extent", s);
      std::printf("[height corn] %s: extent along z %.4f m (%+.2f mm), along the lower plant's PCA %.4f m (%+.2f mm)\n",
                  p.sample.id.c_str(), ext_z, 1e3 * (ext_z - ext_true), ext_lower, 1e3 * (ext_lower - ext_true));
      // corn-kinect at 0.2 points per mm² misses the thin tips that make
      // the true top and bottom (measured -59 to -6 mm); corn-tof-v3 at 1 per
      // mm² within -1.3 mm.
      const double tol = std::string(preset) == "corn-kinect" ? 0.06 : 0.005;
      EXPECT_NEAR(ext_z, ext_true, tol * ext_true) << p.sample.id;
      s.parts.erase(kPartStem);
      const double sh = measure("height.stem", s, {{"use_labels", "true"}});
      const double sh_true = p.sample.model.truth.at(Trait::StemHeight);
      std::printf("[height corn] %s: extent along the stem part's PCA %.4f m (true %.4f, %+.2f mm); stem %.4f m (true %.4f, %+.1f mm)\n",
                  p.sample.id.c_str(), ext, ext_true, 1e3 * (ext - ext_true), sh, sh_true, 1e3 * (sh - sh_true));
      EXPECT_NEAR(ext, ext_true, tol * ext_true) << p.sample.id;
      // The lowest point of the second leaf from the top lies on the stem top
      // (its insertion) on these plants: measured within 1.3 mm.
      EXPECT_NEAR(sh, sh_true, 0.005) << p.sample.id;
    }
  }
}

// The paper's chain on raw synthetic scans (no denoising stage between):
// HSI plant / non-plant, pot cone, then eq. 8-9, against the truth
// (height_relative: pot bottom to the plant's top; height_absolute: stem
// base on the soil to the top).
TEST(HeightLettuce, SyntheticLettuceScansAgainstTruth) {
  for (int index : {0, 3, 6}) {  // day 28, 49, 70
    const auto& s = tb::test::lettuce_scan(index);
    const HsiSplit split = hsi_plant_split(s.scan);
    const PointCloud non_plant = s.scan.subset(split.non_plant), plant = s.scan.subset(split.plant);
    const PotSegmentation seg = segment_pot_cone(non_plant.points, plant.points);
    const PointCloud soil = non_plant.subset(seg.soil), in_pot = plant.subset(seg.in_pot_plant);
    const double true_rel = s.model.truth.at(Trait::HeightRelative);
    const double true_abs = s.model.truth.at(Trait::HeightAbsolute);
    const auto rel = height_relative(plant.points);
    const auto as = height_absolute_soil(plant.points, soil.points);
    const auto ap = height_absolute_plant_bottom(plant.points, in_pot.points);
    const double soil_z = s.model.pot->soil_height;
    std::printf("[height] %s: relative %.4f m (true %.4f, err %+.2f mm); absolute_soil %.4f (true %.4f, err %+.2f mm; "
                "soil mean z %.4f from %zu pts, true %.4f); absolute_plant_bottom %.4f (err %+.2f mm; bottom z %.4f "
                "from %zu in-pot pts)\n",
                s.id.c_str(), rel.height, true_rel, 1e3 * (rel.height - true_rel), as.height, true_abs,
                1e3 * (as.height - true_abs), as.reference_z, as.reference_points, soil_z, ap.height,
                1e3 * (ap.height - true_abs), ap.reference_z, ap.reference_points);
    // Measured (seed 1): relative -1.3 to -0.5 mm (the top is seen a
    // little below the true top); absolute_soil -4.1 to -1.9 mm, because
    // mixed pixels between leaf edges or the rim and the soil pass for soil
    // and lift its mean by 0.7-3.3 mm (most at day 70, where leaves hide the
    // soil); absolute_plant_bottom -3.8 to +1.0 mm (the in-pot bottom is a
    // stem or leaf point near the soil, or a mixed pixel below it).
    EXPECT_NEAR(rel.height, true_rel, 0.002) << s.id;
    EXPECT_NEAR(as.height, true_abs, 0.005) << s.id;
    EXPECT_GE(as.reference_z, soil_z - 0.0005) << s.id;
    EXPECT_NEAR(ap.height, true_abs, 0.005) << s.id;
  }
}
