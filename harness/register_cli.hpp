// `traitbench register`: one views directory (datasets/views.hpp: synth's
// poses.csv views or real depth frames described by a views.csv) merged
// into one registered cloud by the registration stages
// (methods/stage/reg/icp.hpp), optionally with a picture of it:
//   traitbench register --views DIR --out CLOUD.ply [--axis] [--icp]
//                       [--picture FILE.png] [--set STAGE.KEY=VALUE ...]
// Stages, in this order: reg.turntable_axis (--axis: the axis estimated
// from the data) or reg.turntable, then reg.icp (--icp). --set passes an
// option to one stage: `reg.icp.max_correspondence=0.03`. The crop options
// (crop_radius, crop_z_min, crop_z_max) of the last stage decide what the
// written cloud holds; the summary printed gives the stages' notes, the
// consecutive views' alignment before and after, and the cloud's z range
// above the turntable (z = 0).
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "core/geometry.hpp"
#include "methods/options.hpp"

namespace tb {

struct RegisterOptions {
  std::filesystem::path views;    // the views directory
  std::filesystem::path out;      // PLY written (binary, metres, turntable frame)
  std::filesystem::path picture;  // PNG; empty: none
  bool estimate_axis = false;     // run reg.turntable_axis instead of reg.turntable
  bool icp = false;               // then reg.icp
  std::map<std::string, Settings> settings;  // stage id -> its options
  double alignment_distance = 0.02;          // m, consecutive-view alignment pairs within this distance
};

// Adds one `STAGE.KEY=VALUE` to `options.settings`; throws tb::Error
// (Usage) naming the text when it has no stage or no '='.
void add_register_setting(RegisterOptions& options, const std::string& text);

struct RegisterSummary {
  std::size_t views = 0, points = 0;
  double z_min = 0.0, z_max = 0.0;  // m, of the written cloud
  std::string text;                 // what the command prints
};

[[nodiscard]] RegisterSummary register_views(const RegisterOptions& options);

// A picture of a cloud: a side view (x-z, looking along +y) beside a top
// view (x-y), orthographic, points coloured by height, with a 1 cm grid
// scale; PNG bytes.
[[nodiscard]] std::string cloud_picture_png(const PointCloud& cloud, const std::string& title, int width = 1400,
                                            int height = 700);

}  // namespace tb
