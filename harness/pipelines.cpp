// The built-in pipelines, one per paper: the paper's sequence of stages with
// its printed parameters, then its measurements (methods.md, "Stages that
// turn raw scans into leaves"). Where a paper's order or a parameter is not
// printed, `choices` says what we chose.
#include "harness/pipeline.hpp"

namespace tb {

const std::vector<Pipeline>& builtin_pipelines() {
  static const std::vector<Pipeline> pipelines = [] {
    std::vector<Pipeline> v;
    {
      Pipeline p;
      p.name = "lettuce-kinect";
      p.citation = {"lettuce-kinect", "2.2-2.6"};
      p.summary = "18 Kinect views on a turntable, HSI plant segmentation, pot cone, heights, area and volume";
      p.steps = {
          {"filter.hsi_plant", {}, false, false},
          {"seg.pot_cone", {}, false, false},
      };
      p.measures = {{"height.relative", {}},      {"height.absolute_soil", {}}, {"height.absolute_plant_bottom", {}},
                    {"area.mesh_total", {}},      {"area.projected_grid", {}},  {"volume.tetra_grid", {}}};
      p.choices = {"stages run on the merged scan a dataset row gives (no raw views in this dataset kind yet)"};
      v.push_back(std::move(p));
    }
    return v;
  }();
  return pipelines;
}

}  // namespace tb
