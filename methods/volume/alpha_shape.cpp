// volume.alpha_shape: CGAL's regularized 3-D alpha shape and the volume of
// its interior tetrahedra (see alpha_shape.hpp).
#include "methods/volume/alpha_shape.hpp"

#include <CGAL/Alpha_shape_3.h>
#include <CGAL/Alpha_shape_cell_base_3.h>
#include <CGAL/Alpha_shape_vertex_base_3.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"

namespace tb {
namespace {
constexpr const char* kId = "volume.alpha_shape";
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Alpha_shape_vertex_base_3<K>;
using Fb = CGAL::Alpha_shape_cell_base_3<K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Fb>;
using Dt = CGAL::Delaunay_triangulation_3<K, Tds>;
using Shape = CGAL::Alpha_shape_3<Dt>;

std::vector<K::Point_3> to_points(std::span<const Vec3> points) {
  if (points.size() < 4) fail(fmt::format("need at least 4 points, got {}", points.size()));
  std::vector<K::Point_3> pts;
  pts.reserve(points.size());
  for (const auto& p : points) {
    if (!p.allFinite()) fail(fmt::format("a point is not finite ({}, {}, {})", p.x(), p.y(), p.z()));
    pts.emplace_back(p.x(), p.y(), p.z());
  }
  return pts;
}

void check_dimension(const Shape& as, std::size_t n) {
  if (as.dimension() < 3)
    fail(fmt::format("the {} points are {}: no tetrahedron has volume", n,
                     as.dimension() == 2 ? "coplanar" : "collinear"));
}

double interior_volume(const Shape& as, Shape::NT alpha_sq, std::size_t* cells) {
  double v = 0.0;
  std::size_t n = 0;
  for (auto c = as.finite_cells_begin(); c != as.finite_cells_end(); ++c) {
    if (as.classify(c, alpha_sq) != Shape::INTERIOR) continue;
    v += std::abs(CGAL::to_double(CGAL::volume(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(),
                                               c->vertex(3)->point())));
    ++n;
  }
  if (cells) *cells = n;
  return v;
}
}  // namespace

const OptionTable<AlphaShapeOptions>& AlphaShapeOptions::table() {
  using O = AlphaShapeOptions;
  static const auto t = OptionTable<O>()
      .option("alpha", &O::alpha, Range::closed(0, 100), "m",
              "radius of the alpha ball (CGAL's alpha is its square); 0: CGAL's optimal alpha for one solid",
              "ours: a baseline, not in the papers; 0.02 m is above the gaps between a lettuce's neighbouring "
              "leaves (mm to cm) and well below the rosette's 10-40 cm (the alpha sweep in the tests)")
      .include(PlantPointOptions::table());
  return t;
}

AlphaShapeResult volume_alpha_shape(std::span<const Vec3> points, const AlphaShapeOptions& options) {
  AlphaShapeOptions::table().check(options);
  const auto pts = to_points(points);
  Shape as(pts.begin(), pts.end(), 0, Shape::REGULARIZED);
  check_dimension(as, points.size());
  Shape::NT alpha_sq = options.alpha * options.alpha;
  if (options.alpha == 0) {
    const auto it = as.find_optimal_alpha(1);
    alpha_sq = it == as.alpha_end() ? *std::prev(as.alpha_end()) : *it;
  }
  as.set_alpha(alpha_sq);
  AlphaShapeResult r;
  r.alpha = std::sqrt(CGAL::to_double(alpha_sq));
  r.volume = interior_volume(as, alpha_sq, &r.interior_cells);
  r.solid_components = as.number_of_solid_components(alpha_sq);
  return r;
}

std::vector<double> alpha_shape_volumes(std::span<const Vec3> points, const std::vector<double>& alphas) {
  const auto pts = to_points(points);
  Shape as(pts.begin(), pts.end(), 0, Shape::REGULARIZED);
  check_dimension(as, points.size());
  std::vector<double> out;
  for (const double a : alphas) {
    if (!(a > 0)) fail_usage(fmt::format("alpha must be > 0 m in a sweep, got {}", a));
    out.push_back(interior_volume(as, a * a, nullptr));
  }
  return out;
}

Method volume_alpha_shape_method() {
  return make_method<AlphaShapeOptions>(
      {.id = kId,
       .level = Level::Plant,
       .traits = {Trait::VolumeEnvelope},
       .citation = {"baseline", "not in the papers: regularized alpha shape volume (CGAL Alpha_shape_3)"},
       .summary = "volume of the alpha shape of the plant points (a single-sided leaf encloses only its noise slab)"},
      [](const Sample& s, const AlphaShapeOptions& o) {
        const auto pts = plant_points(s.cloud, o.blades_only, kId);
        const auto r = volume_alpha_shape(pts.points, o);
        Measurement out;
        out.values[Trait::VolumeEnvelope] = r.volume;
        pts.add_details(out.details);
        out.details["alpha_radius_m"] = r.alpha;
        out.details["interior_tetrahedra"] = static_cast<double>(r.interior_cells);
        out.details["solid_components"] = static_cast<double>(r.solid_components);
        out.notes = {pts.note};
        return out;
      });
}

}  // namespace tb
