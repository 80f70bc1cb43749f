#include "methods/height/extent.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "methods/method.hpp"
#include "methods/stage.hpp"
#include "methods/common/ellipse.hpp"

namespace tb {
namespace {

constexpr const char* kStem = "height.stem";
constexpr const char* kExtent = "height.extent";

double lowest_z(std::span<const Vec3> pts) {
  double z = std::numeric_limits<double>::infinity();
  for (const auto& p : pts) z = std::min(z, p.z());
  return z;
}

void require_z_up(const Sample& s, const char* id) {
  if ((s.frame.up - Vec3::UnitZ()).norm() > 1e-9)
    fail(fmt::format("{}: needs z up; the sample's up is ({}, {}, {})", id, s.frame.up.x(), s.frame.up.y(),
                     s.frame.up.z()));
}

}  // namespace

StemHeightResult height_stem(const std::vector<std::span<const Vec3>>& leaves, std::span<const Vec3> base) {
  if (leaves.size() < 2)
    fail(fmt::format("{}: needs at least 2 leaves (the second from the top), got {}", kStem, leaves.size()));
  if (base.empty()) fail(fmt::format("{}: no points for the stem base", kStem));
  std::vector<std::pair<double, std::size_t>> bottoms;
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    if (leaves[i].empty()) fail(fmt::format("{}: leaf {} has no points", kStem, i + 1));
    bottoms.emplace_back(lowest_z(leaves[i]), i);
  }
  std::sort(bottoms.begin(), bottoms.end());  // MINIMUM-Y ascending
  StemHeightResult r;
  r.leaves = leaves.size();
  r.leaf = bottoms[bottoms.size() - 2].second;
  r.leaf_bottom_z = bottoms[bottoms.size() - 2].first;
  r.base_z = lowest_z(base);
  r.height = r.leaf_bottom_z - r.base_z;
  if (!std::isfinite(r.height)) fail(fmt::format("{}: the height is not finite ({})", kStem, r.height));
  return r;
}

HeightExtentResult height_extent(std::span<const Vec3> plant, std::span<const Vec3> axis_points,
                                 const HeightExtentOptions& o) {
  if (!(o.lower_height >= 0.0 && o.lower_height <= 100.0))
    fail(fmt::format("{}: lower_height must lie in [0, 100] m, got {}", kExtent, o.lower_height));
  if (!(o.cut_height >= 0.0 && o.cut_height <= 100.0))
    fail(fmt::format("{}: cut_height must lie in [0, 100] m, got {}", kExtent, o.cut_height));
  if (plant.empty()) fail(fmt::format("{}: the plant cloud is empty", kExtent));
  Line3 stalk;  // empty axis_points: z
  if (!axis_points.empty()) {
    if (axis_points.size() < 3)
      fail(fmt::format("{}: {} points for the stalk direction, PCA needs 3", kExtent, axis_points.size()));
    stalk = pca_line(axis_points, Vec3::UnitZ(), kExtent);
  }
  HeightExtentResult r;
  r.stalk = stalk.direction;
  r.tilt_deg = std::acos(std::clamp(stalk.direction.z(), -1.0, 1.0)) * 180.0 / std::numbers::pi;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : plant) lo = std::min(lo, p.dot(r.stalk));
  double kept_lo = std::numeric_limits<double>::infinity();
  for (const auto& p : plant) {
    const double t = p.dot(r.stalk);
    if (t - lo < o.cut_height) continue;  // the pot
    ++r.kept;
    kept_lo = std::min(kept_lo, t);
    hi = std::max(hi, t);
  }
  if (r.kept == 0) fail(fmt::format("{}: no point above cut_height = {} m", kExtent, o.cut_height));
  r.height = hi - kept_lo;
  return r;
}

