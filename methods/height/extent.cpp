#include "methods/height/extent.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "methods/common/line.hpp"
#include "methods/common/vertical.hpp"
#include "methods/stage.hpp"

namespace tb {
namespace {
constexpr const char* kId = "height.extent";
}

const OptionTable<HeightExtentOptions>& HeightExtentOptions::table() {
  using O = HeightExtentOptions;
  static const auto t =
      OptionTable<O>()
          .flag("use_stem", &O::use_stem, "stalk direction from the stem part when the sample has one", "ours")
          .flag("with_stem", &O::with_stem,
                "the plant is the cloud and the stem part (a stem segmentation takes the stem out of the cloud)",
                "ours")
          .option("lower_height", &O::lower_height, Range::closed(0.0, 100.0), "m",
                  "> 0: else PCA of the plant points this close to the lowest point; 0: the sample's z",
                  "ours: on synthetic maize the lower plant is mostly leaf")
          .option("cut_height", &O::cut_height, Range::closed(0.0, 100.0), "m",
                  "points this close to the bottom along the stalk are the pot and dropped; 0 = none",
                  "ours (corn-kinect: pot removed 'based on the z-axis information')");
  return t;
}

HeightExtentResult height_extent(std::span<const Vec3> plant, std::span<const Vec3> axis_points,
                                 const HeightExtentOptions& o) {
  HeightExtentOptions::table().check(o);
  if (plant.empty()) fail("the plant cloud is empty");
  Line3 stalk;  // empty axis_points: z
  if (!axis_points.empty()) {
    if (axis_points.size() < 3)
      fail(fmt::format("{} points for the stalk direction, PCA needs 3", axis_points.size()));
    stalk = pca_line(axis_points, Vec3::UnitZ(), kId);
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
  if (r.kept == 0) fail(fmt::format("no point above cut_height = {} m", o.cut_height));
  r.height = hi - kept_lo;
  return r;
}

Method height_extent_method() {
  return make_method<HeightExtentOptions>(
      {.id = kId,
       .level = Level::Plant,
       .traits = {Trait::HeightExtent},
       .citation = {"corn-kinect", "Height measurement of corn, Fig. 10"},
       .summary = "stalk direction by PCA (stem part or lower plant), pot cut, extent of the plant along it"},
      [](const Sample& sample, const HeightExtentOptions& o) {
        require_z_up(sample.frame, "z up");
        const auto it = sample.parts.find(kPartStem);
        std::vector<Vec3> joined;
        if (o.with_stem && it != sample.parts.end() && !it->second.empty()) {
          joined = sample.cloud.points;
          joined.insert(joined.end(), it->second.points.begin(), it->second.points.end());
        }
        const std::span<const Vec3> plant = joined.empty() ? std::span<const Vec3>(sample.cloud.points) : joined;
        if (plant.empty()) fail("the plant cloud is empty");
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
        out.details["axis_points"] = static_cast<double>(axis_points.size());
        out.details["tilt_deg"] = r.tilt_deg;
        out.details["kept_points"] = static_cast<double>(r.kept);
        out.details["plant_points"] = static_cast<double>(plant.size());
        out.notes.push_back(fmt::format("stalk from the {}", stem ? "stem part"
                                                             : (axis_points.empty() ? "sample's z" : "lower plant")));
        return out;
      });
}

}  // namespace tb
