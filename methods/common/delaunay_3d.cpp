// CGAL Delaunay_triangulation_3 behind delaunay_3d.hpp's plain arrays.
#include "methods/common/delaunay_3d.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <utility>

namespace tb {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb>;
using Dt = CGAL::Delaunay_triangulation_3<K, Tds>;
}  // namespace

Delaunay3 delaunay_3(std::span<const Vec3> points) {
  std::vector<std::pair<K::Point_3, std::uint32_t>> input;
  input.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    input.emplace_back(K::Point_3(points[i].x(), points[i].y(), points[i].z()), static_cast<std::uint32_t>(i));
  // The range insertion sorts spatially and keeps the info of the first of
  // coincident points.
  Dt dt(input.begin(), input.end());
  Delaunay3 out;
  out.dimension = dt.dimension();
  if (out.dimension == 3) {
    out.cells.reserve(dt.number_of_finite_cells());
    for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
      out.cells.push_back({c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()});
  } else if (out.dimension == 2) {
    // In dimension 2 the triangulation's faces are its cells, with vertices 0-2.
    for (auto f = dt.finite_facets_begin(); f != dt.finite_facets_end(); ++f) {
      const auto c = f->first;
      out.faces.push_back({c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info()});
    }
  }
  return out;
}

}  // namespace tb
