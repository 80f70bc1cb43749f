#include "synthetic/leaf_contact.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <limits>
#include <list>

namespace tb {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
// A std::list keeps the triangles where the tree's primitives point while
// more are added.
using Triangles = std::list<Triangle>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
using Traits = CGAL::AABB_traits<Kernel, Primitive>;
using AabbTree = CGAL::AABB_tree<Traits>;

Point point(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

Triangle triangle(const TriangleMesh& m, const std::array<std::int32_t, 3>& f) {
  return {point(m.vertices[f[0]]), point(m.vertices[f[1]]), point(m.vertices[f[2]])};
}

}  // namespace

struct OrganObstacles::Tree {
  Triangles triangles;
  AabbTree tree;
};

OrganObstacles::OrganObstacles() : tree_(std::make_unique<Tree>()) {}
OrganObstacles::~OrganObstacles() = default;
OrganObstacles::OrganObstacles(OrganObstacles&&) noexcept = default;
OrganObstacles& OrganObstacles::operator=(OrganObstacles&&) noexcept = default;

bool OrganObstacles::empty() const noexcept { return tree_->triangles.empty(); }

void OrganObstacles::add(const TriangleMesh& mesh) {
  for (const auto& f : mesh.faces) {
    Triangle t = triangle(mesh, f);
    if (t.is_degenerate()) continue;  // no extent: crosses nothing
    tree_->triangles.push_back(t);
    tree_->tree.insert(Primitive(std::prev(tree_->triangles.cend())));
  }
  // CGAL builds the tree, and the search tree of its distance queries, at
  // the next query: organs added in a row (or last) cost no build.
}

MeshContact OrganObstacles::contact(const TriangleMesh& mesh, double clearance) const {
  MeshContact c;
  c.min_distance = std::numeric_limits<double>::infinity();
  if (empty()) return c;
  for (const auto& f : mesh.faces) {
    const Triangle t = triangle(mesh, f);
    if (!t.is_degenerate() && tree_->tree.do_intersect(t)) ++c.crossing_faces;
  }
  double least = std::numeric_limits<double>::infinity();
  for (const auto& v : mesh.vertices) least = std::min(least, tree_->tree.squared_distance(point(v)));
  c.min_distance = std::sqrt(least);
  c.interpenetrates = c.crossing_faces > 0 || c.min_distance < clearance;
  return c;
}

}  // namespace tb
