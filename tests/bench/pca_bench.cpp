// PCL's covariance and eigen solver doing the work of lw.pca_box and
// angle.pca_normal (mvs-ornamentals II-G-2) at 10k, 100k and 1M points; the
// methods are catalogue/lw.pca_box and catalogue/angle.pca_normal
// (catalogue_bench.cpp, the same leaf): both are two streaming passes, so
// the ratio to PCL is the number to watch (--benchmark_filter='pca').
// reg.principal_axis (corn-kinect's turn of the principal component onto z)
// beside the same work in PCL: covariance, eigenvectors, every point moved
// (pcl::transformPointCloud); --benchmark_filter='principal_axis'.
#include <benchmark/benchmark.h>

#include <map>
#include <pcl/common/centroid.h>
#include <pcl/common/eigen.h>
#include <pcl/common/transforms.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "methods/angle/pca_normal.hpp"
#include "methods/lw/pca_box.hpp"
#include "methods/stage.hpp"
#include "core/sample.hpp"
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

// The stage on a copy of the bench leaf (the copy is outside the timed loop).
void BM_reg_principal_axis(benchmark::State& state) {
  tb::Sample base;
  base.cloud = leaf(static_cast<std::size_t>(state.range(0)));
  const tb::Stage& stage = tb::builtin_stages().get("reg.principal_axis");
  for (auto _ : state) {
    state.PauseTiming();
    tb::Sample s = base;
    state.ResumeTiming();
    benchmark::DoNotOptimize(tb::apply_stage(stage, s, tb::StageCall{}));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// PCL: mean and covariance in one pass, eigen33, the rotation of the largest
// eigenvector onto z about the centroid, pcl::transformPointCloud.
void BM_pcl_principal_axis(benchmark::State& state) {
  const auto& c = leaf(static_cast<std::size_t>(state.range(0)));
  pcl::PointCloud<pcl::PointXYZ> cloud, out;
  for (const auto& p : c.points) cloud.push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  for (auto _ : state) {
    Eigen::Matrix3f cov;
    Eigen::Vector4f mean;
    pcl::computeMeanAndCovarianceMatrix(cloud, cov, mean);
    Eigen::Matrix3f vectors;
    Eigen::Vector3f values;
    pcl::eigen33(cov, vectors, values);  // ascending: column 2 is the largest
    Eigen::Vector3f axis = vectors.col(2);
    if (axis.z() < 0.0f) axis = -axis;
    Eigen::Affine3f t = Eigen::Affine3f::Identity();
    t.linear() = Eigen::Quaternionf::FromTwoVectors(axis, Eigen::Vector3f::UnitZ()).toRotationMatrix();
    t.translation() = -(t.linear() * mean.head<3>());
    pcl::transformPointCloud(cloud, out, t);
    benchmark::DoNotOptimize(out.points.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

BENCHMARK(BM_reg_principal_axis)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_pcl_principal_axis)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_pcl_pca_box)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
