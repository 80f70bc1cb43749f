// area.gpt_mesh: the area of the GPT mesh (see gpt_mesh.hpp; the mesh is
// methods/common/greedy_projection_mesh.cpp's).
#include "methods/area/gpt_mesh.hpp"

namespace tb {
namespace {
constexpr const char* kId = "area.gpt_mesh";
}

GptMeshResult area_gpt_mesh(const PointCloud& leaf, const GptMeshOptions& options) {
  return gpt_mesh(leaf, options, kId);
}

Method area_gpt_mesh_method() {
  return make_method<GptMeshOptions>(
      {.id = kId,
       .level = Level::Leaf,
       .traits = {Trait::LeafArea},
       .citation = {"corn-kinect", "leaf circumference and area, eq. 3-4; mvs-ornamentals II-G-1 ref. [59]"},
       .summary = "sum of Heron areas of PCL's greedy projection triangulation after voxel down-sampling and MLS "
                  "smoothing (raw clouds: grows with noise and with a second scanned layer)"},
      [](const Sample& s, const GptMeshOptions& o) {
        const auto r = area_gpt_mesh(s.cloud, o);
        Measurement out;
        out.values[Trait::LeafArea] = r.leaf_area;
        r.add_details(out.details);
        out.notes.push_back(r.cloud_normals ? "gpt: normals from the cloud" : "gpt: normals estimated");
        return out;
      });
}

}  // namespace tb
