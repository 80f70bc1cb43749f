#include "synthetic/presets.hpp"

#include <array>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "core/error.hpp"
#include "core/random.hpp"
#include "synthetic/crop_file.hpp"
#include "synthetic/raycast.hpp"
#include "synthetic/sensor_ideal.hpp"
#include "synthetic/sensor_mvs.hpp"
#include "synthetic/sensor_targets.hpp"

namespace tb {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

constexpr std::array<Trait, 6> kLeafTraits{Trait::LeafLength, Trait::LeafWidth, Trait::LeafArea,
                                           Trait::LeafPerimeter, Trait::LeafInclination, Trait::LeafAngle};
constexpr std::array<Trait, 10> kPlantTraits{Trait::HeightRelative, Trait::HeightAbsolute, Trait::HeightExtent,
                                             Trait::StemHeight, Trait::StemMajorAxis, Trait::StemMinorAxis,
                                             Trait::TotalLeafArea, Trait::ProjectedLeafArea, Trait::VolumeTissue,
                                             Trait::VolumeEnvelope};

// A single leaf held in front of the backdrop, its blade centred on the
// table's axis at the rig's aim height (eggplant-lw photographed leaves on
// the plant; the rest of the plant is outside the selection it measured).
PlantModel single_leaf(const Preset& preset, Rng& rng, double height, const Vec3& camera) {
  // eggplant-lw 2.1 selected "a complete leaf point cloud without
  // occlusion": leaves nearly edge-on to the camera are drawn again, until
  // the blade faces the camera within face_camera_within_deg (ours: 60).
  LeafSpec spec = random_leaf_spec(preset.leaf, rng);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const LeafModel probe = build_leaf(spec);
    Vec3 vector_area = Vec3::Zero();
    for (const auto& f : probe.blade.faces)
      vector_area += (probe.blade.vertices[f[1]] - probe.blade.vertices[f[0]])
                         .cross(probe.blade.vertices[f[2]] - probe.blade.vertices[f[0]]);
    const Vec3 to_camera = (camera - Vec3(0, 0, height)).normalized();
    if (std::abs(vector_area.normalized().dot(to_camera)) >= std::cos(preset.face_camera_within_deg * kDeg)) break;
    spec = random_leaf_spec(preset.leaf, rng);
  }
  const double az = spec.pose.azimuth_deg * kDeg, L = spec.shape.length;
  const Vec3 shift = Vec3(-0.5 * L * std::cos(az), -0.5 * L * std::sin(az), height) - spec.pose.base;
  spec.pose.base += shift;
  if (spec.petiole) spec.petiole->insertion += shift;
  if (spec.stem_axis) spec.stem_axis->point += shift;
  PlantModel m;
  m.leaves.push_back(build_leaf(spec));
  const auto leaf_mat = m.scene.material(leaf_material());
  m.scene.append(m.leaves[0].blade, organ::leaf(1), leaf_mat);
  if (m.leaves[0].petiole)
    m.scene.append(*m.leaves[0].petiole, organ::petiole, m.scene.material(stem_material()));
  append_backdrop(m.scene, false);
  return m;
}

// Everything but the backdrop: what ideal sampling covers.
Scene without_background(const Scene& s) {
  Scene out;
  out.materials = s.materials;
  for (std::size_t f = 0; f < s.mesh.faces.size(); ++f) {
    if (s.face_label[f] == organ::background) continue;
    TriangleMesh one;
    for (auto v : s.mesh.faces[f]) one.vertices.push_back(s.mesh.vertices[v]);
    one.faces.push_back({0, 1, 2});
    out.append(one, s.face_label[f], s.face_material[f]);
  }
  return out;
}

// `radius`: the preset's (0.4 m, except for the tall corn-kinect maize,
// whose leaves reach 0.85 m from the stalk: 0.95 m, still inside the wall
// 1 m behind the table, plant.cpp, append_backdrop).
PointCloud crop_to_setup(const PointCloud& c, double radius) {
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto& p = c.points[i];
    if (p.x() * p.x() + p.y() * p.y() <= radius * radius && p.z() >= -0.01 && p.z() <= 2.0) keep.push_back(i);
  }
  return c.subset(keep);
}

}  // namespace

std::string_view sensor_name(SensorKind sensor) noexcept {
  switch (sensor) {
    case SensorKind::KinectV2: return "kinect_v2";
    case SensorKind::Sr4000: return "sr4000";
    case SensorKind::Mvs: return "mvs";
    case SensorKind::Ideal: return "ideal";
  }
  return "";
}

SensorKind parse_sensor(std::string_view name) {
  for (auto s : {SensorKind::KinectV2, SensorKind::Sr4000, SensorKind::Mvs, SensorKind::Ideal})
    if (sensor_name(s) == name) return s;
  fail_usage(fmt::format("unknown sensor '{}' (known: kinect_v2, sr4000, mvs, ideal)", name));
}

std::span<const Preset> all_presets() {
  static const std::vector<Preset> presets = load_builtin_crops();
  return presets;
}

const Preset& find_preset(std::string_view name) {
  for (const auto& p : all_presets())
    if (p.name == name) return p;
  std::string known;
  for (const auto& p : all_presets()) known += (known.empty() ? "" : ", ") + p.name;
  fail_usage(fmt::format("unknown preset '{}' (known: {})", name, known));
}

std::span<const Trait> leaf_row_traits() noexcept { return kLeafTraits; }
std::span<const Trait> plant_row_traits() noexcept { return kPlantTraits; }