namespace {

const OptionBinder<StemHeightOptions>& stem_binder() {
  static const OptionBinder<StemHeightOptions> b = [] {
    OptionBinder<StemHeightOptions> o;
    o.option("use_labels", &StemHeightOptions::use_labels, 0, 1, "",
             "without leaf parts, take the leaves from the cloud's true organ labels",
             "ours: measures apart from the segmentation (synthetic samples)");
    o.option("base_from_stem", &StemHeightOptions::base_from_stem, 0, 1, "",
             "stem base y0 = lowest point of the stem part, not of the plant cloud",
             "ours (corn-tof 2.4.1 takes the bottom-most point of the cloud)");
    return o;
  }();
  return b;
}

const OptionBinder<HeightExtentOptions>& extent_binder() {
  static const OptionBinder<HeightExtentOptions> b = [] {
    OptionBinder<HeightExtentOptions> o;
    o.option("use_stem", &HeightExtentOptions::use_stem, 0, 1, "",
             "stalk direction from the stem part when the sample has one", "ours");
    o.option("with_stem", &HeightExtentOptions::with_stem, 0, 1, "",
             "the plant is the cloud and the stem part (a stem segmentation takes the stem out of the cloud)",
             "ours");
    o.option("lower_height", &HeightExtentOptions::lower_height, 0.0, 100.0, "m",
             "> 0: else PCA of the plant points this close to the lowest point; 0: the sample's z",
             "ours: on synthetic maize the lower plant is mostly leaf");
    o.option("cut_height", &HeightExtentOptions::cut_height, 0.0, 100.0, "m",
             "points this close to the bottom along the stalk are the pot and dropped; 0 = none",
             "ours (corn-kinect: pot removed 'based on the z-axis information')");
    return o;
  }();
  return b;
}

}  // namespace

void register_height_corn(MethodCatalogue& registry) {
  {
    Method m;
    m.id = kStem;
    m.level = Level::Plant;
    m.traits = {Trait::StemHeight};
    m.citation = {"corn-tof", "2.4.1"};
    m.summary = "lowest point of the second leaf from the top minus the stem base (bottom-most plant point)";
    m.options = stem_binder().specs();
    m.measure = [](const Sample& sample, const MethodCall& call) {
      const auto o = stem_binder().apply(kStem, call.settings);
      require_z_up(sample, kStem);
      const PlantOrgans organs = plant_organs(sample, o.use_labels, kStem);
      std::vector<std::span<const Vec3>> leaves;
      for (const auto& l : organs.leaves) leaves.emplace_back(l.points);
      if (o.base_from_stem && organs.stem.empty())
        fail(fmt::format("{}: base_from_stem=true but the sample has no '{}' points", kStem, kPartStem));
      const auto& base = o.base_from_stem ? organs.stem.points : sample.cloud.points;
      const StemHeightResult r = height_stem(leaves, base);
      Measurement out;
      out.values[Trait::StemHeight] = r.height;
      out.notes.push_back(fmt::format("{} leaves ({}); second from the top: #{} bottom z {:.4f} m; base z {:.4f} m ({})",
                                      r.leaves, organs.from_labels ? "true labels" : "leaf parts", r.leaf + 1,
                                      r.leaf_bottom_z, r.base_z, o.base_from_stem ? "stem part" : "plant cloud"));
      return out;
    };
    registry.add(std::move(m));
  }
  {
    Method m;
    m.id = kExtent;
    m.level = Level::Plant;
    m.traits = {Trait::HeightExtent};
    m.citation = {"corn-kinect", "Height measurement of corn, Fig. 10"};
    m.summary = "stalk direction by PCA (stem part or lower plant), pot cut, extent of the plant along it";
    m.options = extent_binder().specs();
    m.measure = [](const Sample& sample, const MethodCall& call) {
      const auto o = extent_binder().apply(kExtent, call.settings);
      require_z_up(sample, kExtent);
      const auto it = sample.parts.find(kPartStem);
      std::vector<Vec3> joined;
      if (o.with_stem && it != sample.parts.end() && !it->second.empty()) {
        joined = sample.cloud.points;
        joined.insert(joined.end(), it->second.points.begin(), it->second.points.end());
      }
      const std::span<const Vec3> plant = joined.empty() ? std::span<const Vec3>(sample.cloud.points) : joined;
      if (plant.empty()) fail(fmt::format("{}: the plant cloud is empty", kExtent));
      std::vector<Vec3> lower;
      std::span<const Vec3> axis_points;
      const bool stem = o.use_stem && it != sample.parts.end() && it->second.size() >= 3;
      if (stem) {
        axis_points = it->second.points;
      } else if (o.lower_height > 0.0) {
        const double z0 = lowest_z(plant);
        for (const auto& p : plant)
          if (p.z() - z0 <= o.lower_height) lower.push_back(p);
        axis_points = lower;
      }
      const HeightExtentResult r = height_extent(plant, axis_points, o);
      Measurement out;
      out.values[Trait::HeightExtent] = r.height;
      out.notes.push_back(fmt::format("stalk from the {} ({} points), {:.2f} deg from z; {} of {} points above the cut",
                                      stem ? "stem part" : (axis_points.empty() ? "sample's z" : "lower plant"),
                                      axis_points.size(), r.tilt_deg, r.kept,
                                      plant.size()));
      return out;
    };
    registry.add(std::move(m));
  }
}

}  // namespace tb
