// The built-in pipelines, one per paper: the paper's sequence of stages with
// its printed parameters, then its measurements (methods.md, "Stages that
// turn raw scans into leaves"). Where a paper's order or a parameter is not
// printed, `choices` says what we chose.
#include "harness/pipeline.hpp"

#include <fmt/format.h>

namespace tb {
namespace {

// filter.box keeping |x|, |y| <= half_width and z in [z_min, z_max] (m).
PipelineStep box_step(double half_width, double z_min, double z_max) {
  const auto v = [](double x) { return fmt::format("{}", x); };
  return {"filter.box",
          {{"x_min", v(-half_width)}, {"x_max", v(half_width)}, {"y_min", v(-half_width)}, {"y_max", v(half_width)},
           {"z_min", v(z_min)}, {"z_max", v(z_max)}},
          false,
          false};
}

}  // namespace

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
          box_step(0.4, -0.01, 2),
          {"filter.hsi_plant", {}, false, false},
          {"filter.mie", {}, false, false},
          {"smooth.mls", {{"radius", "0.01"}}, false, false},
          {"seg.pot_cone", {}, false, false},
      };
      p.measures = {{"height.relative", {}},      {"height.absolute_soil", {}}, {"height.absolute_plant_bottom", {}},
                    {"area.mesh_total", {}},      {"area.projected_grid", {}},  {"volume.tetra_grid", {}}};
      p.choices = {
          "views merged with the rig's reported poses (the paper registers with markers, 2.2; no ICP is printed)",
          "a box keeps the turntable's surroundings (0.4 m from the axis, z from -0.01 m): the paper does not say how "
          "the room was removed, and the pot fit needs it gone (the synthetic merged scans are cropped the same way)",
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
    {
      Pipeline p;
      p.name = "mvs-ornamentals";
      p.citation = {"mvs-ornamentals", "II-D to II-G, III-B, III-C"};
      p.summary = "multi-view-stereo cloud of a potted plant: box, colour and radius filters, stem removal by "
                  "difference of normals, overlap removal by curvature, region growing into leaves; then length, "
                  "width, inclination and area per leaf";
      p.steps = {
          box_step(0.25, 0.172, 0.672),
          {"filter.colour", {}, false, false},
          {"filter.radius_outlier", {}, false, false},
          {"seg.stem_don", {}, false, false},
          {"seg.overlap_curvature", {}, false, false},
          {"seg.region_growing", {}, false, false},
      };
      p.measures = {{"lw.pca_box", {}}, {"angle.pca_normal", {}}, {"area.facet_delaunay", {}},
                    {"area.projection_2d", {}}, {"area.gpt_mesh", {}}};
      p.choices = {"the paper's 0.5 m cube sits on the pot's rim (z from 0.172 m, 2 mm above our pots' rim) and is "
                   "centred on the stem (ours: the paper does not say where its cube is)",
                   "the DoN threshold default is the stage's; experiments set 0.03 (Maranta) or 0.09 (Dieffenbachia)"};
      v.push_back(std::move(p));
    }
    {
      Pipeline p;
      p.name = "corn-tof";
      p.citation = {"corn-tof", "2.1-2.4, 3.1-3.4"};
      p.summary = "72 SR4000 views on a turntable: per-view statistical filter, rotation by the acquisition angle, "
                  "ICP, merged statistical filter, slice / ellipse stem, leaf cutting, MLS per leaf; then stem axes "
                  "and height, leaf length, area and angle";
      p.steps = {
          {"filter.statistical_outlier", {{"k", "10"}, {"alpha", "10"}}, true, false},
          {"reg.turntable", {}, false, true},
          {"reg.icp", {}, false, true},
          box_step(0.4, 0.172, 2),
          {"filter.statistical_outlier", {{"k", "30"}, {"alpha", "0.05"}}, false, false},
          {"seg.corn_leaf_cut", {}, false, false},
          {"smooth.mls", {{"radius", "0.05"}}, false, false, true},
      };
      p.measures = {{"stem.slice_ellipse", {}}, {"height.stem", {}},     {"lw.boundary_polygon", {}},
                    {"area.boundary_polygon", {}}, {"angle.ransac_plane", {}}, {"angle.skeleton", {}}};
      p.choices = {"the plant is cut from the pot by a box above the pot's rim (corn-tof's frame has its origin at "
                   "the pot's top, p0; the paper does not say how the pot was removed): in our corn-tof-v3 scenes the "
                   "rim stands 3 cm above the soil, so the stem's hidden lowest 3 cm are lost with it",
                   "the box also drops the backdrop 0.4 m from the axis, as the synthetic merged scans are cropped"};
      v.push_back(std::move(p));
    }
    {
      Pipeline p;
      p.name = "corn-kinect";
      p.citation = {"corn-kinect", "Materials and Methods (1)-(3)"};
      p.summary = "10 Kinect v2 views on a turntable: registration (rig poses, then ICP), direct (box) and "
                  "statistical filters, bounding-box simplification at 0.0078, the stem as the points inside the "
                  "stalk's fitted ellipse, region growing of the rest into leaves; then plant height, stalk axes, "
                  "leaf area and perimeter";
      p.steps = {
          {"reg.turntable", {}, false, true},
          {"reg.icp", {{"sequential", "false"}}, false, true},
          box_step(0.7, 0.252, 3),
          {"filter.statistical_outlier", {{"k", "30"}, {"alpha", "1"}}, false, false},
          {"filter.voxel", {{"spacing", "0.0078"}}, false, false},
          {"seg.stem_ellipse", {}, false, false},
          {"seg.region_growing", {}, false, false},
      };
      p.measures = {{"height.extent", {}}, {"stem.ransac_ellipse", {}}, {"area.gpt_mesh", {}},
                    {"perimeter.boundary_edges", {}}};
      p.choices = {"registration by the rig's poses replaces the paper's manual four-point coarse registration",
                   "the direct filter is a box above the pot's rim (0.25 m in our corn-kinect scenes), |x|, |y| <= "
                   "0.7 m: its corners stay inside the lab wall 1 m from the axis, which the turntable frame turns "
                   "into a ring; the statistical filter's k and alpha are not printed: k = 30, alpha = 1 (ours; with the "
                   "stage's per-view defaults, k = 10, alpha = 10, the flying pixels between the leaves and the wall "
                   "stayed and the extent read 40 cm high; with alpha = 1 it is within 3 % on three plants)",
                   "the filters run on the merged cloud: per view they would need each view's own frame",
                   "ICP aligns each view to all the others (sequential = false, ours): the paper does not say how "
                   "its views were chained, and corn-tof's one-by-one scheme lets the early views' rotation drift "
                   "into every later one",
                   "the stem is every point inside the stalk ellipse grown by 2 mm, fitted on the section 2 cm above "
                   "the plant's lowest point within 5 cm of the axis (seg.stem_ellipse's defaults, ours)"};
      v.push_back(std::move(p));
    }
    {
      Pipeline p;
      p.name = "mvs-ornamentals-segmentation";
      p.citation = {"mvs-ornamentals", "II-E, II-F, III-B, III-C"};
      p.summary = "mvs-ornamentals' leaf segmentation alone, for clouds that are already the plant (labelled real "
                  "scans without colours): stem removal by difference of normals, overlap removal, region growing; "
                  "then leaf area, length and width per leaf";
      p.steps = {
          {"seg.stem_don", {}, false, false},
          {"seg.overlap_curvature", {}, false, false},
          {"seg.region_growing", {}, false, false},
      };
      p.measures = {{"area.gpt_mesh", {}}, {"area.projection_2d", {}}, {"area.facet_delaunay", {}}, {"lw.pca_box", {}}};
      p.choices = {"the II-D filters are left out: the input is the plant already (no colours to filter by)"};
      v.push_back(std::move(p));
    }
    return v;
  }();
  return pipelines;
}

}  // namespace tb
