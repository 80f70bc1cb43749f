#include "methods/stage/filter/colour.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/sample.hpp"

namespace tb {
namespace {

constexpr const char* kId = "filter.colour";

}  // namespace

const OptionTable<ColourFilterOptions>& ColourFilterOptions::table() {
  using O = ColourFilterOptions;
  static const auto t =
      OptionTable<O>()
          .option("white_min", &O::white_min, Range::closed(0, 256), "level",
                  "near white: min(R, G, B) at or above this is removed; 256 = none",
                  "ours: mvs-ornamentals II-D prints no threshold; bright and grey (chroma <= 35), a leaf green stays "
                  "up to 4.4x its brightness")
          .option("black_max", &O::black_max, Range::closed(-1, 255), "level",
                  "near black: max(R, G, B) at or below this is removed; -1 = none",
                  "ours: mvs-ornamentals II-D prints no threshold; 12 % of full scale, a leaf green stays down to "
                  "0.22x its brightness");
  return t;
}

bool is_near_white(const Rgb& c, const ColourFilterOptions& o) noexcept {
  return std::min({c.r, c.g, c.b}) >= o.white_min;
}

bool is_near_black(const Rgb& c, const ColourFilterOptions& o) noexcept {
  return std::max({c.r, c.g, c.b}) <= o.black_max;
}

FilterSplit colour_filter(const PointCloud& cloud, const ColourFilterOptions& o) {
  ColourFilterOptions::table().check(o);
  if (!cloud.has_colors())
    fail(fmt::format("the cloud has no colours ({} points); near white / near black needs RGB", cloud.size()));
  if (cloud.colors.size() != cloud.size())
    fail(fmt::format("the cloud needs one colour per point, got {} colours for {} points", cloud.colors.size(),
                     cloud.size()));
  FilterSplit s;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Rgb& c = cloud.colors[i];
    (is_near_white(c, o) || is_near_black(c, o) ? s.removed : s.kept).push_back(i);
  }
  return s;
}

Stage filter_colour_stage() {
  return make_stage<ColourFilterOptions>(
      {.id = kId,
       .citation = {"mvs-ornamentals", "II-D (colour filter: near bright white or pure black removed)"},
       .summary = "removes near-white (min RGB >= white_min) and near-black (max RGB <= black_max) points to part "
                  "colour_removed"},
      [](Sample& sample, const ColourFilterOptions& o, StageReport& report) {
        sample.cloud.validate(kId);
        const FilterSplit split = colour_filter(sample.cloud, o);
        std::size_t white = 0;
        for (auto i : split.removed) white += is_near_white(sample.cloud.colors[i], o);
        report.values["white_points"] = static_cast<double>(white);
        report.values["black_points"] = static_cast<double>(split.removed.size() - white);
        report_split(kId, split, kPartColourRemoved, report);
        apply_split(sample, split, kPartColourRemoved);
      });
}

}  // namespace tb
