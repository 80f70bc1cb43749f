#include "methods/common/stem_axis.hpp"

#include <cmath>
#include <fmt/format.h>
#include <vector>

#include "core/error.hpp"
#include "methods/stage.hpp"

namespace tb {

const OptionTable<StemAxisOptions>& StemAxisOptions::table() {
  using O = StemAxisOptions;
  static const auto t =
      OptionTable<O>()
          .option("stem_window", &O::stem_window, Range::closed(0.0, 10.0), "m",
                  "stem axis from the stem points this far along it from the leaf's junction; 0 = all stem points",
                  "ours: used only without the centre line")
          .flag("centre_line", &O::centre_line,
                "the stem axis is the slice-ellipse centre line L (part stem_axis) when the sample has it",
                "corn-tof 2.4.3");
  return t;
}

std::size_t leaf_junction(std::span<const Vec3> leaf, const Line3& axis) { return nearest_to_line(leaf, axis); }

Line3 stem_axis_near_leaf(std::span<const Vec3> stem, std::span<const Vec3> leaf, double window, const Vec3& up,
                          const std::string& method) {
  if (stem.size() < 3) fail(fmt::format("{}: {} stem points, the stem axis needs 3", method, stem.size()));
  const Line3 all = pca_line(stem, up, method);
  if (!(window > 0.0) || leaf.empty()) return all;
  const double t0 = all.along(leaf[leaf_junction(leaf, all)]);
  std::vector<Vec3> near;
  for (const auto& p : stem)
    if (std::abs(all.along(p) - t0) <= window) near.push_back(p);
  if (near.size() < 10) return all;
  return pca_line(near, up, method);
}

Line3 leaf_stem_axis(const Sample& leaf, const StemAxisOptions& options, const std::string& method,
                     std::string* source) {
  if (const auto it = leaf.parts.find(kPartStemAxis);
      options.centre_line && it != leaf.parts.end() && it->second.size() >= 2) {
    const auto& c = it->second.points;
    bool distinct = false;
    for (const auto& p : c) distinct = distinct || (p - c.front()).norm() > 0.0;
    if (distinct) {
      if (source) *source = fmt::format("the stem centre line L through {} slice-ellipse centres", c.size());
      if (c.size() >= 3) return pca_line(c, leaf.frame.up, method);
      Line3 l{c.front(), (c.back() - c.front()).normalized()};
      if (l.direction.dot(leaf.frame.up) < 0) l.direction = -l.direction;
      return l;
    }
  }
  const auto it = leaf.parts.find(kPartStem);
  if (it == leaf.parts.end() || it->second.empty())
    fail(fmt::format("{}: the leaf sample has no '{}' or '{}' part (its plant's stem centre line or stem points, which "
                     "the pipeline supplies): no stem axis",
                     method, kPartStemAxis, kPartStem));
  if (source) *source = fmt::format("the PCA line of {} stem points near the junction", it->second.size());
  return stem_axis_near_leaf(it->second.points, leaf.cloud.points, options.stem_window, leaf.frame.up, method);
}

}  // namespace tb
