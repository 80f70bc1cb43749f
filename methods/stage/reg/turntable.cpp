#include "methods/stage/reg/turntable.hpp"

#include <fmt/format.h>

#include "core/sample.hpp"

namespace tb {
namespace {

constexpr const char* kId = "reg.turntable";

}  // namespace

const OptionTable<TurntableMergeOptions>& TurntableMergeOptions::table() {
  static const auto t = OptionTable<TurntableMergeOptions>().include(CropOptions::table());
  return t;
}

Stage reg_turntable_stage() {
  return make_stage<TurntableMergeOptions>(
      {.id = kId,
       .citation = {"corn-tof", "2.1.3; lettuce-kinect 2.2; corn-kinect (Materials and Methods)"},
       .summary = "each view moved by its reported pose (table angle about the calibrated axis) and merged"},
      [](Sample& sample, const TurntableMergeOptions& o, StageReport& report) {
        require_views(sample, kId);
        const TurntableRegion crop = o.crop();
        check_region(crop, kId, "crop");
        const auto poses = reported_poses(sample.views);
        sample.cloud = merge_views(sample.views, poses, crop);
        sample.mesh.reset();
        report.values["views"] = static_cast<double>(sample.views.size());
        report.values["points"] = static_cast<double>(sample.cloud.size());
        std::string note = fmt::format("{}: {} views merged, {} points", kId, sample.views.size(), sample.cloud.size());
        if (const auto r = registration_residual(sample.views, poses, crop)) {
          put_residual(report, *r, "");
          note += "; residual against the true poses: " + residual_text(*r);
        }
        report.notes.push_back(note);
      });
}

}  // namespace tb
