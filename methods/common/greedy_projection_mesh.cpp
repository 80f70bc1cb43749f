// PCL's greedy projection triangulation with its pre-processing behind one
// small adapter (see greedy_projection_mesh.hpp). The only leaf-method
// source that includes PCL.
#include "methods/common/greedy_projection_mesh.hpp"

#include <pcl/features/normal_3d.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/gp3.h>
#include <pcl/surface/mls.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <numbers>
#include <numeric>

#include "core/error.hpp"
#include "core/pcl_console.hpp"
#include "methods/common/heron_area.hpp"
#include "methods/common/pca.hpp"
#include "methods/common/sampling_spacing.hpp"

namespace tb {
namespace {

double rad(double deg) { return deg * std::numbers::pi / 180.0; }

// Voxel down-sampling (corn-kinect's "bounding box method"): the centroid of
// the points in each cube of side `voxel`, cubes aligned with the points'
// bounding box, in the order of their cube index (deterministic). Ours
// rather than pcl::VoxelGrid, which silently returns the cloud unfiltered
// (with a warning on stderr) when the cube count overflows 32 bits; here
// the limit is 2^21 cubes along each axis and is refused with a message.
std::vector<Vec3> voxel_centroids(const std::vector<Vec3>& pts, double voxel, const std::string& method) {
  Vec3 lo = pts.front();
  for (const auto& p : pts) lo = lo.cwiseMin(p);
  constexpr double kMaxCells = double(1 << 21);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3 c = ((pts[i] - lo) / voxel).array().floor();
    if (c.maxCoeff() >= kMaxCells)
      fail(fmt::format("{}: voxel size {:.3g} m gives more than 2^21 cubes along an axis of the leaf's bounding box",
                       method, voxel));
    const auto k = [&](int d) { return static_cast<std::uint64_t>(c[d]); };
    keyed[i] = {k(0) << 42 | k(1) << 21 | k(2), static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < keyed.size();) {
    std::size_t j = i;
    Vec3 sum = Vec3::Zero();
    // About the cube's first point: short sums, no cancellation.
    const Vec3& ref = pts[keyed[i].second];
    for (; j < keyed.size() && keyed[j].first == keyed[i].first; ++j) sum += pts[keyed[j].second] - ref;
    out.push_back(ref + sum / static_cast<double>(j - i));
    i = j;
  }
  return out;
}

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using CloudN = pcl::PointCloud<pcl::PointNormal>;

// PCL works in float: the points are moved to their centroid first so that
// a leaf metres from the origin keeps sub-micrometre resolution (ours).
Cloud::Ptr to_pcl(const std::vector<Vec3>& pts, const Vec3& origin) {
  Cloud::Ptr c(new Cloud);
  c->points.reserve(pts.size());
  for (const auto& p : pts) {
    const Vec3 q = p - origin;
    c->points.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()));
  }
  c->width = static_cast<std::uint32_t>(c->points.size());
  c->height = 1;
  c->is_dense = true;
  return c;
}

// Normals by PCL's NormalEstimation (single thread: deterministic). A point
// whose neighbourhood is degenerate gets NaN from PCL; it takes the leaf's
// PCA normal instead (ours), so that GPT is never fed NaN.
void estimate_normals(const Cloud::Ptr& xyz, int k, const Vec3& fallback, CloudN& out) {
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  ne.setInputCloud(xyz);
  ne.setSearchMethod(tree);
  ne.setKSearch(std::min<int>(k, static_cast<int>(xyz->size()) - 1));
  pcl::PointCloud<pcl::Normal> normals;
  ne.compute(normals);
  out.points.resize(xyz->size());
  for (std::size_t i = 0; i < xyz->size(); ++i) {
    auto& p = out.points[i];
    p.x = (*xyz)[i].x, p.y = (*xyz)[i].y, p.z = (*xyz)[i].z;
    const auto& n = normals[i];
    const bool ok = std::isfinite(n.normal_x) && std::isfinite(n.normal_y) && std::isfinite(n.normal_z);
    p.normal_x = ok ? n.normal_x : static_cast<float>(fallback.x());
    p.normal_y = ok ? n.normal_y : static_cast<float>(fallback.y());
    p.normal_z = ok ? n.normal_z : static_cast<float>(fallback.z());
    p.curvature = 0.0f;
  }
}

}  // namespace

