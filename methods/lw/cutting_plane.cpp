#include "methods/lw/cutting_plane.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "core/error.hpp"

namespace tb {

const OptionTable<CuttingPlaneOptions>& CuttingPlaneOptions::table() {
  using O = CuttingPlaneOptions;
  static const auto t =
      OptionTable<O>()
          .include(KeyPointOptions::table())
          .include(SlabOptions::table())
          .option("max_offset_angle_deg", &O::max_offset_angle_deg, Range::closed(0.0, 90.0), "deg",
                  "p_target's offset from the chord must lie within this angle of the leaf's normal there, else the "
                  "plane through the key points holding that normal is used",
                  "ours: eggplant-lw 2.2 assumes the three points fix a plane across the leaf; on a flat leaf they "
                  "do not");
  return t;
}

namespace {

constexpr const char* kId = "lw.cutting_plane";
// The leaf's normal at p_target from the points within this many slab
// half-widths of it (about 17 points at the default slab): ours.
constexpr double kLocalRadius = 5.0;
// A three-point plane whose slab holds more than this many times the points
// of the perpendicular plane's grazes the leaf (ours; see cut_through).
constexpr double kGrazing = 2.0;

// The leaf's normal near `centre`: least-variance axis of the points within
// `radius` (ours); `fallback` when fewer than 3 points or they are collinear.
Vec3 local_normal(std::span<const Vec3> pts, const Vec3& centre, double radius, const Vec3& fallback) {
  Vec3 sum = Vec3::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  std::size_t count = 0;
  for (const auto& p : pts) {
    const Vec3 r = p - centre;
    if (r.squaredNorm() > radius * radius) continue;
    sum += r;
    outer.noalias() += r * r.transpose();
    ++count;
  }
  if (count < 3) return fallback;
  const Vec3 mean = sum / static_cast<double>(count);
  const Eigen::Matrix3d cov = outer / static_cast<double>(count) - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  if (solver.info() != Eigen::Success || !(solver.eigenvalues()(1) > 1e-12 * solver.eigenvalues()(2))) return fallback;
  return solver.eigenvectors().col(0);
}

CuttingPlaneCut cut_through(std::span<const Vec3> pts, const Vec3& start, const Vec3& end, const Vec3& w,
                            const SlabPolylineOptions& slab, double max_offset_angle_deg, const char* what) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  CuttingPlaneCut c;
  const Vec3 d = end - start;
  if (d.norm() == 0.0) fail(fmt::format("{}: the two key points coincide", what));
  const Vec3 dn = d.normalized();
  const Vec3 center = 0.5 * (start + end);       // eq. 3, 5
  c.target = pts[nearest_point(pts, center)];     // eq. 4, 6
  const Vec3 n3 = d.cross(c.target - start);      // normal of the plane through the three points
  // The target's offset from the chord line, and the leaf's normal there.
  Vec3 offset = c.target - start;
  offset -= offset.dot(dn) * dn;
  c.local_normal = local_normal(pts, c.target, kLocalRadius * slab.half_width, w);
  const bool collinear = !(n3.norm() > 1e-12 * d.squaredNorm()) || !(offset.norm() > 0.0);
  if (!collinear) {
    c.plane_angle_deg = std::acos(std::min(1.0, std::abs(n3.normalized().dot(w)))) * kDeg;
    c.offset_angle_deg = std::acos(std::min(1.0, std::abs(offset.normalized().dot(c.local_normal)))) * kDeg;
  }
  // A cut is a curve: its slab holds about as many points as the slab of
  // the plane perpendicular to the leaf through the same chord. One holding
  // more than kGrazing times as many runs along the leaf over a stretch
  // (a curled leaf), and its neighbour sum zigzags across that swath.
  const Vec3 perpendicular = d.cross(c.local_normal);
  if (!collinear && c.offset_angle_deg <= max_offset_angle_deg && perpendicular.norm() > 1e-9 * d.norm()) {
    const std::size_t own = slab_count(pts, start, end, n3, slab.half_width);
    const std::size_t across = slab_count(pts, start, end, perpendicular, slab.half_width);
    c.grazing = static_cast<double>(own) > kGrazing * static_cast<double>(std::max<std::size_t>(across, 1));
  }
  SlabPolylineOptions options = slab;
  if (collinear || c.offset_angle_deg > max_offset_angle_deg || c.grazing) {
    // The plane through the chord holding the leaf's normal at p_target:
    // the cross-section plane of Fig. 5a on a flat leaf (normal = w), the
    // true section across an arched strap (where w is not the normal).
    c.fell_back = true;
    const Vec3 n = d.cross(c.local_normal);
    if (!(n.norm() > 1e-9 * d.norm()))
      fail(fmt::format("{}: the three points do not fix a cut and the key points' chord is along the leaf normal",
                       what));
    c.normal = n.normalized();
    options.leaf_normal = c.local_normal;
  } else {
    c.normal = n3.normalized();
    // The plane holds the leaf's normal at p_target to within the offset
    // angle; points slide onto it parallel to the leaf there.
    options.leaf_normal = c.local_normal;
  }
  c.cut = slab_polyline(pts, start, end, c.normal, options, kId, what);
  return c;
}

}  // namespace

CuttingPlaneResult lw_cutting_plane(const Sample& leaf, const CuttingPlaneOptions& options) {
  CuttingPlaneOptions::table().check(options);
  const auto& pts = leaf.cloud.points;
  const PcaFrame frame = pca_frame(pts, kId);
  CuttingPlaneResult r;
  r.key_points = leaf_key_points(leaf, frame, options.use_sample_key_points);
  r.slab_half_width = slab_half_width(pts, frame, options.slab_half_width, options.slab_spacings, kId);
  const Vec3 w = frame.axis(2);
  const SlabPolylineOptions slab{r.slab_half_width, options.bin_width, options.project_to_plane, w};
  const auto& k = r.key_points;
  r.length = cut_through(pts, k.length_start, k.length_end, w, slab, options.max_offset_angle_deg, "length");
  r.width = cut_through(pts, k.width_start, k.width_end, w, slab, options.max_offset_angle_deg, "width");
  r.leaf_length = r.length.cut.length;
  r.leaf_width = r.width.cut.length;
  return r;
}

Method lw_cutting_plane_method() {
  return make_method<CuttingPlaneOptions>(
      {.id = kId,
       .level = Level::Leaf,
       .traits = {Trait::LeafLength, Trait::LeafWidth},
       .citation = {"eggplant-lw", "2.2, eq. 3-6, Fig. 5b-c, Alg. 2"},
       .summary =
           "cuts by the planes through the key points and the leaf point nearest their midpoint, polyline lengths"},
      [](const Sample& s, const CuttingPlaneOptions& o) {
        const auto r = lw_cutting_plane(s, o);
        Measurement out;
        out.values[Trait::LeafLength] = r.leaf_length;
        out.values[Trait::LeafWidth] = r.leaf_width;
        out.details["slab_half_width_m"] = r.slab_half_width;
        out.notes.push_back(r.key_points.note());
        if (r.length.fell_back || r.width.fell_back)
          out.notes.push_back(fmt::format("plane perpendicular to the leaf used for the {} (the three points fix "
                                          "no plane across the leaf)",
                                          r.length.fell_back && r.width.fell_back ? "length and width"
                                          : r.length.fell_back                    ? "length"
                                                                                  : "width"));
        return out;
      });
}

}  // namespace tb
