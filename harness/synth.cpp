#include "harness/synth.hpp"

#include <chrono>
#include <fmt/format.h>
#include <limits>
#include <map>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "datasets/manifest.hpp"
#include "datasets/write.hpp"
#include "harness/executor.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;

struct Row {
  Sample meta;  // no geometry
  std::string path;
  std::optional<int> label;
  std::string true_mesh;
  std::string views;  // plant rows with --write-views: views/<id>
};

struct Written {
  std::vector<Row> rows;
  std::size_t unseen = 0, points = 0;
  std::size_t leaves_turned = 0, leaves_crossing = 0;
};

std::string pose_text(const Eigen::Isometry3d& pose) {
  std::string s;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) s += fmt::format(",{:.17g}", pose.matrix()(r, c));
  return s;
}

KeyPoints picked_key_points(const PointCloud& scan, int label, const KeyPoints& truth) {
  const auto pick = [&](const std::optional<Vec3>& p) -> std::optional<Vec3> {
    if (!p) return std::nullopt;
    std::optional<Vec3> best;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < scan.size(); ++i)
      if (scan.labels[i] == label)
        if (const double d = (scan.points[i] - *p).squaredNorm(); d < best_d) best_d = d, best = scan.points[i];
    return best;
  };
  KeyPoints k;
  k.base = pick(truth.base);
  k.tip = pick(truth.tip);
  k.width_left = pick(truth.width_left);
  k.width_right = pick(truth.width_right);
  return k;
}

void make_dirs(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) fail_input(fmt::format("synth: cannot create {}: {}", dir.string(), ec.message()));
}

Written write_sample(const Preset& preset, int index, const SynthOptions& o) {
  SampleOptions so;
  so.sensor = o.sensor;
  so.keep_views = o.write_views;
  so.pose_rotation_error_deg = o.pose_rotation_error_deg;
  so.pose_translation_error = o.pose_translation_error;
  so.ideal_density = o.ideal_density;
  so.extra_noise_sd = o.extra_noise_sd;
  so.keep_fraction = o.keep_fraction;
  SyntheticSample s = make_sample(preset, index, o.seed, so);

  Written w;
  w.points = s.scan.size();
  const std::string scan_path = fmt::format("samples/{}.ply", s.id);
  write_ply(o.out / scan_path, s.scan, Precision::Float,
            fmt::format("traitbench synth preset {} sample {} seed {} sensor {}", preset.name, index + 1, o.seed,
                        sensor_name(s.sensor)));
  std::map<int, std::size_t> seen;  // label -> points
  for (int l : s.scan.labels) ++seen[l];

  const auto meta = [&](std::string id, Level level) {
    Sample m;
    m.id = std::move(id);
    m.level = level;
    m.species = std::string(preset.species);
    m.sensor = std::string(sensor_name(s.sensor));
    m.group = s.group;
    return m;
  };
  if (preset.plants) {
    std::string plant_path = scan_path;
    if (o.plant_cloud == SynthOptions::PlantCloud::Organs) {
      // The plant's own points: leaves, petioles and stem (synthetic/scene.hpp).
      std::vector<std::size_t> keep;
      for (std::size_t i = 0; i < s.scan.size(); ++i)
        if (const int l = s.scan.labels[i]; l == organ::stem || l == organ::petiole || organ::is_leaf(l))
          keep.push_back(i);
      const PointCloud organs = s.scan.subset(keep);
      plant_path = fmt::format("samples/{}_plant.ply", s.id);
      write_ply(o.out / plant_path, organs, Precision::Float,
                fmt::format("traitbench synth preset {} sample {} seed {} sensor {}: plant organs only", preset.name,
                            index + 1, o.seed, sensor_name(s.sensor)));
    }
    Row plant{meta(s.id, Level::Plant), plant_path, std::nullopt, {}, {}};
    if (o.write_views && !s.views.empty()) plant.views = fmt::format("views/{}", s.id);
    for (Trait t : plant_row_traits())
      if (auto v = s.model.truth.find(t); v != s.model.truth.end()) plant.meta.truth[t] = v->second;
    if (o.write_meshes) {
      plant.true_mesh = fmt::format("meshes/{}.ply", s.id);
      write_mesh_ply(o.out / plant.true_mesh, s.model.scene.mesh, s.model.scene.face_label);
    }
    w.rows.push_back(std::move(plant));
    w.leaves_turned = static_cast<std::size_t>(s.model.leaves_turned);
    w.leaves_crossing = static_cast<std::size_t>(s.model.leaves_crossing);
  }
  for (std::size_t i = 0; i < s.model.leaves.size(); ++i) {
    const auto& leaf = s.model.leaves[i];
    const int label = organ::leaf(static_cast<int>(i) + 1);
    if (seen[label] < static_cast<std::size_t>(o.min_leaf_points)) {
      ++w.unseen;
      continue;
    }
    Row row{meta(preset.plants ? fmt::format("{}_leaf_{:02d}", s.id, i + 1) : s.id, Level::Leaf), scan_path, label, {},
            {}};
    for (Trait t : leaf_row_traits())
      if (auto v = leaf.truth.find(t); v != leaf.truth.end()) row.meta.truth[t] = v->second;
    // Key points as eggplant-lw's operator picked them: points of the scan
    // (the leaf's points nearest the true key points), so that no method
    // measures between exact truth points instead of the data.
    row.meta.key_points = picked_key_points(s.scan, label, leaf.key_points);
    if (o.write_meshes) {
      row.true_mesh = fmt::format("meshes/{}_leaf_{:02d}.ply", s.id, i + 1);
      write_mesh_ply(o.out / row.true_mesh, leaf.blade);
    }
    w.rows.push_back(std::move(row));
  }
  if (o.write_views && !s.views.empty()) {
    const fs::path dir = o.out / "views" / s.id;
    make_dirs(dir);
    std::string poses = "view,table_angle_deg";
    for (const char* which : {"true", "reported"})
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) poses += fmt::format(",{}_{}{}", which, r, c);
    poses += "\n";
    for (std::size_t v = 0; v < s.views.size(); ++v) {
      const auto& view = s.views[v];
      write_ply(dir / fmt::format("view_{:02d}.ply", v), view.frame.cloud);
      write_depth_png(dir / fmt::format("depth_{:02d}.png", v), view.frame.width, view.frame.height, view.frame.depth_mm);
      poses += fmt::format("{},{:.17g}{}{}\n", v, view.table_angle_deg, pose_text(view.true_pose),
                           pose_text(view.reported_pose));
    }
    write_file_atomic(dir / "poses.csv", poses);
  }
  return w;
}

}  // namespace

