#include "methods/lw/cross_section.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "core/error.hpp"

namespace tb {

const OptionTable<CrossSectionOptions>& CrossSectionOptions::table() {
  static const auto t =
      OptionTable<CrossSectionOptions>().include(KeyPointOptions::table()).include(SlabOptions::table());
  return t;
}

namespace {

constexpr const char* kId = "lw.cross_section";

// The plane through `start` and `end` that holds the axis `w`: its normal is
// across both.
Vec3 normal_holding(const Vec3& start, const Vec3& end, const Vec3& w, const char* what) {
  const Vec3 d = end - start;
  const Vec3 n = d.cross(w);
  if (!(n.norm() > 1e-9 * d.norm()))
    fail(fmt::format("{}: the key points' chord is along the leaf normal w, the plane is undefined", what));
  return n.normalized();
}

}  // namespace

CrossSectionResult lw_cross_section(const Sample& leaf, const CrossSectionOptions& options) {
  CrossSectionOptions::table().check(options);
  const auto& pts = leaf.cloud.points;
  const PcaFrame frame = pca_frame(pts, kId);
  CrossSectionResult r;
  r.key_points = leaf_key_points(leaf, frame, options.use_sample_key_points);
  r.slab_half_width = slab_half_width(pts, frame, options.slab_half_width, options.slab_spacings, kId);
  const Vec3 w = frame.axis(2);
  const SlabPolylineOptions slab{r.slab_half_width, options.bin_width, options.project_to_plane, w};
  const auto& k = r.key_points;
  if ((k.length_end - k.length_start).norm() == 0.0) fail("length: the two key points coincide");
  if ((k.width_end - k.width_start).norm() == 0.0) fail("width: the two key points coincide");
  r.length_normal = normal_holding(k.length_start, k.length_end, w, "length");
  r.width_normal = normal_holding(k.width_start, k.width_end, w, "width");
  r.length_cut = slab_polyline(pts, k.length_start, k.length_end, r.length_normal, slab, kId, "length");
  r.width_cut = slab_polyline(pts, k.width_start, k.width_end, r.width_normal, slab, kId, "width");
  r.leaf_length = r.length_cut.length;
  r.leaf_width = r.width_cut.length;
  return r;
}

Method lw_cross_section_method() {
  return make_method<CrossSectionOptions>(
      {.id = kId,
       .level = Level::Leaf,
       .traits = {Trait::LeafLength, Trait::LeafWidth},
       .citation = {"eggplant-lw", "2.2, Fig. 5a"},
       .summary = "cuts by the planes through the key points perpendicular to the leaf plane, polyline lengths"},
      [](const Sample& s, const CrossSectionOptions& o) {
        const auto r = lw_cross_section(s, o);
        Measurement out;
        out.values[Trait::LeafLength] = r.leaf_length;
        out.values[Trait::LeafWidth] = r.leaf_width;
        out.details["slab_half_width_m"] = r.slab_half_width;
        out.notes.push_back(r.key_points.note());
        return out;
      });
}

}  // namespace tb
