// perimeter.boundary_edges: boundary edges and loops of the GPT mesh through
// OpenMesh's half-edge structure (see boundary_edges.hpp). The only source
// of the leaf methods that includes OpenMesh.
#include "methods/perimeter/boundary_edges.hpp"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/error.hpp"

namespace tb {
namespace {

constexpr const char* kId = "perimeter.boundary_edges";
using HalfEdgeMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// GPT orders a triangle's vertices as it finds them (PCL's consistent
// ordering needs normals oriented towards one viewpoint, which a multi-view
// scan does not have), but a half-edge mesh needs neighbouring faces to run
// their shared edge in opposite directions. Faces are re-oriented to agree
// with their neighbours, breadth first from the lowest face index of each
// component, across edges that exactly two faces share (ours). A Moebius-like
// or non-manifold patch keeps some conflict; OpenMesh then refuses a face.
std::vector<std::array<std::int32_t, 3>> oriented_faces(const TriangleMesh& mesh) {
  auto faces = mesh.faces;
  const std::size_t nf = faces.size();
  struct Incidence {
    std::uint64_t edge;
    std::uint32_t face;
    bool operator<(const Incidence& o) const { return edge != o.edge ? edge < o.edge : face < o.face; }
  };
  const auto key = [](std::int32_t a, std::int32_t b) {
    const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
    return lo << 32 | hi;
  };
  std::vector<Incidence> inc;
  inc.reserve(3 * nf);
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) inc.push_back({key(faces[f][k], faces[f][(k + 1) % 3]), static_cast<std::uint32_t>(f)});
  std::sort(inc.begin(), inc.end());
  // Per face, its neighbour across each manifold edge.
  std::vector<std::array<std::uint32_t, 3>> across(nf, {UINT32_MAX, UINT32_MAX, UINT32_MAX});
  for (std::size_t i = 0; i < inc.size();) {
    std::size_t j = i;
    while (j < inc.size() && inc[j].edge == inc[i].edge) ++j;
    if (j - i == 2 && inc[i].face != inc[i + 1].face) {
      const std::uint32_t f = inc[i].face, g = inc[i + 1].face;
      for (int k = 0; k < 3; ++k) {
        if (key(faces[f][k], faces[f][(k + 1) % 3]) == inc[i].edge) across[f][k] = g;
        if (key(faces[g][k], faces[g][(k + 1) % 3]) == inc[i].edge) across[g][k] = f;
      }
    }
    i = j;
  }
  // Does face g run the edge (a, b) in the same direction as a -> b?
  const auto runs = [&](std::uint32_t g, std::int32_t a, std::int32_t b) {
    for (int k = 0; k < 3; ++k)
      if (faces[g][k] == a && faces[g][(k + 1) % 3] == b) return true;
    return false;
  };
  std::vector<char> done(nf, 0);
  std::vector<std::uint32_t> queue;
  for (std::size_t start = 0; start < nf; ++start) {
    if (done[start]) continue;
    done[start] = 1;
    queue.assign(1, static_cast<std::uint32_t>(start));
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const std::uint32_t f = queue[q];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t g = across[f][k];
        if (g == UINT32_MAX || done[g]) continue;
        if (runs(g, faces[f][k], faces[f][(k + 1) % 3])) {
          // (v0, v1, v2) -> (v0, v2, v1): edge slots 0 and 2 trade places.
          std::swap(faces[g][1], faces[g][2]);
          std::swap(across[g][0], across[g][2]);
        }
        done[g] = 1;
        queue.push_back(g);
      }
    }
  }
  return faces;
}

// The checks OpenMesh's PolyConnectivity::add_face makes before it changes
// anything (OpenMesh 8-11, the "complex vertex", "complex edge" and "patch
// re-linking failed" refusals), on the same unmodified mesh: add_face
// collects the re-links it needs and applies them only after all corners
// passed, so testing the corners one by one here is exact.
bool can_add_face(const HalfEdgeMesh& m, const std::array<HalfEdgeMesh::VertexHandle, 3>& v) {
  std::array<HalfEdgeMesh::HalfedgeHandle, 3> h;
  std::array<bool, 3> fresh{};
  for (int i = 0; i < 3; ++i) {
    if (!m.is_boundary(v[i])) return false;  // complex vertex
    h[i] = m.find_halfedge(v[i], v[(i + 1) % 3]);
    fresh[i] = !h[i].is_valid();
    if (!fresh[i] && !m.is_boundary(h[i])) return false;  // complex edge
  }
  for (int i = 0; i < 3; ++i) {
    const int ii = (i + 1) % 3;
    if (fresh[i] || fresh[ii]) continue;
    const auto inner_prev = h[i], inner_next = h[ii];
    if (m.next_halfedge_handle(inner_prev) == inner_next) continue;
    // A free gap in the boundary fan around v[ii] to move the patch into.
    auto boundary_prev = m.opposite_halfedge_handle(inner_next);
    do
      boundary_prev = m.opposite_halfedge_handle(m.next_halfedge_handle(boundary_prev));
    while (!m.is_boundary(boundary_prev));
    if (boundary_prev == inner_prev) return false;  // patch re-linking failed
  }
  return true;
}

}  // namespace