SynthOptions::PlantCloud parse_plant_cloud(const std::string& text) {
  if (text == "scene") return SynthOptions::PlantCloud::Scene;
  if (text == "organs") return SynthOptions::PlantCloud::Organs;
  fail_usage(fmt::format("plant cloud '{}': expected scene or organs", text));
}

SynthSummary synthesize(const SynthOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const Preset& preset = o.crop ? *o.crop : find_preset(o.preset);
  const int count = o.count > 0 ? o.count : preset.count;
  if (o.count < 0) fail_usage(fmt::format("synth: --count must be >= 1, got {}", o.count));
  if (o.out.empty()) fail_usage("synth: --out is required");
  if (o.min_leaf_points < 1) fail_usage("synth: min_leaf_points must be >= 1");
  make_dirs(o.out / "samples");
  if (o.write_meshes) make_dirs(o.out / "meshes");

  std::vector<Written> written(static_cast<std::size_t>(count));
  if (o.progress) o.progress->start(written.size(), 0, "synth " + o.preset);
  run_batches(written.size(), o.jobs, [&](std::size_t i) {
    const auto s0 = std::chrono::steady_clock::now();
    written[i] = write_sample(preset, static_cast<int>(i), o);
    if (o.progress)
      o.progress->unit_done(false, fmt::format("sample {}", i + 1),
                            std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count());
  });
  if (o.progress) o.progress->finish();

  SynthSummary summary;
  summary.samples = count;
  std::vector<ManifestEntry> entries;
  for (const auto& w : written) {
    summary.leaves_unseen += w.unseen;
    summary.leaves_turned += w.leaves_turned;
    summary.leaves_crossing += w.leaves_crossing;
    summary.points += w.points;
    for (const auto& r : w.rows) {
      (r.meta.level == Level::Plant ? summary.plant_rows : summary.leaf_rows) += 1;
      entries.push_back({&r.meta, r.path, LengthUnit::Metre, r.label, r.true_mesh, r.views});
    }
  }
  write_manifest(o.out, entries);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace tb
