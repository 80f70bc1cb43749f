// The catalogue of built-in methods, registered explicitly (no static
// self-registration: linkers drop unreferenced objects of static libraries).
// tests/methods/registry_test.cpp checks this list against the catalogue.
#include "methods/angle/pca_normal.hpp"
#include "methods/lw/pca_box.hpp"
#include "methods/method.hpp"

namespace tb {

// Families registered from their own files.
void register_lw_plane_methods(Registry& registry);
void register_lw_geodesic_methods(Registry& registry);
void register_area_leaf_methods(Registry& registry);
void register_area_plant_methods(Registry& registry);
void register_height_methods(Registry& registry);
void register_corn_methods(Registry& registry);  // methods/stem/corn_methods.cpp: stem.*, angle.ransac_plane, angle.skeleton, height.stem, height.extent

void register_builtin_methods(Registry& registry) {
  register_lw_pca_box(registry);
  register_angle_pca_normal(registry);
  register_lw_plane_methods(registry);
  register_lw_geodesic_methods(registry);
  register_area_leaf_methods(registry);
  register_area_plant_methods(registry);
  register_height_methods(registry);
  register_corn_methods(registry);
}

}  // namespace tb
