// Presets: one per paper experiment, each a way of drawing plants (or single
// leaves) and the sensor set-up that scanned them. A preset is data: a crop
// file (synthetic/crop_file.hpp; the six built-in ones are
// synthetic/crops/<name>.yaml, built into the binary). A preset turns a
// sample index and a seed into a SyntheticSample: the true model, its scan
// in the turntable frame, and the truth of the plant and of each leaf.
// Writing the dataset directory is the harness's (harness/synth.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "synthetic/leaf_crops.hpp"
#include "synthetic/plant.hpp"
#include "synthetic/sensor_turntable.hpp"

namespace tb {

enum class SensorKind { KinectV2, Sr4000, Mvs, Ideal };
[[nodiscard]] std::string_view sensor_name(SensorKind sensor) noexcept;  // "kinect_v2", "sr4000", "mvs", "ideal"
// Throws tb::Error (Usage) listing the known names.
[[nodiscard]] SensorKind parse_sensor(std::string_view name);

// Everything the generator uses to draw a preset's samples; each field is a
// key of the crop file, declared once with its meaning, unit, valid range
// and source in crop_file.cpp's key table (`traitbench crop show NAME`).
struct Preset {
  std::string name;         // also seeds every draw: a renamed copy draws other samples
  std::string description;  // one line, with its paper and section
  std::string species;
  bool plants = true;       // whole plants (leaf and plant rows) or single leaves (leaf rows only)
  int count = 1;            // the paper's sample count
  SensorKind sensor = SensorKind::KinectV2;  // the paper's sensor
  // The manifest's `group` of every sample; with plant.leaf_counts of more
  // than one entry "<group>_<k>" (k its 1-based position), with plant.days
  // "<group>_<day>".
  std::string group;

  // Plants: the architecture (plant.hpp's PlantKind: stem, pot, phyllotaxis),
  // and per sample i entry i mod size of the leaf counts (empty: the
  // architecture's own range) and, lettuce only, of the days after sowing.
  PlantKind architecture = PlantKind::Maize;
  std::vector<int> leaf_counts;
  std::vector<int> days;
  LeafRange outer_leaf_length{0.06, 0.16};  // lettuce only: PlantDraw::outer_leaf_length
  bool separate_leaves = false;  // PlantSpec::separate_leaves: turn leaves that cross an earlier one
  // Single leaves: a leaf whose blade faces the camera by more than this is
  // drawn again (eggplant-lw 2.1 selected unoccluded leaves).
  double face_camera_within_deg = 60.0;

  LeafRanges leaf;  // every leaf's ranges (lettuce: length and elevation follow the day instead)
  // Depth cameras (kinect_v2, sr4000): the turntable set-up; another depth
  // sensor than rig.camera stands at least 0.2 m beyond its minimum range.
  TurntableRig rig;
  std::string rig_source;   // where the rig's numbers come from
  double crop_radius = 0.4;  // m: depth-camera and ideal scans keep points within it of the axis
  // Multi-view stereo: cameras aimed at target_height_fraction of the
  // plant's top, from max(min_distance, distance_per_height x top).
  double mvs_target_height_fraction = 0.5;
  double mvs_distance_per_height = 1.5;
  double mvs_min_distance = 0.6;  // m
  double mvs_crop_radius = 0.4;   // m
  // The reconstruction itself (sensor_mvs.hpp's MvsOptions, same defaults):
  // candidate samples per m^2 before holes, Gaussian noise per axis, the
  // leaves' thickening, the texture contrast at which 63 % of samples
  // survive (lower: fewer holes), and the cameras of each of the two rings.
  double mvs_density = 1e6;                // 1/m^2
  double mvs_noise_sd = 0.0005;            // m
  double mvs_leaf_thickening = 0.0003;     // m
  double mvs_contrast_reference = 0.02;
  int mvs_cameras_per_ring = 24;
};

// The built-in presets (synthetic/crops/*.yaml, in their listed order).
[[nodiscard]] std::span<const Preset> all_presets();
// Throws tb::Error (Usage) listing the known presets.
[[nodiscard]] const Preset& find_preset(std::string_view name);

struct SyntheticSample {
  std::string id;       // "lettuce-kinect_0003"
  std::string group;    // the paper's grouping: "day_35", "sample_1", ...
  PlantModel model;     // single-leaf presets: one leaf, no stem or pot
  SensorKind sensor;
  // The scan in the turntable frame (z up, origin on the table's centre),
  // cropped to the set-up as the papers' pass-through filters do: within
  // 0.4 m of the axis, z in [-0.01, 2] m (the floor, 3 cm below the table's
  // top, is cut; flying pixels and backdrop points inside the box stay).
  // Labels are organ labels (scene.hpp).
  PointCloud scan;
  std::vector<TurntableView> views;  // depth-camera presets: every view (camera frame, poses)
};

struct SampleOptions {
  std::optional<SensorKind> sensor;  // override the preset's
  double pose_rotation_error_deg = 0.0;  // reported poses of depth-camera views
  double pose_translation_error = 0.0;   // m
  bool keep_views = false;               // keep the per-view frames in SyntheticSample::views
  // For sweeps (ours): the ideal sensor's density, points per m² (default
  // 1e6, one per mm²); Gaussian noise added to every scanned point, sd per
  // axis, m (isotropic: the ideal sensor has no ray direction); a random
  // fraction of the points kept. All seeded from the sample's seed.
  double ideal_density = 1e6;
  double extra_noise_sd = 0.0;
  double keep_fraction = 1.0;
};

// Sample `index` of the preset: deterministic in (preset, index, seed),
// whatever else runs.
[[nodiscard]] SyntheticSample make_sample(const Preset& preset, int index, std::uint64_t seed,
                                          const SampleOptions& options = {});

// The leaf traits written for leaf rows, and the plant traits for plant rows.
[[nodiscard]] std::span<const Trait> leaf_row_traits() noexcept;
[[nodiscard]] std::span<const Trait> plant_row_traits() noexcept;

}  // namespace tb
