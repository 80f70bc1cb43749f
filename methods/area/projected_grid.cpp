// area.projected_grid: the grid count of eq. 10 over the leaf mesh's
// vertical projection (see projected_grid.hpp).
#include "methods/area/projected_grid.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/error.hpp"

namespace tb {
namespace {
constexpr const char* kId = "area.projected_grid";
// Lattice coordinates are exact multiples; a point within this many lattice
// units of a triangle's edge counts as on it (rounding of the projection).
constexpr double kEdgeSlack = 1e-9;
}  // namespace

GridArea projected_grid_area(const TriangleMesh& mesh, double spacing, const std::string& method) {
  if (!(spacing > 0) || !std::isfinite(spacing))
    fail_usage(fmt::format("{}: grid spacing must be > 0 m, got {}", method, spacing));
  GridArea out;
  if (mesh.faces.empty()) return out;
  mesh.validate(method);
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const auto& f : mesh.faces)
    for (auto i : f) {
      const Vec3& p = mesh.vertices[static_cast<std::size_t>(i)];
      x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    }
  const auto i0 = static_cast<std::int64_t>(std::floor(x0 / spacing)), i1 = static_cast<std::int64_t>(std::ceil(x1 / spacing));
  const auto j0 = static_cast<std::int64_t>(std::floor(y0 / spacing)), j1 = static_cast<std::int64_t>(std::ceil(y1 / spacing));
  const std::int64_t width = i1 - i0 + 1, height = j1 - j0 + 1;
  if (static_cast<double>(width) * static_cast<double>(height) > 2147483648.0)
    fail(fmt::format("{}: a lattice of {} x {} points at spacing {} m is too large (at most 2^31)", method, width,
                     height, spacing));
  const std::int64_t words_per_row = (width + 63) / 64;
  std::vector<std::uint64_t> bits(static_cast<std::size_t>(words_per_row * height), 0);
  auto set_range = [&](std::int64_t row, std::int64_t a, std::int64_t b) {  // columns a..b inclusive
    std::uint64_t* r = bits.data() + row * words_per_row;
    for (std::int64_t w = a / 64; w <= b / 64; ++w) {
      const std::int64_t lo = std::max(a, w * 64) - w * 64, hi = std::min(b, w * 64 + 63) - w * 64;
      const std::uint64_t mask = (hi == 63 ? ~0ULL : ((1ULL << (hi + 1)) - 1)) & ~((1ULL << lo) - 1);
      r[w] |= mask;
    }
  };
  for (const auto& f : mesh.faces) {
    // Lattice units, relative to (i0, j0): small numbers, exact lattice rows.
    double u[3], v[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = mesh.vertices[static_cast<std::size_t>(f[k])];
      u[k] = p.x() / spacing - static_cast<double>(i0);
      v[k] = p.y() / spacing - static_cast<double>(j0);
    }
    const double area2 = (u[1] - u[0]) * (v[2] - v[0]) - (u[2] - u[0]) * (v[1] - v[0]);
    if (area2 == 0.0) continue;
    const double vmin = std::min({v[0], v[1], v[2]}), vmax = std::max({v[0], v[1], v[2]});
    const auto r0 = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::ceil(vmin - kEdgeSlack)));
    const auto r1 = std::min<std::int64_t>(height - 1, static_cast<std::int64_t>(std::floor(vmax + kEdgeSlack)));
    for (std::int64_t row = r0; row <= r1; ++row) {
      const double y = static_cast<double>(row);
      double lo = INFINITY, hi = -INFINITY;
      for (int k = 0; k < 3; ++k) {
        const int l = (k + 1) % 3;
        const double ya = v[k], yb = v[l];
        if (std::min(ya, yb) > y + kEdgeSlack || std::max(ya, yb) < y - kEdgeSlack) continue;
        if (std::abs(yb - ya) <= kEdgeSlack) {  // edge along the row
          lo = std::min({lo, u[k], u[l]}), hi = std::max({hi, u[k], u[l]});
          continue;
        }
        const double t = std::clamp((y - ya) / (yb - ya), 0.0, 1.0);
        const double x = u[k] + t * (u[l] - u[k]);
        lo = std::min(lo, x), hi = std::max(hi, x);
      }
      if (!(lo <= hi)) continue;
      const auto c0 = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::ceil(lo - kEdgeSlack)));
      const auto c1 = std::min<std::int64_t>(width - 1, static_cast<std::int64_t>(std::floor(hi + kEdgeSlack)));
      if (c0 <= c1) set_range(row, c0, c1);
    }
  }
  for (const auto w : bits) out.grid_points += static_cast<std::size_t>(std::popcount(w));
  out.area = static_cast<double>(out.grid_points) * spacing * spacing;
  return out;
}

std::string to_up_frame(std::vector<Vec3>& points, const Vec3& up) {
  const double n = up.norm();
  if (!(n > 0) || !up.allFinite())
    fail_input(fmt::format("the sample's up direction ({}, {}, {}) is not a direction", up.x(), up.y(), up.z()));
  const Vec3 u = up / n;
  if (u.z() > 1.0 - 1e-15) return "projection along +z (the sample's up)";
  const Eigen::Matrix3d rot = Eigen::Quaterniond::FromTwoVectors(u, Vec3::UnitZ()).toRotationMatrix();
  for (auto& p : points) p = rot * p;
  return fmt::format("projection along the sample's up ({:.4g}, {:.4g}, {:.4g}): points rotated so that it is +z",
                     u.x(), u.y(), u.z());
}

const OptionTable<ProjectedGridOptions>& ProjectedGridOptions::table() {
  using O = ProjectedGridOptions;
  static const auto t = OptionTable<O>()
      .include(PlantMeshOptions::table())
      .option("proj_area_precision", &O::proj_area_precision, Range::closed(1e-5, 0.05), "m",
              "ProjAreaPrecision: spacing of the counting lattice", "lettuce-kinect 2.6.2, eq. 10, Table 2")
      .include(PlantPointOptions::table());
  return t;
}

ProjectedGridResult area_projected_grid(std::span<const Vec3> points, const ProjectedGridOptions& options) {
  ProjectedGridOptions::table().check(options);
  ProjectedGridResult r;
  r.mesh = plant_mesh(points, options, kId);
  const auto g = projected_grid_area(r.mesh.mesh, options.proj_area_precision, kId);
  r.projected_leaf_area = g.area;
  r.grid_points = g.grid_points;
  return r;
}

Method area_projected_grid_method() {
  return make_method<ProjectedGridOptions>(
      {.id = kId,
       .level = Level::Plant,
       .traits = {Trait::ProjectedLeafArea},
       .citation = {"lettuce-kinect", "2.6.2, eq. 10"},
       .summary = "lattice points inside the leaf mesh's vertical projection x spacing²"},
      [](const Sample& s, const ProjectedGridOptions& o) {
        auto pts = plant_points(s.cloud, o.blades_only, kId);
        const std::string frame_note = to_up_frame(pts.points, s.frame.up);
        const auto r = area_projected_grid(pts.points, o);
        Measurement out;
        out.values[Trait::ProjectedLeafArea] = r.projected_leaf_area;
        pts.add_details(out.details);
        r.mesh.stats.add_details(out.details);
        out.details["lattice_points"] = static_cast<double>(r.grid_points);
        out.notes = {pts.note, frame_note};
        return out;
      });
}

}  // namespace tb