MeshBoundary mesh_boundary(const TriangleMesh& mesh) {
  mesh.validate("mesh_boundary");
  MeshBoundary out;
  // corn-kinect's definition, counted on the face list as given: the edges
  // that exactly one triangle has. (GPT occasionally emits a duplicate
  // triangle or a third triangle on an edge; such edges are not boundary.)
  {
    std::vector<std::uint64_t> keys;
    keys.reserve(3 * mesh.faces.size());
    for (const auto& f : mesh.faces)
      for (int k = 0; k < 3; ++k) {
        const auto a = static_cast<std::uint64_t>(std::min(f[k], f[(k + 1) % 3]));
        const auto b = static_cast<std::uint64_t>(std::max(f[k], f[(k + 1) % 3]));
        if (a != b) keys.push_back(a << 32 | b);
      }
    std::sort(keys.begin(), keys.end());
    for (std::size_t i = 0; i < keys.size();) {
      std::size_t j = i;
      while (j < keys.size() && keys[j] == keys[i]) ++j;
      if (j - i == 1) {
        out.length += (mesh.vertices[keys[i] >> 32] - mesh.vertices[keys[i] & 0xffffffffULL]).norm();
        ++out.boundary_edges;
      } else if (j - i > 2) {
        ++out.nonmanifold_edges;
      }
      i = j;
    }
  }

  // The half-edge mesh, for the boundary loops.
  HalfEdgeMesh m;
  // OpenMesh keeps float points; lengths are taken from the double
  // vertices by index (vertex handle i is vertex i: added in order).
  std::vector<HalfEdgeMesh::VertexHandle> vh;
  vh.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices)
    vh.push_back(m.add_vertex(HalfEdgeMesh::Point(static_cast<float>(v.x()), static_cast<float>(v.y()),
                                                  static_cast<float>(v.z()))));
  for (const auto& f : oriented_faces(mesh)) {
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
      ++out.rejected_faces;
      continue;
    }
    // OpenMesh refuses a face that would make a complex vertex, a complex
    // edge or an unlinkable patch, and says so on its global error stream
    // (omerr, shared by every thread and method): the same tests are made
    // first, so that it never has to.
    const bool ok = can_add_face(m, {vh[f[0]], vh[f[1]], vh[f[2]]});
    if (!ok || !m.add_face(vh[f[0]], vh[f[1]], vh[f[2]]).is_valid()) ++out.rejected_faces;
  }
  const auto length = [&](HalfEdgeMesh::HalfedgeHandle h) {
    return (mesh.vertices[m.to_vertex_handle(h).idx()] - mesh.vertices[m.from_vertex_handle(h).idx()]).norm();
  };
  std::vector<char> seen(m.n_halfedges(), 0);
  for (const auto& h : m.halfedges()) {
    if (!m.is_boundary(h) || seen[h.idx()]) continue;
    double loop = 0.0;
    auto g = h;
    do {
      seen[g.idx()] = 1;
      loop += length(g);
      g = m.next_halfedge_handle(g);
    } while (g != h && g.is_valid() && !seen[g.idx()]);
    out.loop_lengths.push_back(loop);
  }
  std::sort(out.loop_lengths.begin(), out.loop_lengths.end(), std::greater<>());
  out.margin_length = out.loop_lengths.empty() ? 0.0 : out.loop_lengths.front();
  out.hole_length = std::max(0.0, out.length - out.margin_length);
  return out;
}

BoundaryEdgesResult perimeter_boundary_edges(const PointCloud& leaf, const GptMeshOptions& options) {
  BoundaryEdgesResult r;
  r.gpt = gpt_mesh(leaf, options, kId);
  r.boundary = mesh_boundary(r.gpt.mesh);
  r.leaf_perimeter = r.boundary.length;
  return r;
}

Method perimeter_boundary_edges_method() {
  return make_method<GptMeshOptions>(
      {.id = kId,
       .level = Level::Leaf,
       .traits = {Trait::LeafPerimeter},
       .citation = {"corn-kinect", "leaf circumference, Fig. 14-15 (mesh of area.gpt_mesh)"},
       .summary = "total length of the GPT mesh's edges in one triangle only (margin zigzag plus hole rims)"},
      [](const Sample& s, const GptMeshOptions& o) {
        const auto r = perimeter_boundary_edges(s.cloud, o);
        Measurement out;
        out.values[Trait::LeafPerimeter] = r.leaf_perimeter;
        out.details["boundary_loops"] = static_cast<double>(r.boundary.loop_lengths.size());
        out.details["margin_m"] = r.boundary.margin_length;
        out.details["hole_rims_m"] = r.boundary.hole_length;
        out.details["rejected_faces"] = static_cast<double>(r.boundary.rejected_faces);
        r.gpt.add_details(out.details);
        return out;
      });
}

}  // namespace tb
