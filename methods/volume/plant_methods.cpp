// Registration of the plant-level area and volume methods: lettuce-kinect
// 2.4.2 and 2.6 (area.mesh_total, area.projected_grid, volume.tetra_grid)
// and the convex hull and alpha shape baselines.
#include "methods/method.hpp"
#include "methods/volume/alpha_shape.hpp"
#include "methods/volume/convex_hull.hpp"
#include "methods/volume/mesh_total.hpp"
#include "methods/volume/projected_grid.hpp"
#include "methods/volume/tetra_grid.hpp"

namespace tb {

void register_area_plant_methods(MethodCatalogue& registry) {
  register_area_mesh_total(registry);
  register_area_projected_grid(registry);
  register_volume_tetra_grid(registry);
  register_volume_convex_hull(registry);
  register_volume_alpha_shape(registry);
}

}  // namespace tb
