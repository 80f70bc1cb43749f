#include "methods/volume/convex_hull.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>
#include <fmt/format.h>

#include <vector>

#include "core/error.hpp"
#include "methods/volume/plant_points.hpp"

namespace tb {
namespace {
constexpr const char* kId = "volume.convex_hull";
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
}  // namespace

ConvexHullResult volume_convex_hull(std::span<const Vec3> points, const ConvexHullOptions&) {
  if (points.size() < 4) fail(fmt::format("{}: need at least 4 points, got {}", kId, points.size()));
  std::vector<K::Point_3> pts;
  pts.reserve(points.size());
  for (const auto& p : points) {
    if (!p.allFinite()) fail(fmt::format("{}: a point is not finite ({}, {}, {})", kId, p.x(), p.y(), p.z()));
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
  if (coplanar) fail(fmt::format("{}: the {} points are coplanar: the hull has no volume", kId, points.size()));
  Mesh hull;
  CGAL::convex_hull_3(pts.begin(), pts.end(), hull);
  // Divergence theorem over the outward triangles, about the first vertex.
  const K::Point_3 o = *hull.points().begin();
  double six_v = 0.0;
  for (const auto f : hull.faces()) {
    std::vector<K::Point_3> v;
    for (const auto vd : CGAL::vertices_around_face(hull.halfedge(f), hull)) v.push_back(hull.point(vd));
    for (std::size_t k = 1; k + 1 < v.size(); ++k)
      six_v += CGAL::to_double(CGAL::determinant(v[0] - o, v[k] - o, v[k + 1] - o));
  }
  ConvexHullResult r;
  r.volume = six_v / 6.0;
  r.hull_vertices = hull.number_of_vertices();
  r.hull_faces = hull.number_of_faces();
  return r;
}

void register_volume_convex_hull(Registry& registry) {
  static const OptionBinder<ConvexHullOptions> binder = [] {
    OptionBinder<ConvexHullOptions> b;
    b.option("blades_only", &ConvexHullOptions::blades_only, 0, 1, "",
             "labelled clouds: leaves only, without stem (1) and petioles (-5)", "ours");
    return b;
  }();
  Method m;
  m.id = kId;
  m.level = Level::Plant;
  m.traits = {Trait::VolumeEnvelope};
  m.citation = {"baseline", "not in the papers: convex hull volume (CGAL convex_hull_3)"};
  m.summary = "volume of the convex hull of the plant points (fills every concavity of the canopy)";
  m.options = binder.specs();
  m.measure = [](const Sample& s, const MethodCall& call) {
    const auto o = binder.apply(kId, call.settings);
    const auto pts = plant_points(s.cloud, o.blades_only, kId);
    const auto r = volume_convex_hull(pts.points, o);
    Measurement out;
    out.values[Trait::VolumeEnvelope] = r.volume;
    out.notes = {pts.note, fmt::format("hull: {} vertices, {} faces", r.hull_vertices, r.hull_faces)};
    return out;
  };
  registry.add(std::move(m));
}

}  // namespace tb
