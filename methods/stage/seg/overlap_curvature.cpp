#include "methods/stage/seg/overlap_curvature.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/sample.hpp"
#include "methods/stage/common/neighbourhood_pca.hpp"

namespace tb {
namespace {

constexpr const char* kId = "seg.overlap_curvature";

}  // namespace

const OptionTable<OverlapCurvatureOptions>& OverlapCurvatureOptions::table() {
  using O = OverlapCurvatureOptions;
  static const auto t =
      OptionTable<O>()
          .option("neighbours", &O::neighbours, Range::closed(3, 1000), "count",
                  "k nearest points (the point included) of the curvature's PCA", "mvs-ornamentals II-F (k = 20)")
          .option("threshold", &O::threshold, Range::open_closed(0, 1), "",
                  "points with curvature above this are overlap", "mvs-ornamentals III-C (0.3)")
          .flag("normalized", &O::normalized, "compare 3 x l3 / (l1 + l2 + l3) (1) or l3 / (l1 + l2 + l3) itself (0)",
                "ours: III-C's overlap curvatures 0.4-0.6 exceed the raw maximum 1/3, so its 0.3 is on a normalised "
                "scale");
  return t;
}

std::vector<float> point_curvature(std::span<const Vec3> points, int k, bool normalized, const std::string& who) {
  if (k < 3) fail(fmt::format("{}: the curvature needs k >= 3 neighbours, got {}", who, k));
  if (points.size() < static_cast<std::size_t>(k))
    fail(fmt::format("{}: k = {} neighbours need at least {} points, got {}", who, k, k, points.size()));
  const auto kk = static_cast<std::size_t>(k);
  const auto table = knn_with_self(points, kk);
  PcaFeatures f = pca_features(points, table, kk, kk);
  if (normalized)
    for (auto& c : f.curvature) c *= 3.0f;
  return std::move(f.curvature);
}

OverlapCurvatureResult remove_overlap_curvature(std::span<const Vec3> points, const OverlapCurvatureOptions& o) {
  OverlapCurvatureOptions::table().check(o);
  check_finite_points(points, kId);
  OverlapCurvatureResult r;
  r.curvature = point_curvature(points, o.neighbours, o.normalized, kId);
  for (std::size_t i = 0; i < points.size(); ++i)
    (r.curvature[i] > o.threshold ? r.overlap : r.kept).push_back(i);
  return r;
}

Stage seg_overlap_curvature_stage() {
  return make_stage<OverlapCurvatureOptions>(
      {.id = kId,
       .citation = {"mvs-ornamentals", "II-F, III-C"},
       .summary = "overlap removal: points whose k = 20 neighbourhood curvature l3 / (l1 + l2 + l3) (normalised) "
                  "exceeds 0.3 move to part overlap"},
      [](Sample& sample, const OverlapCurvatureOptions& o, StageReport& report) {
        const OverlapCurvatureResult r = remove_overlap_curvature(sample.cloud.points, o);
        sample.parts[kPartOverlap] = sample.cloud.subset(r.overlap);
        sample.cloud = sample.cloud.subset(r.kept);
        report.values["overlap_points"] = static_cast<double>(r.overlap.size());
        report.values["kept_points"] = static_cast<double>(r.kept.size());
        report.notes.push_back(fmt::format("{}: {} of {} points above curvature {} ({}, k = {}) moved to part '{}'",
                                           kId, r.overlap.size(), r.overlap.size() + r.kept.size(), o.threshold,
                                           o.normalized ? "normalised" : "raw", o.neighbours, kPartOverlap));
      });
}

}  // namespace tb
