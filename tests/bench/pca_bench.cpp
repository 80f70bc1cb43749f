// PCL's covariance and eigen solver doing the work of lw.pca_box and
// angle.pca_normal (mvs-ornamentals II-G-2) at 10k, 100k and 1M points; the
// methods are catalogue/lw.pca_box and catalogue/angle.pca_normal
// (catalogue_bench.cpp, the same leaf): both are two streaming passes, so
// the ratio to PCL is the number to watch (--benchmark_filter='pca').
#include <benchmark/benchmark.h>

#include <map>
#include <pcl/common/centroid.h>
#include <pcl/common/eigen.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "methods/angle/pca_normal.hpp"
#include "methods/lw/pca_box.hpp"
#include "support/bench_samples.hpp"

namespace {

// The shared bench leaf (tests/support/bench_samples.hpp): 20 x 8 cm, bent
// onto R = 0.2 m, 35 deg, 0.5 mm noise.
const tb::PointCloud& leaf(std::size_t n) { return tb::test::bench_leaf(n).cloud; }

// PCL equivalent of lw.pca_box, as a PCL user would write it without
// building a projected copy of the cloud: mean and covariance in one pass
// (pcl::computeMeanAndCovarianceMatrix), eigenvectors (pcl::eigen33), then a
// second pass for the extents. The conversion to a PCL cloud is outside the
// timed loop.
void BM_pcl_pca_box(benchmark::State& state) {
  const auto& c = leaf(static_cast<std::size_t>(state.range(0)));
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (const auto& p : c.points) cloud.push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  for (auto _ : state) {
    Eigen::Matrix3f cov;
    Eigen::Vector4f mean;
    pcl::computeMeanAndCovarianceMatrix(cloud, cov, mean);
    Eigen::Matrix3f vectors;
    Eigen::Vector3f values;
    pcl::eigen33(cov, vectors, values);
    const Eigen::Matrix3f rt = vectors.transpose();
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
    for (const auto& q : cloud) {
      const Eigen::Vector3f r = rt * (q.getVector3fMap() - mean.head<3>());
      lo = lo.cwiseMin(r);
      hi = hi.cwiseMax(r);
    }
    benchmark::DoNotOptimize(hi - lo);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

}  // namespace

BENCHMARK(BM_pcl_pca_box)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
