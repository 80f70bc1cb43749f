#include "methods/stage/seg/stem_ellipse.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "core/error.hpp"
#include "core/sample.hpp"

namespace tb {
namespace {

constexpr const char* kId = "seg.stem_ellipse";

}  // namespace

const OptionTable<StemEllipseOptions>& StemEllipseOptions::table() {
  static const auto t = OptionTable<StemEllipseOptions>().include(StalkEllipseOptions::table());
  return t;
}

StemEllipseSegmentation stem_ellipse_segmentation(std::span<const Vec3> plant, const StemEllipseOptions& o,
                                                  std::uint64_t seed) {
  StemEllipseOptions::table().check(o);
  const RansacEllipseOptions fit = o.fit();
  if (plant.empty()) fail("the plant cloud is empty");
  const StalkSection section = stalk_section(plant, fit, kId);  // stem.ransac_ellipse's section and fit
  StemEllipseSegmentation out;
  out.fit = ransac_ellipse_2d(section.xy, fit, seed);
  out.fit.section_z = section.z;
  Ellipse2 grown = out.fit.ellipse;
  grown.major += 2.0 * o.inlier_distance;
  grown.minor += 2.0 * o.inlier_distance;
  for (std::size_t i = 0; i < plant.size(); ++i)
    (grown.contains(plant[i].head<2>()) ? out.stem : out.rest).push_back(i);
  return out;
}

Stage seg_stem_ellipse_stage() {
  return make_stage<StemEllipseOptions>(
      {.id = kId,
       .citation = {"corn-kinect", "(1) Ellipse fitting of corn stalk, Fig. 7(b)"},
       .summary = "six-point least-squares conics on the stalk section; the plant points inside the best ellipse are "
                  "the stem (part stem), the rest stay for the leaves"},
      [](Sample& sample, const StemEllipseOptions& o, std::uint64_t seed, StageReport& report) {
        if ((sample.frame.up - Vec3::UnitZ()).norm() > 1e-9)
          fail(fmt::format("needs the stalk along z (z up); the sample's up is ({}, {}, {})", sample.frame.up.x(),
                           sample.frame.up.y(), sample.frame.up.z()));
        const StemEllipseSegmentation r = stem_ellipse_segmentation(sample.cloud.points, o, seed);
        sample.parts[kPartStem] = sample.cloud.subset(r.stem);
        sample.cloud = sample.cloud.subset(r.rest);
        auto& v = report.values;
        v["stem_points"] = static_cast<double>(r.stem.size());
        v["leaf_points"] = static_cast<double>(r.rest.size());
        v["section_points"] = static_cast<double>(r.fit.section_points);
        v["inliers"] = static_cast<double>(r.fit.inliers);
        v["major_axis"] = r.fit.ellipse.major;
        v["minor_axis"] = r.fit.ellipse.minor;
        v["section_z"] = r.fit.section_z;
        report.notes.push_back(fmt::format(
            "{}: stalk ellipse {:.1f} x {:.1f} mm at ({:.4f}, {:.4f}) m from {} section points at z = {:.4f} m ({} "
            "standard points); {} stem points, {} left for the leaves",
            kId, r.fit.ellipse.major * 1e3, r.fit.ellipse.minor * 1e3, r.fit.ellipse.centre.x(),
            r.fit.ellipse.centre.y(), r.fit.section_points, r.fit.section_z, r.fit.inliers, r.stem.size(),
            r.rest.size()));
      });
}

}  // namespace tb
