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
      p.summary = "18 Kinect v2 views on a turntable: merge, HSI plant segmentation, MIE and MLS denoising, pot cone, "
                  "heights, total and projected leaf area, volume";
      p.steps = {
          {"reg.turntable", {}, false, true},
          {"filter.hsi_plant", {}, false, false},
          {"filter.mie", {}, false, false},
          {"smooth.mls", {{"radius", "0.01"}}, false, false},
          {"seg.pot_cone", {}, false, false},
      };
      p.measures = {{"height.relative", {}},      {"height.absolute_soil", {}}, {"height.absolute_plant_bottom", {}},
                    {"area.mesh_total", {}},      {"area.projected_grid", {}},  {"volume.tetra_grid", {}}};
      p.choices = {
          "views merged with the rig's reported poses (the paper registers with markers, 2.2; no ICP is printed)",
          "filter.mie is our stand-in for the unpublished multi-view interference elimination (IterationTimes 6)",
          "MLS and MIE act on the plant points only; the non-plant points keep their positions for the pot fit"};
      v.push_back(std::move(p));
    }
    {
      Pipeline p;
      p.name = "eggplant-lw";
      p.level = Level::Leaf;
      p.citation = {"eggplant-lw", "2.1-2.2"};
      p.summary = "hand-segmented Kinect leaves: radius outlier removal and MLS smoothing (PCL tutorials, refs. 43-44), "
                  "then the length and width methods";
      p.steps = {{"filter.radius_outlier", {{"radius", "0.01"}}, false, false}, {"smooth.mls", {}, false, false}};
      p.measures = {{"lw.cross_section", {}}, {"lw.cutting_plane", {}}, {"lw.geodesic_dijkstra", {}},
                    {"lw.geodesic_astar", {}}, {"lw.chord", {}}};
      p.choices = {"radius outlier and MLS parameters are not printed (ours): outlier radius 0.01 m with 5 "
                   "neighbours, 3-4 Kinect v2 pixel spacings at 1 m (the stage's 5 mm default removed 25 % of these "
                   "leaves' points, their edges, and shortened the geodesic lengths by 6 %); MLS radius 0.01 m "
                   "(lettuce-kinect's MlsRadius)",
                   "key points stay those the operator picked on the raw leaf"};
      v.push_back(std::move(p));
    }
    return v;
  }();
  return pipelines;
}

}  // namespace tb
