// `traitbench synth`: a preset's (or a crop file's) samples written as a dataset directory in
// the contract's format (design.md): manifest.csv with exact truth, and per
// sample one scan file holding every organ's points with their labels.
//   samples/<id>.ply          the scan, turntable frame, metres; label per
//                             point (synthetic/scene.hpp organ labels),
//                             colours, normals where the sensor gives them
//   manifest.csv              plant presets: one plant row per sample (the
//                             whole scan) and one leaf row per leaf seen by
//                             at least min_leaf_points points (the same file,
//                             `label` = the leaf's label: segmented perfectly),
//                             its key points as an operator picks them: the
//                             leaf's scan points nearest the true key points;
//                             single-leaf presets: leaf rows only
//   meshes/<id>.ply           --write-meshes: the true scene, face labels;
//   meshes/<id>_leaf_NN.ply   and each blade; manifest column true_mesh
//   views/<id>/view_NN.ply    --write-views (depth-camera presets): each
//   views/<id>/depth_NN.png   view's cloud in the camera frame, its 16-bit
//   views/<id>/poses.csv      depth frame (mm), and true and reported poses;
//                             plant rows then name the folder in the
//                             manifest column `views` (registration stages)
// Samples run in parallel; the bytes depend only on (preset, count, seed,
// options), not on --jobs or scheduling.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "harness/progress.hpp"
#include "synthetic/presets.hpp"

namespace tb {

struct SynthOptions {
  std::string preset;                // a built-in preset's name, unless `crop` is set
  std::optional<Preset> crop;        // a crop file's preset (load_crop_file), used instead of `preset`
  int count = 0;                     // 0: the preset's paper count
  std::uint64_t seed = 1;
  std::filesystem::path out;
  std::optional<SensorKind> sensor;  // override the preset's
  bool write_meshes = false;
  bool write_views = false;
  int jobs = 0;                      // 0: all cores
  Progress* progress = nullptr;      // a progress line, one unit per sample
  int min_leaf_points = 50;          // fewer points: the leaf was not seen (occluded); no leaf row (ours)
  double pose_rotation_error_deg = 0.0;  // of the reported view poses, for registration tests
  double pose_translation_error = 0.0;   // m
  double ideal_density = 1e6;            // points per m² of the ideal sensor
  double extra_noise_sd = 0.0;           // m, Gaussian per axis added to every scanned point
  double keep_fraction = 1.0;            // random fraction of the scanned points kept
  // What a plant row's file holds: the whole scan (pot, soil, turntable and
  // backdrop too: what a segmentation pipeline starts from), or only the
  // plant's own points (leaves, petioles, stem: segmentation assumed
  // perfect, so that plant-level methods are scored on their own).
  enum class PlantCloud { Scene, Organs } plant_cloud = PlantCloud::Scene;
};

// "scene" or "organs"; throws tb::Error (Usage) naming the value.
[[nodiscard]] SynthOptions::PlantCloud parse_plant_cloud(const std::string& text);

struct SynthSummary {
  int samples = 0;
  std::size_t plant_rows = 0, leaf_rows = 0;
  std::size_t leaves_unseen = 0;  // leaves below min_leaf_points
  // PlantModel::leaves_turned and leaves_crossing, summed over the plants.
  std::size_t leaves_turned = 0, leaves_crossing = 0;
  std::size_t points = 0;
  double seconds = 0.0;
};

[[nodiscard]] SynthSummary synthesize(const SynthOptions& options);

}  // namespace tb
