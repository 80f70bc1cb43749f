// area.projection_2d: PCA projection and the regularized 2-D alpha shape
// from CGAL's Delaunay triangulation (see projection_2d.hpp).
#include "methods/area/projection_2d.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>

#include <cmath>
#include <fmt/format.h>
#include <vector>

#include "core/error.hpp"
#include "methods/common/pca.hpp"
#include "methods/common/sampling_spacing.hpp"

namespace tb {
namespace {

constexpr const char* kId = "area.projection_2d";

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_2<K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<char, K>;  // info: 1 = in the alpha shape
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Dt = CGAL::Delaunay_triangulation_2<K, Tds>;
using Point2 = K::Point_2;

}  // namespace

const OptionTable<Projection2dOptions>& Projection2dOptions::table() {
  using O = Projection2dOptions;
  static const auto t = OptionTable<O>()
      .option("alpha_radius", &O::alpha_radius, Range::closed(0.0, 10.0), "m",
              "radius of the alpha disc of the outline; 0 = alpha_spacings x the projected sampling spacing",
              "ours: the paper's ref. [14] outline is not specified")
      .option("alpha_spacings", &O::alpha_spacings, Range::closed(0.5, 1000.0), "",
              "alpha radius in sampling spacings when alpha_radius = 0",
              "ours: above the largest empty disc of a random sample (~2 spacings); AreaAlphaSweep");
  return t;
}

Projection2dResult area_projection_2d(const PointCloud& leaf, const Projection2dOptions& o) {
  Projection2dOptions::table().check(o);
  const PcaFrame frame = pca_frame(leaf.points, kId);
  Projection2dResult r;
  r.normal = frame.axis(2);
  const Vec3 u = frame.axis(0), v = frame.axis(1);
  // Projected coordinates about the centroid (small numbers: the exact
  // area sum below stays short).
  std::vector<Vec3> flat(leaf.size());
  std::vector<Point2> pts(leaf.size());
  for (std::size_t i = 0; i < leaf.size(); ++i) {
    const Vec3 d = leaf.points[i] - frame.centroid;
    flat[i] = Vec3(d.dot(u), d.dot(v), 0.0);
    pts[i] = Point2(flat[i].x(), flat[i].y());
  }
  r.alpha_radius = o.alpha_radius;
  if (r.alpha_radius == 0.0) {
    r.spacing = sampling_spacing(flat, kId);
    r.alpha_radius = o.alpha_spacings * r.spacing;
  }
  // The regularized alpha shape of the points is the union of their
  // Delaunay triangles whose circumradius is at most the alpha radius, the
  // classification CGAL::Alpha_shape_2 makes in REGULARIZED mode (a face's
  // alpha is its squared circumradius). Classified directly: Alpha_shape_2
  // also builds the whole alpha spectrum in ordered maps, which this method
  // does not use (tests/bench/area_leaf_bench.cpp compares the two).
  Dt dt(pts.begin(), pts.end());
  const double alpha2 = r.alpha_radius * r.alpha_radius;
  for (auto f = dt.all_faces_begin(); f != dt.all_faces_end(); ++f) f->info() = 0;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    const Point2 &a = f->vertex(0)->point(), &b = f->vertex(1)->point(), &c = f->vertex(2)->point();
    if (CGAL::squared_radius(a, b, c) > alpha2) continue;
    f->info() = 1;
    r.triangle_area += 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y()));
  }
  // Green's theorem over the outline: the edges with the shape on one side
  // only, each directed with the shape on its left. A face's vertices run
  // counter-clockwise, so the edge opposite vertex i runs ccw(i) -> cw(i)
  // with that face on its left.
  CGAL::Exact_rational twice_area = 0;
  for (auto e = dt.all_edges_begin(); e != dt.all_edges_end(); ++e) {
    const auto f = e->first;
    const int i = e->second;
    const auto g = f->neighbor(i);
    if (f->info() == g->info()) continue;  // both in, or both out
    const bool left = f->info() == 1;
    const Point2& p = f->vertex(left ? Dt::ccw(i) : Dt::cw(i))->point();
    const Point2& q = f->vertex(left ? Dt::cw(i) : Dt::ccw(i))->point();
    twice_area += CGAL::Exact_rational(p.x()) * CGAL::Exact_rational(q.y()) -
                  CGAL::Exact_rational(q.x()) * CGAL::Exact_rational(p.y());
    r.outline_perimeter += std::hypot(q.x() - p.x(), q.y() - p.y());
    ++r.outline_edges;
  }
  r.leaf_area = CGAL::to_double(twice_area) / 2.0;
  if (!(r.leaf_area > 0.0))
    fail(fmt::format("the alpha shape of radius {:.3g} m encloses no area (sampling spacing {:.3g} m)",
                     r.alpha_radius, r.spacing));
  return r;
}

Method area_projection_2d_method() {
  return make_method<Projection2dOptions>(
      {.id = kId,
       .level = Level::Leaf,
       .traits = {Trait::LeafArea},
       .citation = {"mvs-ornamentals", "II-G-1 (its ref. [14]), Table I"},
       .summary = "area of the 2-D alpha-shape outline on the plane perpendicular to the mean normal "
                  "(under-estimates curved leaves; immune to noise and to two-layer scans)"},
      [](const Sample& s, const Projection2dOptions& o) {
        const auto r = area_projection_2d(s.cloud, o);
        Measurement out;
        out.values[Trait::LeafArea] = r.leaf_area;
        out.details["alpha_radius_m"] = r.alpha_radius;
        out.details["outline_edges"] = static_cast<double>(r.outline_edges);
        out.details["outline_perimeter_m"] = r.outline_perimeter;
        return out;
      });
}

}  // namespace tb