SyntheticSample make_sample(const Preset& preset, int index, std::uint64_t seed, const SampleOptions& options) {
  if (index < 0) fail_usage(fmt::format("preset {}: sample index must be >= 0, got {}", preset.name, index));
  if (!(options.ideal_density > 0.0)) fail_usage(fmt::format("preset {}: ideal density must be > 0", preset.name));
  if (!(options.extra_noise_sd >= 0.0)) fail_usage(fmt::format("preset {}: noise must be >= 0", preset.name));
  if (!(options.keep_fraction > 0.0 && options.keep_fraction <= 1.0))
    fail_usage(fmt::format("preset {}: keep fraction must be in (0, 1], got {}", preset.name, options.keep_fraction));
  Rng rng(derive_seed(seed, preset.name, std::to_string(index)));
  SyntheticSample s;
  s.id = fmt::format("{}_{:04d}", preset.name, index + 1);
  s.sensor = options.sensor.value_or(preset.sensor);
  TurntableRig rig = preset.rig;
  if (!preset.plants) {
    s.model = single_leaf(preset, rng, rig.aim_height, turntable_camera_pose(rig, 0).translation());
    s.group = preset.group;
  } else {
    PlantDraw draw;
    draw.kind = preset.architecture;
    draw.leaf_ranges = &preset.leaf;
    draw.outer_leaf_length = preset.outer_leaf_length;
    draw.separate_leaves = preset.separate_leaves;
    const auto cycle = static_cast<std::size_t>(index);
    s.group = preset.group;
    if (!preset.leaf_counts.empty()) {
      // mvs-ornamentals III-C: samples 1 and 2 of each species.
      const std::size_t k = cycle % preset.leaf_counts.size();
      draw.leaf_count = preset.leaf_counts[k];
      if (preset.leaf_counts.size() > 1) s.group = fmt::format("{}_{}", preset.group, k + 1);
    }
    if (!preset.days.empty()) {
      // lettuce-kinect: seven weekly stages; with the paper's 63 samples, 9 per stage.
      draw.day = preset.days[cycle % preset.days.size()];
      s.group = fmt::format("{}_{}", preset.group, draw.day);
    }
    s.model = build_plant(random_plant_spec(draw, rng));
  }

  const std::uint64_t scan_seed = derive_seed(seed, preset.name, fmt::format("scan/{}", index));
  switch (s.sensor) {
    case SensorKind::KinectV2:
    case SensorKind::Sr4000: {
      const bool kinect = s.sensor == SensorKind::KinectV2;
      if (kinect != (rig.camera.name == kinect_v2().name)) {
        // The other sensor on this set-up: its own optics, and at least
        // 0.2 m beyond its minimum range.
        rig.camera = kinect ? kinect_v2() : sr4000();
        rig.distance = std::max(rig.distance, rig.camera.min_range + 0.2);
      }
      TurntableOptions t;
      t.seed = scan_seed;
      t.pose_rotation_error_deg = options.pose_rotation_error_deg;
      t.pose_translation_error = options.pose_translation_error;
      auto scan = scan_turntable(s.model.scene, rig, t);
      s.scan = crop_to_setup(scan.merged, preset.crop_radius);
      if (options.keep_views) s.views = std::move(scan.views);
      break;
    }
    case SensorKind::Mvs: {
      // Cameras around the plant's middle, far enough to frame it (ours).
      double top = 0.0;
      for (std::size_t f = 0; f < s.model.scene.mesh.faces.size(); ++f)
        if (s.model.scene.face_label[f] != organ::background)
          for (auto v : s.model.scene.mesh.faces[f]) top = std::max(top, s.model.scene.mesh.vertices[v].z());
      MvsOptions m;
      m.seed = scan_seed;
      m.target = Vec3(0, 0, preset.mvs_target_height_fraction * top);
      m.distance = std::max(preset.mvs_min_distance, preset.mvs_distance_per_height * top);
      m.density = preset.mvs_density;
      m.noise_sd = preset.mvs_noise_sd;
      m.leaf_thickening = preset.mvs_leaf_thickening;
      m.contrast_reference = preset.mvs_contrast_reference;
      m.cameras_per_ring = preset.mvs_cameras_per_ring;
      const RayCaster caster(s.model.scene);
      s.scan = crop_to_setup(scan_mvs(caster, m), preset.mvs_crop_radius);
      break;
    }
    case SensorKind::Ideal: {
      IdealOptions o;
      o.seed = scan_seed;
      o.density = options.ideal_density;
      s.scan = crop_to_setup(sample_ideal(without_background(s.model.scene), o), preset.crop_radius);
      break;
    }
  }
  if (options.extra_noise_sd > 0.0 || options.keep_fraction < 1.0) {
    Rng post(derive_seed(seed, preset.name, fmt::format("post/{}", index)));
    std::vector<std::size_t> keep;
    for (std::size_t i = 0; i < s.scan.size(); ++i) {
      // Draws in a fixed order per point, so the noise of a kept point does
      // not depend on the fraction kept.
      const double u = post.uniform();
      const Vec3 n(post.normal(), post.normal(), post.normal());
      if (u >= options.keep_fraction) continue;
      s.scan.points[i] += options.extra_noise_sd * n;
      keep.push_back(i);
    }
    s.scan = s.scan.subset(keep);
  }
  return s;
}

}  // namespace tb
