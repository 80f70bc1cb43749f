#include "methods/angle/pca_normal.hpp"

#include "methods/common/pca.hpp"

namespace tb {
namespace {
constexpr const char* kId = "angle.pca_normal";
}

PcaNormalResult angle_pca_normal(const PointCloud& leaf, const Vec3& up, const PcaNormalOptions&) {
  const auto frame = pca_frame(leaf.points, kId);
  return {inclination_deg(frame.axis(2), up), frame.axis(2)};
}

Method angle_pca_normal_method() {
  return make_method<PcaNormalOptions>(
      {.id = kId,
       .level = Level::Leaf,
       .traits = {Trait::LeafInclination},
       .citation = {"mvs-ornamentals", "II-G-2, Fig. 8f"},
       .summary = "angle between the PCA normal (least-variance axis) and the zenith"},
      [](const Sample& s, const PcaNormalOptions& o) {
        Measurement out;
        out.values[Trait::LeafInclination] = angle_pca_normal(s.cloud, s.frame.up, o).leaf_inclination;
        return out;
      });
}

}  // namespace tb