const OptionTable<GptMeshOptions>& GptMeshOptions::table() {
  using O = GptMeshOptions;
  static const auto t = OptionTable<O>()
      .option("search_radius", &O::search_radius, Range::closed(0.0, 10.0), "m",
              "GPT's search radius (largest edge); 0 = radius_spacings x the sampling spacing",
              "ours: the papers print none; PCL's tutorial 0.025 m is one scale for every cloud")
      .option("radius_spacings", &O::radius_spacings, Range::closed(1.0, 1000.0), "",
              "search radius in sampling spacings when search_radius = 0",
              "ours: 3 spacings: an even sample needs no longer edge; 10 let GPT overlap triangles, +70 % on a "
              "grid (AreaGptSweep)")
      .option("mu", &O::mu, Range::closed(1.0, 100.0), "",
              "edges shorter than mu x the point's nearest-neighbour distance",
              "ours: performance.md, mu = 5 within 1.5 % on a clean leaf (tutorial 2.5: 12-26 % low); AreaGptSweep")
      .option("max_neighbours", &O::max_neighbours, Range::closed(10, 2000), "count",
              "nearest neighbours GPT considers per point",
              "ours: PCL's tutorial 100; after down-sampling 200 is no closer and 1.5x slower (AreaGptSweep)")
      .option("max_surface_angle_deg", &O::max_surface_angle_deg, Range::closed(1.0, 180.0), "deg",
              "largest angle between the normals of joined points", "corn-kinect: 45 deg")
      .option("min_angle_deg", &O::min_angle_deg, Range::closed(0.0, 60.0), "deg", "smallest triangle angle",
              "corn-kinect: 10 deg")
      .option("max_angle_deg", &O::max_angle_deg, Range::closed(60.0, 180.0), "deg", "largest triangle angle",
              "corn-kinect: 150 deg")
      .option("normal_neighbours", &O::normal_neighbours, Range::closed(3, 1000), "count",
              "k of PCL's NormalEstimation when the cloud has no normals", "ours: PCL's common k = 20")
      .flag("use_cloud_normals", &O::use_cloud_normals, "use the cloud's normals when it has them", "ours")
      .option("voxel_size", &O::voxel_size, Range::closed(0.0, 1.0), "m",
              "voxel down-sampling first, cube side; 0 = voxel_spacings x the sampling spacing",
              "mvs-ornamentals II-G-1, Fig. 6 (down-sampling; size not printed); corn-kinect Fig. 6c: 0.0078, unit "
              "not printed")
      .option("voxel_spacings", &O::voxel_spacings, Range::closed(0.0, 100.0), "",
              "voxel side in sampling spacings of the input when voxel_size = 0; 0 = no down-sampling",
              "ours: both papers down-sample before GPT; 2 spacings evens the sample (clean-leaf perimeter +40 % -> "
              "+4 %, AreaGptSweep)")
      .option("mls_radius", &O::mls_radius, Range::closed(0.0, 1.0), "m",
              "MLS smoothing (order 2) after down-sampling; 0 = mls_spacings x the down-sampled spacing",
              "mvs-ornamentals II-G-1, Fig. 6: smoothing is 'necessary' before GPT (radius not printed)")
      .option("mls_spacings", &O::mls_spacings, Range::closed(0.0, 100.0), "",
              "MLS radius in sampling spacings of the down-sampled points when mls_radius = 0; 0 = no smoothing",
              "ours: 6 spacings takes 0.5 mm noise from +270 % to within 1 % (AreaGptSweep)");
  return t;
}

void GptMeshResult::add_details(std::map<std::string, double>& details) const {
  details["triangles"] = static_cast<double>(mesh.faces.size());
  details["meshed_points"] = static_cast<double>(mesh.vertices.size());
  details["input_points"] = static_cast<double>(input_points);
  details["unmeshed_points"] = static_cast<double>(unmeshed);
  details["voxel_m"] = voxel;
  details["mls_radius_m"] = mls_radius;
  details["search_radius_m"] = search_radius;
}

