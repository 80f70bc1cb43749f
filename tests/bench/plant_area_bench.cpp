// The plant-level area and volume methods (area.mesh_total,
// area.projected_grid, volume.tetra_grid, volume.convex_hull,
// volume.alpha_shape) at 10k, 100k and 1M points of one synthetic lettuce
// canopy (day 71, 17 leaves; blades, petioles and stem sampled uniformly,
// ideal sensor, at the density that gives n points), each beside its PCL,
// CGAL or naive equivalent in the same run:
//   mesh_total     vs PCL GreedyProjectionTriangulation (+ its normals),
//                  corn-kinect's angles, search radius = TriEdgeLength
//   projected_grid vs the grid count alone on the same mesh, vs CGAL's
//                  exact union area of the projected triangles
//   tetra_grid     vs the grid count alone (Delaunay set, and the paper's
//                  all-4-cliques set), vs a naive point-in-every-tetrahedron
//                  count on a small piece of the canopy
//   convex_hull    vs PCL ConvexHull (qhull)
//   alpha_shape    vs PCL ConcaveHull (qhull's Delaunay, alpha = 2 cm)
// plus volume.tetra_grid on a 100k-point Kinect scan of a lettuce
// (preset lettuce-kinect, sample 62, day 70: leaf, stem and petiole points,
// a seeded 100k subset), the "under 10 s" case.
//
// The mesh methods down-sample to PointSpacing first: past ~ 1 point per
// 4 mm² of leaf their cost after the merge no longer grows with n (the same
// canopy gives the same ~ 37k merged points).
#include <benchmark/benchmark.h>

#include <pcl/features/normal_3d.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/concave_hull.h>
#include <pcl/surface/convex_hull.h>
#include <pcl/surface/gp3.h>

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <map>
#include <numbers>
#include <vector>

#include "core/random.hpp"
#include "methods/volume/alpha_shape.hpp"
#include "methods/volume/convex_hull.hpp"
#include "methods/common/delaunay_3d.hpp"
#include "methods/area/mesh_total.hpp"
#include "methods/area/projected_grid.hpp"
#include "methods/volume/tetra_grid.hpp"
#include "synthetic/plant.hpp"
#include "synthetic/plant_truth.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/sensor_ideal.hpp"
#include "support/quiet_stderr.hpp"

using tb::test::QuietStderr;

namespace {

bool plant_label(int l) { return tb::organ::is_leaf(l) || l == tb::organ::stem || l == tb::organ::petiole; }

const tb::PlantModel& lettuce() {
  static const tb::PlantModel plant = [] {
    tb::Rng rng(7 + 71);
    return tb::build_plant(tb::random_plant_spec({tb::PlantKind::Lettuce, 71, 0}, rng));
  }();
  return plant;
}

// About n points on the canopy's organs.
const std::vector<tb::Vec3>& canopy(std::size_t n) {
  static std::map<std::size_t, std::vector<tb::Vec3>> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    const auto& plant = lettuce();
    std::vector<char> keep(plant.scene.face_label.size());
    double area = 0.0;
    const auto& m = plant.scene.mesh;
    for (std::size_t f = 0; f < keep.size(); ++f) {
      keep[f] = plant_label(plant.scene.face_label[f]) ? 1 : 0;
      if (keep[f]) {
        const auto& t = m.faces[f];
        area += 0.5 * (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).norm();
      }
    }
    std::vector<std::int32_t> faces;
    it = cache.emplace(n, tb::sample_faces(plant.scene, static_cast<double>(n) / area, 5, faces, &keep).points).first;
  }
  return it->second;
}

const std::vector<tb::Vec3>& points_of(const benchmark::State& state) {
  return canopy(static_cast<std::size_t>(state.range(0)));
}

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const std::vector<tb::Vec3>& points) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
  c->reserve(points.size());
  for (const auto& p : points)
    c->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  return c;
}

