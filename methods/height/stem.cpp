#include "methods/height/stem.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <utility>

#include "core/error.hpp"
#include "methods/common/plant_organs.hpp"
#include "methods/common/vertical.hpp"
#include "methods/stage.hpp"

namespace tb {
namespace {
constexpr const char* kId = "height.stem";
}

const OptionTable<StemHeightOptions>& StemHeightOptions::table() {
  using O = StemHeightOptions;
  static const auto t = OptionTable<O>()
                            .flag("use_labels", &O::use_labels,
                                  "without leaf parts, take the leaves from the cloud's true organ labels",
                                  "ours: measures apart from the segmentation (synthetic samples)")
                            .flag("base_from_stem", &O::base_from_stem,
                                  "stem base y0 = lowest point of the stem part, not of the plant cloud",
                                  "ours (corn-tof 2.4.1 takes the bottom-most point of the cloud)");
  return t;
}

StemHeightResult height_stem(const std::vector<std::span<const Vec3>>& leaves, std::span<const Vec3> base) {
  if (leaves.size() < 2)
    fail(fmt::format("needs at least 2 leaves (the second from the top), got {}", leaves.size()));
  if (base.empty()) fail("no points for the stem base");
  std::vector<std::pair<double, std::size_t>> bottoms;
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    if (leaves[i].empty()) fail(fmt::format("leaf {} has no points", i + 1));
    bottoms.emplace_back(lowest_z(leaves[i]), i);
  }
  std::sort(bottoms.begin(), bottoms.end());  // MINIMUM-Y ascending
  StemHeightResult r;
  r.leaves = leaves.size();
  r.leaf = bottoms[bottoms.size() - 2].second;
  r.leaf_bottom_z = bottoms[bottoms.size() - 2].first;
  r.base_z = lowest_z(base);
  r.height = r.leaf_bottom_z - r.base_z;
  if (!std::isfinite(r.height)) fail(fmt::format("the height is not finite ({})", r.height));
  return r;
}

Method height_stem_method() {
  return make_method<StemHeightOptions>(
      {.id = kId,
       .level = Level::Plant,
       .traits = {Trait::StemHeight},
       .citation = {"corn-tof", "2.4.1"},
       .summary = "lowest point of the second leaf from the top minus the stem base (bottom-most plant point)"},
      [](const Sample& sample, const StemHeightOptions& o) {
        require_z_up(sample.frame, "z up");
        const PlantOrgans organs = plant_organs(sample, o.use_labels, kId);
        std::vector<std::span<const Vec3>> leaves;
        for (const auto& l : organs.leaves) leaves.emplace_back(l.points);
        if (o.base_from_stem && organs.stem.empty())
          fail(fmt::format("base_from_stem=true but the sample has no '{}' points", kPartStem));
        const auto& base = o.base_from_stem ? organs.stem.points : sample.cloud.points;
        const StemHeightResult r = height_stem(leaves, base);
        Measurement out;
        out.values[Trait::StemHeight] = r.height;
        out.details["leaves"] = static_cast<double>(r.leaves);
        out.details["leaf"] = static_cast<double>(r.leaf + 1);  // the second from the top, 1-based
        out.details["leaf_bottom_z_m"] = r.leaf_bottom_z;
        out.details["base_z_m"] = r.base_z;
        out.notes.push_back(fmt::format("leaves from the {}; base from the {}",
                                        organs.from_labels ? "true labels" : "leaf parts",
                                        o.base_from_stem ? "stem part" : "plant cloud"));
        return out;
      });
}

}  // namespace tb
