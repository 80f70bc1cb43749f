// Every built-in method, one line each. A method `fam.name` lives in
// methods/fam/name.{hpp,cpp} and is tested in
// tests/methods/fam/name_test.cpp (tests/methods/catalogue_test.cpp checks
// both). Listed explicitly: no self-registration through global
// constructors, which linkers drop from static libraries.
#include <fmt/format.h>

#include "methods/angle/pca_normal.hpp"
#include "methods/area/facet_delaunay.hpp"
#include "methods/area/gpt_mesh.hpp"
#include "methods/area/mesh_total.hpp"
#include "methods/area/projected_grid.hpp"
#include "methods/area/projection_2d.hpp"
#include "methods/lw/pca_box.hpp"
#include "methods/method.hpp"
#include "methods/perimeter/boundary_edges.hpp"
#include "methods/volume/alpha_shape.hpp"
#include "methods/volume/convex_hull.hpp"
#include "methods/volume/tetra_grid.hpp"

namespace tb {

// Transitional (issue 12): families not yet converted register from their own files.
void register_lw_plane_methods(MethodCatalogue& catalogue);
void register_lw_geodesic_methods(MethodCatalogue& catalogue);
void register_area_boundary_polygon(MethodCatalogue& catalogue);
void register_height_methods(MethodCatalogue& catalogue);
void register_corn_methods(MethodCatalogue& catalogue);

const MethodCatalogue& builtin_methods() {
  static const MethodCatalogue catalogue = [] {
    MethodCatalogue c;
    c.add(lw_pca_box_method());
    c.add(angle_pca_normal_method());
    register_lw_plane_methods(c);
    register_lw_geodesic_methods(c);
    c.add(area_gpt_mesh_method());
    c.add(perimeter_boundary_edges_method());
    c.add(area_projection_2d_method());
    c.add(area_facet_delaunay_method());
    register_area_boundary_polygon(c);
    c.add(area_mesh_total_method());
    c.add(area_projected_grid_method());
    c.add(volume_tetra_grid_method());
    c.add(volume_convex_hull_method());
    c.add(volume_alpha_shape_method());
    register_height_methods(c);
    register_corn_methods(c);
    return c;
  }();
  return catalogue;
}

}  // namespace tb