GptMeshResult gpt_mesh(const PointCloud& leaf, const GptMeshOptions& o, const std::string& method) {
  GptMeshOptions::table().check(o);
  use_pcl_console();  // GPT warns "Not enough neighbors are considered" on some clouds
  const PcaFrame frame = pca_frame(leaf.points, method);  // 3 points, not coincident, not collinear
  const Vec3 origin = frame.centroid;
  GptMeshResult result;
  result.input_points = leaf.size();

  // Down-sampling first (corn-kinect; mvs-ornamentals Fig. 6).
  result.voxel = o.voxel_size;
  if (result.voxel == 0.0 && o.voxel_spacings > 0.0)
    result.voxel = o.voxel_spacings * sampling_spacing(leaf.points, method);
  const std::vector<Vec3> down = result.voxel > 0.0 ? voxel_centroids(leaf.points, result.voxel, method) : std::vector<Vec3>{};
  const std::vector<Vec3>& pts = result.voxel > 0.0 ? down : leaf.points;
  if (pts.size() < 9)
    fail(fmt::format("{}: voxel down-sampling ({:.3g} m) left {} of {} points, fewer than 9", method, result.voxel,
                     pts.size(), leaf.size()));
  // Voxel centroids have no sensor normals: they are estimated.
  const bool have_normals =
      o.use_cloud_normals && result.voxel == 0.0 && leaf.has_normals() && leaf.normals.size() == leaf.size();

  // The spacing of the points GPT meshes: the scale of the MLS radius and of
  // GPT's search radius when they are not given in metres.
  if (o.search_radius == 0.0 || (o.mls_radius == 0.0 && o.mls_spacings > 0.0))
    result.spacing = sampling_spacing(pts, method);
  result.mls_radius = o.mls_radius > 0.0 ? o.mls_radius : o.mls_spacings * result.spacing;

  Cloud::Ptr xyz = to_pcl(pts, origin);
  CloudN::Ptr cloud(new CloudN);
  if (result.mls_radius > 0.0) {
    pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal> mls;
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    mls.setInputCloud(xyz);
    mls.setSearchMethod(tree);
    mls.setSearchRadius(result.mls_radius);
    mls.setPolynomialOrder(2);
    mls.setComputeNormals(true);
    mls.setNumberOfThreads(1);  // several threads reorder the output (performance.md)
    mls.process(*cloud);
    // MLS drops points whose neighbourhood is too small to fit.
    if (cloud->size() < 9)
      fail(fmt::format("{}: MLS smoothing (radius {:.3g} m) kept {} of {} points", method, result.mls_radius, cloud->size(),
                       xyz->size()));
  } else if (have_normals) {
    cloud->points.resize(xyz->size());
    for (std::size_t i = 0; i < xyz->size(); ++i) {
      auto& p = cloud->points[i];
      p.x = (*xyz)[i].x, p.y = (*xyz)[i].y, p.z = (*xyz)[i].z;
      const Vec3 n = leaf.normals[i].normalized();
      const Vec3 m = n.allFinite() ? n : frame.axis(2);
      p.normal_x = static_cast<float>(m.x()), p.normal_y = static_cast<float>(m.y()), p.normal_z = static_cast<float>(m.z());
      p.curvature = 0.0f;
    }
  } else {
    estimate_normals(xyz, o.normal_neighbours, frame.axis(2), *cloud);
  }
  cloud->width = static_cast<std::uint32_t>(cloud->points.size());
  cloud->height = 1;
  cloud->is_dense = true;
  result.cloud_normals = have_normals && result.mls_radius == 0.0;

  // The points GPT sees, back in double and the caller's frame.
  result.mesh.vertices.reserve(cloud->size());
  for (const auto& p : cloud->points) result.mesh.vertices.push_back(origin + Vec3(p.x, p.y, p.z));

  result.search_radius = o.search_radius > 0.0 ? o.search_radius : o.radius_spacings * result.spacing;

  pcl::GreedyProjectionTriangulation<pcl::PointNormal> gp3;
  pcl::search::KdTree<pcl::PointNormal>::Ptr tree(new pcl::search::KdTree<pcl::PointNormal>);
  gp3.setSearchRadius(result.search_radius);
  gp3.setMu(o.mu);
  gp3.setMaximumNearestNeighbors(o.max_neighbours);
  gp3.setMaximumSurfaceAngle(rad(o.max_surface_angle_deg));
  gp3.setMinimumAngle(rad(o.min_angle_deg));
  gp3.setMaximumAngle(rad(o.max_angle_deg));
  // Sensor normals of a multi-view scan point both ways; GPT's consistency
  // option assumes them oriented towards one viewpoint.
  gp3.setNormalConsistency(false);
  gp3.setInputCloud(cloud);
  gp3.setSearchMethod(tree);
  std::vector<pcl::Vertices> polygons;
  gp3.reconstruct(polygons);

  result.mesh.faces.reserve(polygons.size());
  std::vector<char> used(result.mesh.vertices.size(), 0);
  for (const auto& poly : polygons) {
    if (poly.vertices.size() != 3) continue;
    std::array<std::int32_t, 3> f{};
    for (int k = 0; k < 3; ++k) {
      f[k] = static_cast<std::int32_t>(poly.vertices[k]);
      used[poly.vertices[k]] = 1;
    }
    result.mesh.faces.push_back(f);
    const auto& v = result.mesh.vertices;
    result.leaf_area += heron_area(v[f[0]], v[f[1]], v[f[2]]);  // corn-kinect eq. 3-4
  }
  if (result.mesh.faces.empty())
    fail(fmt::format("{}: greedy projection formed no triangle from {} points (search radius {:.3g} m, mu {})",
                     method, result.mesh.vertices.size(), result.search_radius, o.mu));
  for (char u : used) result.unmeshed += u ? 0 : 1;
  return result;
}

}  // namespace tb
