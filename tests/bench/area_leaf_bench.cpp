// What the leaf area and perimeter methods (area.gpt_mesh,
// perimeter.boundary_edges, area.projection_2d, area.facet_delaunay,
// area.boundary_polygon; themselves timed as catalogue/<id> in
// catalogue_bench.cpp on the same leaf) should be compared with, at 10k, 100k
// and 1M points; run both in one invocation to compare:
//   gpt_mesh         PCL's NormalEstimation (k 20) + GreedyProjection on the
//                    raw cloud (no down-sampling or smoothing; radius 10
//                    spacings, mu 5, 100 neighbours): what the method does
//                    without its pre-processing
//   boundary_edges   its boundary pass (mesh_boundary: sorted edge keys plus
//                    the OpenMesh loops) against a std::map edge count on the
//                    same GPT mesh, built outside the timed loop
//   projection_2d    CGAL's 2-D convex hull area of the same PCA-projected
//                    points (the outline a hull would give)
//   facet_delaunay   one CGAL 2-D Delaunay triangulation of all the
//                    PCA-projected points with its area sum: the floor of a
//                    method whose per-facet Delaunay is its last step; and
//                    a 50k-point leaf (the paper: 11.4 s per leaf)
//   boundary_polygon the PCA frame every polygon pays for
// The shared bench leaf (tests/support/bench_samples.hpp).
#include <benchmark/benchmark.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <pcl/common/io.h>
#include <pcl/features/normal_3d.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/gp3.h>

#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include "methods/common/sampling_spacing.hpp"
#include "methods/perimeter/boundary_edges.hpp"
#include "methods/area/boundary_polygon.hpp"
#include "methods/area/facet_delaunay.hpp"
#include "methods/area/gpt_mesh.hpp"
#include "methods/area/projection_2d.hpp"
#include "methods/common/pca.hpp"
#include "methods/lw/boundary_polygon.hpp"
#include "support/bench_samples.hpp"

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

// The shared bench leaf (tests/support/bench_samples.hpp): 20 x 8 cm, bent
// onto R = 0.2 m, 35 deg, 0.5 mm noise.
const tb::Sample& leaf(std::size_t n) { return tb::test::bench_leaf(n); }

const tb::PointCloud& cloud_of(const benchmark::State& state) {
  return leaf(static_cast<std::size_t>(state.range(0))).cloud;
}

// The points in the leaf's PCA plane, as CGAL points (outside the loop).
std::vector<K::Point_2> projected(const tb::PointCloud& c) {
  const auto frame = tb::pca_frame(c.points, "bench");
  std::vector<K::Point_2> out;
  out.reserve(c.size());
  for (const auto& p : c.points) {
    const tb::Vec3 d = p - frame.centroid;
    out.emplace_back(d.dot(frame.axis(0)), d.dot(frame.axis(1)));
  }
  return out;
}

void BM_pcl_normals_gp3_raw(benchmark::State& state) {
  const auto& c = cloud_of(state);
  const double spacing = tb::sampling_spacing(c.points, "bench");
  const auto frame = tb::pca_frame(c.points, "bench");
  pcl::PointCloud<pcl::PointXYZ>::Ptr xyz(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : c.points) {
    const tb::Vec3 q = p - frame.centroid;
    xyz->push_back(pcl::PointXYZ(float(q.x()), float(q.y()), float(q.z())));
  }
  for (auto _ : state) {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    ne.setInputCloud(xyz);
    ne.setSearchMethod(tree);
    ne.setKSearch(20);
    pcl::PointCloud<pcl::Normal> normals;
    ne.compute(normals);
    pcl::PointCloud<pcl::PointNormal>::Ptr with(new pcl::PointCloud<pcl::PointNormal>);
    pcl::concatenateFields(*xyz, normals, *with);
    pcl::GreedyProjectionTriangulation<pcl::PointNormal> gp3;
    pcl::search::KdTree<pcl::PointNormal>::Ptr tree2(new pcl::search::KdTree<pcl::PointNormal>);
    gp3.setSearchRadius(10 * spacing);
    gp3.setMu(5);
    gp3.setMaximumNearestNeighbors(100);
    gp3.setMaximumSurfaceAngle(std::numbers::pi / 4);
    gp3.setMinimumAngle(std::numbers::pi / 18);
    gp3.setMaximumAngle(5 * std::numbers::pi / 6);
    gp3.setNormalConsistency(false);
    gp3.setInputCloud(with);
    gp3.setSearchMethod(tree2);
    std::vector<pcl::Vertices> polygons;
    gp3.reconstruct(polygons);
    benchmark::DoNotOptimize(polygons.size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// The boundary pass alone on the method's GPT mesh.
void BM_mesh_boundary(benchmark::State& state) {
  const auto mesh = tb::area_gpt_mesh(cloud_of(state)).mesh;
  for (auto _ : state) benchmark::DoNotOptimize(tb::mesh_boundary(mesh).length);
  state.counters["faces"] = static_cast<double>(mesh.faces.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(mesh.faces.size()));
}

// The naive equivalent: every edge into a std::map, the ones seen once summed.
void BM_map_edge_count(benchmark::State& state) {
  const auto mesh = tb::area_gpt_mesh(cloud_of(state)).mesh;
  for (auto _ : state) {
    std::map<std::pair<int, int>, int> count;
    for (const auto& f : mesh.faces)
      for (int k = 0; k < 3; ++k) ++count[std::minmax(f[k], f[(k + 1) % 3])];
    double length = 0;
    for (const auto& [e, n] : count)
      if (n == 1) length += (mesh.vertices[e.first] - mesh.vertices[e.second]).norm();
    benchmark::DoNotOptimize(length);
  }
  state.counters["faces"] = static_cast<double>(mesh.faces.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(mesh.faces.size()));
}

void BM_cgal_convex_hull_area(benchmark::State& state) {
  const auto pts = projected(cloud_of(state));
  for (auto _ : state) {
    std::vector<K::Point_2> hull;
    CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
    double twice = 0;
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const auto &p = hull[i], &q = hull[(i + 1) % hull.size()];
      twice += p.x() * q.y() - q.x() * p.y();
    }
    benchmark::DoNotOptimize(twice);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_area_facet_delaunay(benchmark::State& state) {
  const auto& c = cloud_of(state);
  for (auto _ : state) benchmark::DoNotOptimize(tb::area_facet_delaunay(c).leaf_area);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_cgal_delaunay_2_area(benchmark::State& state) {
  const auto pts = projected(cloud_of(state));
  for (auto _ : state) {
    CGAL::Delaunay_triangulation_2<K> dt(pts.begin(), pts.end());
    double area = 0;
    for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) area += dt.triangle(f).area();
    benchmark::DoNotOptimize(area);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_pca_frame(benchmark::State& state) {
  const auto& c = cloud_of(state);
  for (auto _ : state) benchmark::DoNotOptimize(tb::pca_frame(c.points, "bench").centroid);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

}  // namespace

// Raw PCL GPT at 1M points takes minutes on two cores (performance.md: 2.3 s
// per 100k at 100 neighbours); it is measured to 100k.
BENCHMARK(BM_pcl_normals_gp3_raw)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_mesh_boundary)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_map_edge_count)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_cgal_convex_hull_area)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_area_facet_delaunay)
    ->Arg(10'000)
    ->Arg(50'000)
    ->Arg(100'000)
    ->Arg(1'000'000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_cgal_delaunay_2_area)->Arg(10'000)->Arg(50'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_pca_frame)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