// The mesh of the 100k canopy, for the benchmarks of the counting steps.
const tb::PlantMesh& canopy_mesh() {
  static const tb::PlantMesh mesh = tb::area_mesh_total(canopy(100'000)).mesh;
  return mesh;
}

// --- area.mesh_total and PCL's greedy projection ---------------------------

void BM_area_mesh_total(benchmark::State& state) {
  const auto& pts = points_of(state);
  std::size_t merged = 0;
  for (auto _ : state) {
    const auto r = tb::area_mesh_total(pts);
    merged = r.mesh.stats.merged_points;
    benchmark::DoNotOptimize(r.total_leaf_area);
  }
  state.counters["merged"] = static_cast<double>(merged);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// Normals (20 nearest) and GP3 with corn-kinect's angles (surface 45°,
// triangles 10-150°), mu 2.5, search radius 8 mm, 100 neighbours.
void BM_pcl_greedy_projection(benchmark::State& state) {
  const auto cloud = to_pcl(points_of(state));
  for (auto _ : state) {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
    ne.setInputCloud(cloud);
    ne.setSearchMethod(tree);
    ne.setKSearch(20);
    ne.compute(*normals);
    pcl::PointCloud<pcl::PointNormal>::Ptr with(new pcl::PointCloud<pcl::PointNormal>);
    with->resize(cloud->size());
    for (std::size_t i = 0; i < cloud->size(); ++i) {
      auto& q = (*with)[i];
      q.x = (*cloud)[i].x, q.y = (*cloud)[i].y, q.z = (*cloud)[i].z;
      q.normal_x = (*normals)[i].normal_x, q.normal_y = (*normals)[i].normal_y, q.normal_z = (*normals)[i].normal_z;
    }
    pcl::search::KdTree<pcl::PointNormal>::Ptr tree2(new pcl::search::KdTree<pcl::PointNormal>);
    tree2->setInputCloud(with);
    pcl::GreedyProjectionTriangulation<pcl::PointNormal> gp3;
    gp3.setSearchRadius(0.008);
    gp3.setMu(2.5);
    gp3.setMaximumNearestNeighbors(100);
    gp3.setMaximumSurfaceAngle(std::numbers::pi / 4);
    gp3.setMinimumAngle(std::numbers::pi / 18);
    gp3.setMaximumAngle(5 * std::numbers::pi / 6);
    gp3.setNormalConsistency(false);
    gp3.setInputCloud(with);
    gp3.setSearchMethod(tree2);
    pcl::PolygonMesh mesh;
    gp3.reconstruct(mesh);
    benchmark::DoNotOptimize(mesh.polygons.size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// --- area.projected_grid ---------------------------------------------------

void BM_area_projected_grid(benchmark::State& state) {
  const auto& pts = points_of(state);
  for (auto _ : state) benchmark::DoNotOptimize(tb::area_projected_grid(pts).projected_leaf_area);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// The count of eq. 10 alone on the 100k canopy's mesh, at ProjAreaPrecision.
void BM_projected_grid_count(benchmark::State& state) {
  const auto& mesh = canopy_mesh().mesh;
  for (auto _ : state) benchmark::DoNotOptimize(tb::projected_grid_area(mesh, 0.001, "bench").area);
  state.counters["triangles"] = static_cast<double>(mesh.faces.size());
}

// CGAL's exact area of the union of the same projected triangles.
void BM_cgal_exact_projected_union(benchmark::State& state) {
  const auto& mesh = canopy_mesh().mesh;
  for (auto _ : state) benchmark::DoNotOptimize(tb::projected_union_area({&mesh}));
  state.counters["triangles"] = static_cast<double>(mesh.faces.size());
}

// --- volume.tetra_grid -----------------------------------------------------

void BM_volume_tetra_grid(benchmark::State& state) {
  const auto& pts = points_of(state);
  tb::TetraGridOptions delaunay;  // the README's timings: the Delaunay set
  delaunay.tetrahedra = 0;
  for (auto _ : state) benchmark::DoNotOptimize(tb::volume_tetra_grid(pts, delaunay).volume);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// The tetrahedra and the count of eq. 11 alone, on the 100k canopy's mesh
// vertices; range(0): 0 Delaunay set, 1 all 4-cliques (the paper's).
void BM_tetra_union_grid(benchmark::State& state) {
  const auto& v = canopy_mesh().mesh.vertices;
  const auto which = static_cast<tb::TetraSet>(state.range(0));
  std::size_t tetrahedra = 0;
  for (auto _ : state) {
    const auto r = tb::tetra_union_grid(v, 0.008, 0.0005, which, 1e9, "bench");
    tetrahedra = r.tetrahedra;
    benchmark::DoNotOptimize(r.volume);
  }
  state.counters["tetrahedra"] = static_cast<double>(tetrahedra);
  state.counters["vertices"] = static_cast<double>(v.size());
}

// A small piece of the canopy's mesh: the vertices within 1.5 cm of the
// one nearest the canopy's top.
const std::vector<tb::Vec3>& small_piece() {
  static const std::vector<tb::Vec3> piece = [] {
    const auto& v = canopy_mesh().mesh.vertices;
    tb::Vec3 top = v[0];
    for (const auto& p : v)
      if (p.z() > top.z()) top = p;
    std::vector<tb::Vec3> out;
    for (const auto& p : v)
      if ((p - top).norm() < 0.015) out.push_back(p);
    return out;
  }();
  return piece;
}

void BM_tetra_union_grid_small_piece(benchmark::State& state) {
  const auto& v = small_piece();
  for (auto _ : state)
    benchmark::DoNotOptimize(tb::tetra_union_grid(v, 0.008, 0.0005, tb::TetraSet::Delaunay, 1e9, "bench").volume);
  state.counters["vertices"] = static_cast<double>(v.size());
}

// The naive count: every lattice point of the piece's bounding box against
// every short Delaunay tetrahedron (four orientation signs each).
void BM_naive_tetra_count_small_piece(benchmark::State& state) {
  const auto& v = small_piece();
  std::vector<std::array<std::uint32_t, 4>> tets;
  for (const auto& c : tb::delaunay_3(v).cells) {
    bool ok = true;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) ok = ok && (v[c[i]] - v[c[j]]).norm() < 0.008;
    if (ok) tets.push_back(c);
  }
  const double p = 0.0005;
  tb::Vec3 lo = v[0], hi = v[0];
  for (const auto& x : v) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  auto orient = [](const tb::Vec3& a, const tb::Vec3& b, const tb::Vec3& c, const tb::Vec3& d) {
    return (b - a).dot((c - a).cross(d - a));
  };
  for (auto _ : state) {
    std::size_t n = 0;
    for (double i = std::ceil(lo.x() / p); i <= std::floor(hi.x() / p); ++i)
      for (double j = std::ceil(lo.y() / p); j <= std::floor(hi.y() / p); ++j)
        for (double k = std::ceil(lo.z() / p); k <= std::floor(hi.z() / p); ++k) {
          const tb::Vec3 q(i * p, j * p, k * p);
          for (const auto& t : tets) {
            const tb::Vec3 &a = v[t[0]], &b = v[t[1]], &c = v[t[2]], &d = v[t[3]];
            const double s = orient(a, b, c, d);
            if (s != 0 && orient(q, b, c, d) * s >= 0 && orient(a, q, c, d) * s >= 0 && orient(a, b, q, d) * s >= 0 &&
                orient(a, b, c, q) * s >= 0) {
              ++n;
              break;
            }
          }
        }
    benchmark::DoNotOptimize(n);
  }
  state.counters["tetrahedra"] = static_cast<double>(tets.size());
}

// volume.tetra_grid on 100k points of a simulated Kinect scan of a day-70
// lettuce (leaf, stem and petiole points; a seeded subset).
void BM_volume_tetra_grid_lettuce_kinect_100k(benchmark::State& state) {
  static const std::vector<tb::Vec3> pts = [] {
    const auto s = tb::make_sample(tb::find_preset("lettuce-kinect"), 62, 1);
    std::vector<tb::Vec3> all;
    for (std::size_t i = 0; i < s.scan.size(); ++i)
      if (plant_label(s.scan.labels[i])) all.push_back(s.scan.points[i]);
    tb::Rng rng(3);
    for (std::size_t i = all.size() - 1; i > 0; --i) std::swap(all[i], all[rng.below(i + 1)]);
    all.resize(std::min<std::size_t>(all.size(), 100'000));
    return all;
  }();
  double volume = 0;
  for (auto _ : state) {
    volume = tb::volume_tetra_grid(pts).volume;
    benchmark::DoNotOptimize(volume);
  }
  state.counters["points"] = static_cast<double>(pts.size());
  state.counters["volume_cm3"] = volume * 1e6;
}

// --- volume.convex_hull and qhull ------------------------------------------

void BM_volume_convex_hull(benchmark::State& state) {
  const auto& pts = points_of(state);
  for (auto _ : state) benchmark::DoNotOptimize(tb::volume_convex_hull(pts).volume);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_pcl_convex_hull(benchmark::State& state) {
  const auto cloud = to_pcl(points_of(state));
  for (auto _ : state) {
    pcl::ConvexHull<pcl::PointXYZ> hull;
    hull.setInputCloud(cloud);
    hull.setComputeAreaVolume(true);
    hull.setDimension(3);
    pcl::PointCloud<pcl::PointXYZ> out;
    {
      const QuietStderr quiet;
      hull.reconstruct(out);
    }
    benchmark::DoNotOptimize(hull.getTotalVolume());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// --- volume.alpha_shape and qhull's concave hull ----------------------------

void BM_volume_alpha_shape(benchmark::State& state) {
  const auto& pts = points_of(state);
  for (auto _ : state) benchmark::DoNotOptimize(tb::volume_alpha_shape(pts).volume);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// PCL's ConcaveHull gives the alpha shape's boundary, no volume: the same
// Delaunay work, timed as the nearest PCL equivalent.
void BM_pcl_concave_hull(benchmark::State& state) {
  const auto cloud = to_pcl(points_of(state));
  for (auto _ : state) {
    pcl::ConcaveHull<pcl::PointXYZ> hull;
    hull.setInputCloud(cloud);
    hull.setAlpha(0.02);
    hull.setDimension(3);
    pcl::PointCloud<pcl::PointXYZ> out;
    hull.reconstruct(out);
    benchmark::DoNotOptimize(out.size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

}  // namespace

BENCHMARK(BM_area_mesh_total)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_pcl_greedy_projection)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_area_projected_grid)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_projected_grid_count)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_cgal_exact_projected_union)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_volume_tetra_grid)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_tetra_union_grid)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_tetra_union_grid_small_piece)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_naive_tetra_count_small_piece)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_volume_tetra_grid_lettuce_kinect_100k)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_volume_convex_hull)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_pcl_convex_hull)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_volume_alpha_shape)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_pcl_concave_hull)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
