// Registration of the leaf-level area and perimeter methods: area.gpt_mesh
// and perimeter.boundary_edges (corn-kinect; mvs-ornamentals II-G-1 ref.
// [59]), area.projection_2d (mvs-ornamentals II-G-1 ref. [14]) and
// area.facet_delaunay (mvs-ornamentals II-G-1 a-d); area.boundary_polygon
// (corn-tof 2.4.2, Alg. 4) has its own line in methods/catalogue.cpp. Each
// method lives in its own header/source pair in this folder.
#include "methods/area/boundary_edges.hpp"
#include "methods/area/facet_delaunay.hpp"
#include "methods/area/gpt_mesh.hpp"
#include "methods/area/projection_2d.hpp"
#include "methods/method.hpp"

namespace tb {

void register_area_leaf_methods(MethodCatalogue& registry) {
  register_area_gpt_mesh(registry);
  register_perimeter_boundary_edges(registry);
  register_area_projection_2d(registry);
  register_area_facet_delaunay(registry);
}

}  // namespace tb
