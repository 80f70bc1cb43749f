// volume.convex_hull: CGAL's hull and its exact volume (see convex_hull.hpp).
#include "methods/volume/convex_hull.hpp"

#include <array>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>
#include <fmt/format.h>

#include <vector>

#include "core/error.hpp"

namespace tb {
namespace {
constexpr const char* kId = "volume.convex_hull";
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
}  // namespace

ConvexHullResult volume_convex_hull(std::span<const Vec3> points, const ConvexHullOptions& options) {
  ConvexHullOptions::table().check(options);
  if (points.size() < 4) fail(fmt::format("need at least 4 points, got {}", points.size()));
  std::vector<K::Point_3> pts;
  pts.reserve(points.size());
  for (const auto& p : points) {
    if (!p.allFinite()) fail(fmt::format("a point is not finite ({}, {}, {})", p.x(), p.y(), p.z()));
    pts.emplace_back(p.x(), p.y(), p.z());
  }
  // Coplanar (or collinear) input has no hull volume; exact predicate test
  // first, since convex_hull_3 then returns a flat polygon.
  std::size_t i1 = 1;
  while (i1 < pts.size() && pts[i1] == pts[0]) ++i1;
  std::size_t i2 = i1 + 1;
  while (i2 < pts.size() && CGAL::collinear(pts[0], pts[i1], pts[i2])) ++i2;
  bool coplanar = i1 >= pts.size() || i2 >= pts.size();
  if (!coplanar) {
    coplanar = true;
    for (std::size_t i = 0; i < pts.size() && coplanar; ++i)
      coplanar = CGAL::orientation(pts[0], pts[i1], pts[i2], pts[i]) == CGAL::COPLANAR;
  }
  if (coplanar) fail(fmt::format("the {} points are coplanar: the hull has no volume", points.size()));
  Mesh hull;
  CGAL::convex_hull_3(pts.begin(), pts.end(), hull);
  // Divergence theorem over the outward triangles, about a hull vertex, in
  // exact rational arithmetic: the volume of the hull polytope rounded once,
  // whatever the face order and the triangulation of coplanar facets (both
  // of which convex_hull_3 may vary with the thread's random state, so that
  // a floating-point sum differed in its last digit with --jobs).
  using Q = CGAL::Exact_rational;
  const auto exact = [](const K::Point_3& p) { return std::array<Q, 3>{Q(p.x()), Q(p.y()), Q(p.z())}; };
  const auto o = exact(*hull.points().begin());
  Q six_v = 0;
  for (const auto f : hull.faces()) {
    std::vector<std::array<Q, 3>> v;
    for (const auto vd : CGAL::vertices_around_face(hull.halfedge(f), hull)) {
      auto p = exact(hull.point(vd));
      for (int c = 0; c < 3; ++c) p[c] -= o[c];
      v.push_back(std::move(p));
    }
    for (std::size_t k = 1; k + 1 < v.size(); ++k) {
      const auto& a = v[0];
      const auto& b = v[k];
      const auto& c = v[k + 1];
      six_v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
  }
  ConvexHullResult r;
  r.volume = CGAL::to_double(six_v / Q(6));
  r.hull_vertices = hull.number_of_vertices();
  r.hull_faces = hull.number_of_faces();
  return r;
}

Method volume_convex_hull_method() {
  return make_method<ConvexHullOptions>(
      {.id = kId,
       .level = Level::Plant,
       .traits = {Trait::VolumeEnvelope},
       .citation = {"baseline", "not in the papers: convex hull volume (CGAL convex_hull_3)"},
       .summary = "volume of the convex hull of the plant points (fills every concavity of the canopy)"},
      [](const Sample& s, const ConvexHullOptions& o) {
        const auto pts = plant_points(s.cloud, o.blades_only, kId);
        const auto r = volume_convex_hull(pts.points, o);
        Measurement out;
        out.values[Trait::VolumeEnvelope] = r.volume;
        pts.add_details(out.details);
        out.details["hull_vertices"] = static_cast<double>(r.hull_vertices);
        out.details["hull_faces"] = static_cast<double>(r.hull_faces);
        out.notes = {pts.note};
        return out;
      });
}

}  // namespace tb
