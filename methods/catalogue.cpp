// Every built-in method, one line each. A method `fam.name` lives in
// methods/fam/name.{hpp,cpp} and is tested in
// tests/methods/fam/name_test.cpp (tests/methods/catalogue_layout_test.cpp
// checks both). Listed explicitly: no self-registration through global
// constructors, which linkers drop from static libraries.
#include "methods/angle/pca_normal.hpp"
#include "methods/angle/ransac_plane.hpp"
#include "methods/angle/skeleton.hpp"
#include "methods/area/boundary_polygon.hpp"
#include "methods/area/facet_delaunay.hpp"
#include "methods/area/gpt_mesh.hpp"
#include "methods/area/mesh_total.hpp"
#include "methods/area/projected_grid.hpp"
#include "methods/area/projection_2d.hpp"
#include "methods/height/absolute_plant_bottom.hpp"
#include "methods/height/absolute_soil.hpp"
#include "methods/height/extent.hpp"
#include "methods/height/relative.hpp"
#include "methods/height/stem.hpp"
#include "methods/lw/boundary_polygon.hpp"
#include "methods/lw/chord.hpp"
#include "methods/lw/cross_section.hpp"
#include "methods/lw/cutting_plane.hpp"
#include "methods/lw/geodesic_astar.hpp"
#include "methods/lw/geodesic_dijkstra.hpp"
#include "methods/lw/geodesic_dijkstra_smoothed.hpp"
#include "methods/lw/pca_box.hpp"
#include "methods/perimeter/boundary_edges.hpp"
#include "methods/stem/ransac_ellipse.hpp"
#include "methods/stem/slice_ellipse.hpp"
#include "methods/volume/alpha_shape.hpp"
#include "methods/volume/convex_hull.hpp"
#include "methods/volume/tetra_grid.hpp"
#include "methods/method.hpp"

namespace tb {

const MethodCatalogue& builtin_methods() {
  static const MethodCatalogue catalogue = [] {
    MethodCatalogue c;
    c.add(lw_pca_box_method());
    c.add(lw_cross_section_method());
    c.add(lw_cutting_plane_method());
    c.add(lw_chord_method());
    c.add(lw_boundary_polygon_method());
    c.add(lw_geodesic_dijkstra_method());
    c.add(lw_geodesic_astar_method());
    c.add(lw_geodesic_dijkstra_smoothed_method());
    c.add(angle_pca_normal_method());
    c.add(angle_ransac_plane_method());
    c.add(angle_skeleton_method());
    c.add(area_gpt_mesh_method());
    c.add(area_projection_2d_method());
    c.add(area_facet_delaunay_method());
    c.add(area_boundary_polygon_method());
    c.add(area_mesh_total_method());
    c.add(area_projected_grid_method());
    c.add(perimeter_boundary_edges_method());
    c.add(volume_tetra_grid_method());
    c.add(volume_convex_hull_method());
    c.add(volume_alpha_shape_method());
    c.add(height_relative_method());
    c.add(height_absolute_soil_method());
    c.add(height_absolute_plant_bottom_method());
    c.add(height_stem_method());
    c.add(height_extent_method());
    c.add(stem_slice_ellipse_method());
    c.add(stem_ransac_ellipse_method());
    return c;
  }();
  return catalogue;
}

}  // namespace tb
