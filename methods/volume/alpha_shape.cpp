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
#include "methods/volume/plant_points.hpp"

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
  if (points.size() < 4) fail(fmt::format("{}: need at least 4 points, got {}", kId, points.size()));
  std::vector<K::Point_3> pts;
  pts.reserve(points.size());
  for (const auto& p : points) {
    if (!p.allFinite()) fail(fmt::format("{}: a point is not finite ({}, {}, {})", kId, p.x(), p.y(), p.z()));
    pts.emplace_back(p.x(), p.y(), p.z());
  }
  return pts;
}

void check_dimension(const Shape& as, std::size_t n) {
  if (as.dimension() < 3)
    fail(fmt::format("{}: the {} points are {}: no tetrahedron has volume", kId, n,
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

AlphaShapeResult volume_alpha_shape(std::span<const Vec3> points, const AlphaShapeOptions& options) {
  if (!(options.alpha >= 0 && options.alpha <= 100))
    fail_usage(fmt::format("{}: option alpha must be in [0, 100] m, got {}", kId, options.alpha));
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
    if (!(a > 0)) fail_usage(fmt::format("{}: alpha must be > 0 m in a sweep, got {}", kId, a));
    out.push_back(interior_volume(as, a * a, nullptr));
  }
  return out;
}

void register_volume_alpha_shape(MethodCatalogue& registry) {
  static const OptionBinder<AlphaShapeOptions> binder = [] {
    OptionBinder<AlphaShapeOptions> b;
    b.option("alpha", &AlphaShapeOptions::alpha, 0, 100, "m",
             "radius of the alpha ball (CGAL's alpha is its square); 0: CGAL's optimal alpha for one solid",
             "ours: a baseline, not in the papers; see the alpha sweep in the tests")
        .option("blades_only", &AlphaShapeOptions::blades_only, 0, 1, "",
                "labelled clouds: leaves only, without stem (1) and petioles (-5)", "ours");
    return b;
  }();
  Method m;
  m.id = kId;
  m.level = Level::Plant;
  m.traits = {Trait::VolumeEnvelope};
  m.citation = {"baseline", "not in the papers: regularized alpha shape volume (CGAL Alpha_shape_3)"};
  m.summary = "volume of the alpha shape of the plant points (a single-sided leaf encloses only its noise slab)";
  m.options = binder.specs();
  m.measure = [](const Sample& s, const MethodCall& call) {
    const auto o = binder.apply(kId, call.settings);
    const auto pts = plant_points(s.cloud, o.blades_only, kId);
    const auto r = volume_alpha_shape(pts.points, o);
    Measurement out;
    out.values[Trait::VolumeEnvelope] = r.volume;
    out.notes = {pts.note, fmt::format("alpha {:.4g} m: {} interior tetrahedra, {} solid components", r.alpha,
                                       r.interior_cells, r.solid_components)};
    return out;
  };
  registry.add(std::move(m));
}

}  // namespace tb
