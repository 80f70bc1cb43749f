#pragma once
// Leaves that pass through one another. A real leaf can lie on another (the
// overlaps of mvs-ornamentals Fig. 5: coplanar leaves overlapping at the
// boundary, leaves connecting, two leaves touching from parallel layers) but
// never cross it; a plant drawn leaf by leaf, each at its own azimuth and
// elevation, can. OrganObstacles holds the organs placed so far and says how
// a new mesh meets them.
#include <cstddef>
#include <memory>

#include "core/geometry.hpp"

namespace tb {

struct MeshContact {
  std::size_t crossing_faces = 0;  // faces of the new mesh that intersect a placed one
  double min_distance = 0.0;       // m: least distance of the new mesh's vertices to the placed meshes
  // Crossing, or closer than `clearance` (OrganObstacles::contact's).
  bool interpenetrates = false;
};

// Placed meshes in a CGAL AABB tree of their triangles (exact predicates).
class OrganObstacles {
 public:
  OrganObstacles();
  ~OrganObstacles();
  OrganObstacles(OrganObstacles&&) noexcept;
  OrganObstacles& operator=(OrganObstacles&&) noexcept;

  void add(const TriangleMesh& mesh);
  [[nodiscard]] bool empty() const noexcept;
  // How `mesh` meets the placed meshes: its faces that intersect one, and its
  // vertices' least distance to them; `interpenetrates` when a face crosses
  // or a vertex lies closer than `clearance` (a blade's thickness: two
  // mid-surfaces closer than that are blades inside one another). Empty:
  // no contact, min_distance infinite.
  [[nodiscard]] MeshContact contact(const TriangleMesh& mesh, double clearance) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace tb
