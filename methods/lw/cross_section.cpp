#include "methods/lw/cross_section.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "core/error.hpp"

namespace tb {
namespace {

constexpr const char* kId = "lw.cross_section";

const OptionBinder<CrossSectionOptions>& binder() {
  static const OptionBinder<CrossSectionOptions> b = [] {
    OptionBinder<CrossSectionOptions> o;
    o.option("use_sample_key_points", &CrossSectionOptions::use_sample_key_points, 0, 1, "",
             "take the key points from the sample where it has them, else the automatic PCA-box rule",
             "eggplant-lw 2.2 (p_lstart picked by hand)");
    describe_slab_options(o);
    return o;
  }();
  return b;
}

// The plane through `start` and `end` that holds the axis `w`: its normal is
// across both.
Vec3 normal_holding(const Vec3& start, const Vec3& end, const Vec3& w, const char* what) {
  const Vec3 d = end - start;
  const Vec3 n = d.cross(w);
  if (!(n.norm() > 1e-9 * d.norm()))
    fail(fmt::format("{}: {}: the key points' chord is along the leaf normal w, the plane is undefined", kId,
                     what));
  return n.normalized();
}

}  // namespace

CrossSectionResult lw_cross_section(const Sample& leaf, const CrossSectionOptions& options) {
  const auto& pts = leaf.cloud.points;
  const PcaFrame frame = pca_frame(pts, kId);
  CrossSectionResult r;
  r.key_points = leaf_key_points(leaf, frame, options.use_sample_key_points);
  r.slab_half_width = slab_half_width(pts, frame, options.slab_half_width, options.slab_spacings, kId);
  const Vec3 w = frame.axis(2);
  const SlabPolylineOptions slab{r.slab_half_width, options.bin_width, options.project_to_plane, w};
  const auto& k = r.key_points;
  if ((k.length_end - k.length_start).norm() == 0.0)
    fail(fmt::format("{}: length: the two key points coincide", kId));
  if ((k.width_end - k.width_start).norm() == 0.0) fail(fmt::format("{}: width: the two key points coincide", kId));
  r.length_normal = normal_holding(k.length_start, k.length_end, w, "length");
  r.width_normal = normal_holding(k.width_start, k.width_end, w, "width");
  r.length_cut = slab_polyline(pts, k.length_start, k.length_end, r.length_normal, slab, kId, "length");
  r.width_cut = slab_polyline(pts, k.width_start, k.width_end, r.width_normal, slab, kId, "width");
  r.leaf_length = r.length_cut.length;
  r.leaf_width = r.width_cut.length;
  return r;
}

void register_lw_cross_section(MethodCatalogue& registry) {
  Method m;
  m.id = kId;
  m.level = Level::Leaf;
  m.traits = {Trait::LeafLength, Trait::LeafWidth};
  m.citation = {"eggplant-lw", "2.2, Fig. 5a"};
  m.summary = "cuts by the planes through the key points perpendicular to the leaf plane, polyline lengths";
  m.options = binder().specs();
  m.measure = [](const Sample& s, const MethodCall& call) {
    const auto r = lw_cross_section(s, binder().apply(kId, call.settings));
    Measurement out;
    out.values[Trait::LeafLength] = r.leaf_length;
    out.values[Trait::LeafWidth] = r.leaf_width;
    out.notes.push_back(r.key_points.note());
    return out;
  };
  registry.add(std::move(m));
}

}  // namespace tb
