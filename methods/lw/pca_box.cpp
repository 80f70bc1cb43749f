#include "methods/lw/pca_box.hpp"

#include "methods/common/pca.hpp"

namespace tb {
namespace {
constexpr const char* kId = "lw.pca_box";
}

PcaBoxResult lw_pca_box(const PointCloud& leaf, const PcaBoxOptions&) {
  const auto frame = pca_frame(leaf.points, kId);
  const Vec3 ext = extents_along(leaf.points, frame);
  return {ext(0), ext(1), ext(2)};
}

Method lw_pca_box_method() {
  return make_method<PcaBoxOptions>(
      {.id = kId,
       .level = Level::Leaf,
       .traits = {Trait::LeafLength, Trait::LeafWidth},
       .citation = {"mvs-ornamentals", "II-G-2, Fig. 8, eq. 5-6"},
       .summary = "sides of the PCA-aligned bounding box (the chord on a bent leaf)"},
      [](const Sample& s, const PcaBoxOptions& o) {
        const auto r = lw_pca_box(s.cloud, o);
        Measurement out;
        out.values[Trait::LeafLength] = r.leaf_length;
        out.values[Trait::LeafWidth] = r.leaf_width;
        out.details["thickness_m"] = r.thickness;
        return out;
      });
}

}  // namespace tb
