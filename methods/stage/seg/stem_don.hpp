// seg.stem_don: mvs-ornamentals' stem removal by difference of normals
// (II-E, eq. 1, Fig. 4; parameters III-B). Leaves are locally flat, stems
// are cylinders: a normal estimated at a small and at a large support
// radius agrees on a leaf and differs on a stem. Per point p (eq. 1)
//
//   DoN(p, r1, r2) = || n(p, r1) - n(p, r2) || / 2,
//
// n(p, r) the PCA normal of the points within r of p, n(p, r2) reversed
// first when n(p, r1) . n(p, r2) < 0 (II-E). DoN lies in [0, sqrt(2)/2] and
// the paper normalises it to [0, 1] before thresholding (III-B), i.e. it is
// divided by sqrt(2)/2. Then (II-E, Fig. 4):
//   (b, c) DoN >= threshold: stem candidates (c); the rest leaf candidates (b);
//   (d, e) Euclidean clusters of the leaf candidates with radius r3; those
//          with fewer than 200 points are stem fragments (e), removed;
//   (f)    fill-back: every point of (c) within r4 of a point of (d) goes
//          back to the canopy (the paper: "traverse each point on the
//          remaining point cloud, and conduct a search on the removed part
//          of plant by DoN for points within a radius r4"): one traversal,
//          from (d), over the DoN-removed points (c) only; the fragments (e)
//          lie farther than r3 = r4 from (d) by construction.
//   (g)    stem = everything else: (c) not filled back, plus (e).
// Parameters (III-B): r1 = 2 x the average point distance, r2 = 2 r1,
// r3 = r4 = r2, threshold 0.03 for Maranta arundinacea and 0.09 for
// Dieffenbachia picta, clusters < 200 points removed (II-E).
//
// Where the paper is silent (ours):
//   average point distance: read as the step of the sampling, 1 / sqrt of
//       the surface density, estimated at every point from the distance
//       r10 to its 10th nearest other point as r10 sqrt(pi / 10) and
//       averaged (options.spacing = 0 measures it; > 0 gives it). On a
//       square grid of step h it is about h; on random points it is about
//       twice the mean nearest-neighbour distance. With the nearest-
//       neighbour distance instead, r1 = 2 spacings holds ~3 points on
//       random samples and our synthetic Maranta (maranta-mvs) keeps 0.5 %
//       of its points after the DoN at 0.03 (the paper: 19.4 %), every
//       cluster then falls under 200 points and nothing is left; with this
//       reading it keeps 3.8 %, and the canopy after fill-back 17 % of the
//       leaf points (the paper: 97.4 %); at 0.09 (Dieffenbachia's) 99 %
//       (tests/methods/stage/seg/stem_don_test.cpp). The synthetic MVS noise
//       (0.5 mm at ~1 mm spacing) is what the 0.03 does not survive.
//   normals: PCA over every point within r (itself included, strict <),
//       as PCL's NormalEstimation with a search radius; a point with fewer
//       than 3 points within r1 or r2 has no normal and counts as a stem
//       candidate (not flat); fill-back can return it.
//   default threshold: 0.03, the Maranta value (the paper's worked example,
//       Fig. 4 and 11, and its densest cloud); the stage uses 0.09 when the
//       sample's species names Dieffenbachia and no threshold is set.
//   the threshold compares the normalised DoN (normalized = true) as III-B
//       says; normalized = false compares eq. 1's value.
//   fill_passes > 1 repeats the fill-back from the grown canopy (the
//       paper's is one pass, the default).
//
// Implementation: points ordered along a Morton curve (locality:
// MortonPointIndex), one radius search at r2 per point gives both scales'
// covariances, TBB over points; clusters by a concurrent union-find over r3
// neighbours (the partition does not depend on thread timing); fill-back by
// a nearest neighbour query per candidate into a k-d tree of the canopy.
// O(n log n) searches, each over ~pi (r2 / spacing)^2 neighbours on a
// surface.
// remove_stems_don_pcl is the same pipeline from PCL's NormalEstimation,
// DifferenceOfNormalsEstimation, EuclideanClusterExtraction and
// KdTreeFLANN, the reference the tests and benchmarks compare with.
//
// Preconditions: finite points, at least min_cluster of them (fewer: every
// leaf cluster would be removed), not all coincident. Throws tb::Error
// naming the value otherwise. Deterministic.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"

