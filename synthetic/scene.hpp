// A synthetic scene: triangles with, per face, the organ they belong to and
// the material they are made of. The leaf and plant models build scenes;
// the simulated sensors ray-cast them and label every returned point with
// the organ it came from, so that segmentation can be scored exactly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/organ.hpp"

namespace tb {

// Organ labels: core/organ.hpp (namespace organ).

struct Material {
  std::string name;          // "leaf", "stem", "soil", "pot", "turntable", "background"
  Rgb colour;                // mean colour under the registered RGB camera
  double texture = 0.0;      // relative brightness variation of the surface texture, 0-1
  double texture_scale = 0.005;  // m, size of the texture's features
  // Leaves: light enters the tissue and part of the time-of-flight return
  // comes from inside, measured too far (lettuce-kinect 2.4.1: "refraction,
  // transmission or multi-reflection of the ToF measuring light inside/among
  // leaves"); sensors decide the depth of the second layer.
  bool translucent = false;
};

struct Scene {
  TriangleMesh mesh;                     // m, world frame, z up
  std::vector<int> face_label;           // one per face, organ::...
  std::vector<std::uint16_t> face_material;  // one per face, index into materials
  std::vector<Material> materials;

  // Adds a material (or returns the index of one with the same name).
  std::uint16_t material(const Material& m);
  // Appends `part`'s triangles with one label and material.
  void append(const TriangleMesh& part, int label, std::uint16_t material_index);
  // Throws tb::Error (Input) when the per-face arrays disagree with the mesh.
  void validate() const;
};

}  // namespace tb
