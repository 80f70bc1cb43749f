#include "methods/stage/filter/box.hpp"

#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/sample.hpp"

namespace tb {
namespace {

constexpr const char* kId = "filter.box";

// The one constraint between the options. (The table's range check would
// refuse the infinite default bounds: a box is checked by this alone.)
void check_bounds(const BoxFilterOptions& o) {
  const auto bad = [](double lo, double hi) { return std::isnan(lo) || std::isnan(hi) || !(lo <= hi); };
  if (bad(o.x_min, o.x_max) || bad(o.y_min, o.y_max) || bad(o.z_min, o.z_max))
    fail(fmt::format("empty box: x in [{}, {}], y in [{}, {}], z in [{}, {}] m", o.x_min, o.x_max, o.y_min, o.y_max,
                     o.z_min, o.z_max));
}

}  // namespace

const OptionTable<BoxFilterOptions>& BoxFilterOptions::table() {
  using O = BoxFilterOptions;
  static const auto t = [] {
    const std::string src =
        "mvs-ornamentals II-D (a 0.5 m cube, placement not printed); default infinite = keep all (ours)";
    return OptionTable<O>()
        .option("x_min", &O::x_min, Range::any(), "m", "lowest x kept (closed)", src)
        .option("x_max", &O::x_max, Range::any(), "m", "highest x kept (closed)", src)
        .option("y_min", &O::y_min, Range::any(), "m", "lowest y kept (closed)", src)
        .option("y_max", &O::y_max, Range::any(), "m", "highest y kept (closed)", src)
        .option("z_min", &O::z_min, Range::any(), "m", "lowest z kept (closed)", src)
        .option("z_max", &O::z_max, Range::any(), "m", "highest z kept (closed)", src);
  }();
  return t;
}

FilterSplit box_filter(std::span<const Vec3> points, const BoxFilterOptions& o) {
  check_bounds(o);
  FilterSplit s;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    const bool inside = p.x() >= o.x_min && p.x() <= o.x_max && p.y() >= o.y_min && p.y() <= o.y_max &&
                        p.z() >= o.z_min && p.z() <= o.z_max;
    (inside ? s.kept : s.removed).push_back(i);
  }
  return s;
}

Stage filter_box_stage() {
  return make_stage<BoxFilterOptions>(
      {.id = kId,
       .citation = {"mvs-ornamentals", "II-D (spatial region filter, 0.5 m cube); corn-kinect (direct filtering)"},
       .summary = "pass-through box: keeps points with x, y, z in closed bounds (default: all); the rest to part "
                  "outside_box"},
      [](Sample& sample, const BoxFilterOptions& o, StageReport& report) {
        check_bounds(o);
        sample.cloud.validate(kId);
        const FilterSplit split = box_filter(sample.cloud.points, o);
        report_split(kId, split, kPartOutsideBox, report);
        apply_split(sample, split, kPartOutsideBox);
      });
}

}  // namespace tb