namespace tb {

struct StemDonOptions {
  double spacing = 0.0;     // m, average point distance; 0 = measured (sampling step, see above)
  double r1_factor = 2.0;   // r1 = r1_factor x spacing
  double r2_factor = 2.0;   // r2 = r2_factor x r1
  double threshold = 0.03;  // DoN >= threshold: stem candidate (III-B: 0.03 Maranta, 0.09 Dieffenbachia)
  bool normalized = true;   // threshold the DoN divided by its maximum sqrt(2)/2
  int min_cluster = 200;    // leaf-candidate clusters with fewer points are removed
  double r3_factor = 1.0;   // r3 = r3_factor x r2, clustering radius
  double r4_factor = 1.0;   // r4 = r4_factor x r2, fill-back radius; 0 = no fill-back
  int fill_passes = 1;      // fill-back traversals (the paper: 1)
  [[nodiscard]] static const OptionTable<StemDonOptions>& table();
};

// What the stem removal separated; indices into the input points.
struct StemDonResult {
  std::vector<std::size_t> leaf;  // ascending: the canopy (Fig. 4 f)
  std::vector<std::size_t> stem;  // ascending: the rest (Fig. 4 g)
  // Per input point, the thresholded DoN (normalised when options say so);
  // NaN where a normal is undefined.
  std::vector<float> don;
  double spacing = 0.0;                  // m, the average point distance used
  double r1 = 0.0, r2 = 0.0, r3 = 0.0, r4 = 0.0;  // m
  std::size_t don_leaf = 0;              // leaf candidates after DoN (Fig. 4 b)
  std::size_t undefined_normals = 0;     // points without a normal at r1 or r2 (stem candidates)
  std::size_t fragments_removed = 0;     // points of leaf-candidate clusters < min_cluster (Fig. 4 e)
  std::size_t clusters_kept = 0;         // leaf-candidate clusters of >= min_cluster points
  std::size_t clusters_removed = 0;      // leaf-candidate clusters of < min_cluster points
  std::size_t filled_back = 0;           // DoN stem candidates returned to the canopy (Fig. 4 c -> f)
};

// The average point distance as read above: the mean over the points of
// r10 sqrt(pi / 10), r10 the distance to the 10th nearest other point, m
// (an 11-NN query per point). Throws tb::Error naming `who` with
// fewer than 11 points.
[[nodiscard]] double mean_point_spacing(std::span<const Vec3> points, const std::string& who);

// Eq. 1 per point at radii r1 < r2 (m), divided by sqrt(2)/2 when
// `normalized`; NaN where fewer than 3 points lie within r1 or r2.
[[nodiscard]] std::vector<float> difference_of_normals(std::span<const Vec3> points, double r1, double r2,
                                                       bool normalized);

// The whole stem removal (II-E) with our k-d tree + TBB implementation.
[[nodiscard]] StemDonResult remove_stems_don(std::span<const Vec3> points, const StemDonOptions& options = {});

// The same with PCL's classes (float coordinates about the centroid);
// the result agrees with remove_stems_don up to float rounding at the
// radius and threshold boundaries.
[[nodiscard]] StemDonResult remove_stems_don_pcl(std::span<const Vec3> points, const StemDonOptions& options = {});

// The catalogue entry (methods/stage/catalogue.cpp): the cloud becomes the
// canopy (leaf points), parts["stem"] (kPartStem) the stem points, both with
// their attributes (true labels included). It does not separate leaves (the
// clusters it finds are not leaves: touching leaves share one);
// seg.overlap_curvature and seg.region_growing do.
[[nodiscard]] Stage seg_stem_don_stage();

}  // namespace tb
