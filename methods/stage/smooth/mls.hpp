// smooth.mls: moving least squares smoothing (Alexa et al. 2003) as the
// papers ran it through PCL's MovingLeastSquares: corn-tof 2.3.4 and 3.4
// (per leaf, "polynomial estimation", t_r = 0.05 m), lettuce-kinect 2.4.1
// (MlsRadius 0.01 m: 0.005 m left noise, 0.015 m over-smoothed), eggplant-lw
// 2.1 (PCL's resampling tutorial, ref. 44).
//
// The model is PCL 1.13's MovingLeastSquares with polynomial order 2,
// projection SIMPLE, no upsampling, for every point q of the cloud:
//   1. N = the points strictly closer than r to q (q itself included; the
//      original points, not smoothed ones).
//   2. N < 3: q is dropped from the output (PCL's performProcessing skips it);
//      here it goes to parts["mls_dropped"] instead of vanishing.
//   3. the local plane: centroid c and normal n (eigenvector of the smallest
//      eigenvalue) of the unweighted covariance of N, as PCL's
//      computeMLSSurface computes it (PCL's plane is not weighted; the
//      option weighted_plane = 1 weights it by the Gaussian below, ours);
//      m = q projected onto the plane.
//   4. N >= 6 (PCL: nr_coeff = 6 for order 2): a height field
//      w(u, v) = c0 + c1 v + c2 v^2 + c3 u + c4 u v + c5 u^2 over PCL's
//      Darboux frame at m (v = n.unitOrthogonal(), u = n x v), fitted by
//      weighted least squares, weights exp(-|x - m|^2 / h^2) with h^2 = r^2
//      (PCL computes the weight with search_radius^2, its default
//      sqr_gauss_param); the output point is m + c0 n, its normal
//      n - c3 u - c1 v, normalised.
//   5. 3 <= N < 6, order 1, or a singular fit: the output is m (on the
//      plane) with normal n, as PCL's projectQueryPoint falls back.
// Colours and labels stay with their points; normals become the MLS normals
// (normals = 1, default; oriented like the input normal where the cloud has
// normals, else towards +z; PCL's sign is arbitrary) or stay as they were.
//
// Ours: a radius search over a Morton-ordered copy (MortonPointIndex) and a TBB
// parallel loop; each point's sums run over its neighbours in the k-d tree's
// fixed traversal order, so the result is the same bit for bit whatever the
// thread count. The output keeps the input order (PCL's OpenMP variant does
// not). Differences from PCL come from PCL's float storage of the points
// (about 1e-7 relative) and its own 3x3 eigen solver: tests compare per-point
// distances, not bits. Default radius: lettuce-kinect's 0.01 m; corn-tof's
// pipeline sets 0.05.
//
// Complexity: one radius query per point and two passes over its
// neighbours, O(n k) for k neighbours per radius ball (a 100k-point leaf at
// r = 10 mm has about 5500 per ball).
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"

namespace tb {

inline constexpr const char* kPartMlsDropped = "mls_dropped";

struct MlsOptions {
  double radius = 0.01;         // m, search radius r (and h = r)
  int order = 2;                // polynomial order, 1 (plane) or 2
  bool weighted_plane = false;  // Gaussian-weighted plane PCA instead of PCL's unweighted one
  bool normals = true;          // write the MLS normals into the cloud
  [[nodiscard]] static const OptionTable<MlsOptions>& table();
};

struct MlsResult {
  PointCloud cloud;                    // the smoothed points, input order, dropped ones left out
  std::vector<std::size_t> kept;       // input index of every output point, ascending
  std::vector<std::size_t> dropped;    // input indices with fewer than 3 points in the ball, ascending
  std::size_t plane_only = 0;          // output points projected onto the plane only (step 5)
  double mean_shift = 0.0;             // m, mean distance an output point moved
  double max_shift = 0.0;              // m
};

// Throws tb::Error naming the value on options out of range, an empty cloud
// or non-finite points.
[[nodiscard]] MlsResult mls_smooth(const PointCloud& cloud, const MlsOptions& options = {});

// The catalogue entry (methods/stage/catalogue.cpp): the smoothed points
// become the cloud, the dropped ones go to parts["mls_dropped"].
[[nodiscard]] Stage smooth_mls_stage();

}  // namespace tb
