// Turntable scans: the scene split into its turning and lab-fixed parts,
// one ray caster each built once, views captured in parallel.
#include "synthetic/sensor_turntable.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "core/random.hpp"

namespace tb {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// The faces of `scene` for which keep(label) holds, with only the vertices
// they use; materials are kept whole so that material indices still hold.
template <class Keep>
Scene part_of(const Scene& scene, Keep keep) {
  Scene out;
  out.materials = scene.materials;
  std::vector<std::int32_t> map(scene.mesh.vertices.size(), -1);
  for (std::size_t f = 0; f < scene.mesh.faces.size(); ++f) {
    if (!keep(scene.face_label[f])) continue;
    std::array<std::int32_t, 3> t{};
    for (int k = 0; k < 3; ++k) {
      auto& m = map[static_cast<std::size_t>(scene.mesh.faces[f][k])];
      if (m < 0) {
        m = static_cast<std::int32_t>(out.mesh.vertices.size());
        out.mesh.vertices.push_back(scene.mesh.vertices[static_cast<std::size_t>(scene.mesh.faces[f][k])]);
      }
      t[k] = m;
    }
    out.mesh.faces.push_back(t);
    out.face_label.push_back(scene.face_label[f]);
    out.face_material.push_back(scene.face_material[f]);
  }
  return out;
}

Vec3 random_unit(Rng& rng) {
  Vec3 v;
  do {
    v = Vec3(rng.normal(), rng.normal(), rng.normal());
  } while (v.norm() < 1e-9);
  return v.normalized();
}

}  // namespace

void check_rig(const TurntableRig& rig) {
  auto bad = [&](const std::string& what) { fail_usage(fmt::format("turntable {}: {}", rig.name, what)); };
  if (rig.views < 1) bad(fmt::format("views must be >= 1, got {}", rig.views));
  if (!std::isfinite(rig.step_deg)) bad(fmt::format("step_deg must be finite, got {}", rig.step_deg));
  if (!(rig.distance > 0.0)) bad(fmt::format("distance must be > 0, got {}", rig.distance));
  if (!(std::abs(rig.tilt_down_deg) <= 89.0))
    bad(fmt::format("tilt_down_deg must be in [-89, 89], got {}", rig.tilt_down_deg));
  check_depth_options(rig.capture);
}

double table_angle_deg(const TurntableRig& rig, int view) { return view * rig.step_deg; }

namespace {

// The lab frame is the turntable frame at view 0: the camera stands still
// in it, at the view-0 pose.
Eigen::Isometry3d lab_camera_pose(const TurntableRig& rig) {
  const Vec3 aim = rig.axis_point + Vec3(0.0, 0.0, rig.aim_height);
  const double t = rig.tilt_down_deg * kDeg;
  const Vec3 forward(0.0, std::cos(t), -std::sin(t));
  return look_at(aim - rig.distance * forward, aim, Vec3::UnitZ());
}

// Turntable frame -> lab frame at view i: the table's rotation about its axis.
Eigen::Isometry3d table_to_lab(const TurntableRig& rig, int view) {
  return Eigen::Translation3d(rig.axis_point) *
         Eigen::AngleAxisd(table_angle_deg(rig, view) * kDeg, Vec3::UnitZ()) *
         Eigen::Translation3d(-rig.axis_point);
}

}  // namespace

Eigen::Isometry3d turntable_camera_pose(const TurntableRig& rig, int view) {
  return table_to_lab(rig, view).inverse() * lab_camera_pose(rig);
}

TurntableScan scan_turntable(const Scene& scene, const TurntableRig& rig, const TurntableOptions& options) {
  check_rig(rig);
  if (!(options.pose_rotation_error_deg >= 0.0) || !(options.pose_translation_error >= 0.0))
    fail_usage(fmt::format("turntable {}: pose errors must be >= 0, got {} deg and {} m", rig.name,
                           options.pose_rotation_error_deg, options.pose_translation_error));
  scene.validate();

  bool any_fixed = false;
  if (options.background_fixed_in_lab)
    for (int l : scene.face_label) any_fixed = any_fixed || l == organ::background;
  Scene turning_part, fixed_part;
  const Scene* turning = &scene;
  if (any_fixed) {
    turning_part = part_of(scene, [](int l) { return l != organ::background; });
    fixed_part = part_of(scene, [](int l) { return l == organ::background; });
    turning = &turning_part;
  }
  const RayCaster turning_caster(*turning);
  std::unique_ptr<RayCaster> fixed_caster;
  if (any_fixed) fixed_caster = std::make_unique<RayCaster>(fixed_part);

  TurntableScan scan;
  scan.views.resize(static_cast<std::size_t>(rig.views));
  tbb::parallel_for(0, rig.views, [&](int i) {
    TurntableView& v = scan.views[static_cast<std::size_t>(i)];
    v.table_angle_deg = table_angle_deg(rig, i);
    v.true_pose = turntable_camera_pose(rig, i);
    DepthTarget target;
    target.scene = &turning_caster;
    target.lab_fixed = fixed_caster.get();
    target.scene_to_lab = table_to_lab(rig, i);
    DepthCaptureOptions capture = rig.capture;
    capture.seed = derive_seed(options.seed, "turntable_view", std::to_string(i));
    v.frame = capture_depth(target, rig.camera, v.true_pose, capture);

    v.reported_pose = v.true_pose;
    if (options.pose_rotation_error_deg > 0.0 || options.pose_translation_error > 0.0) {
      Rng rng(derive_seed(options.seed, "turntable_pose_error", std::to_string(i)));
      const Vec3 axis = random_unit(rng);
      const Vec3 shift = random_unit(rng);
      v.reported_pose.linear() =
          Eigen::AngleAxisd(options.pose_rotation_error_deg * kDeg, axis).toRotationMatrix() * v.true_pose.linear();
      v.reported_pose.translation() = v.true_pose.translation() + options.pose_translation_error * shift;
    }
  });

  if (options.merge) {
    std::size_t total = 0;
    for (const auto& v : scan.views) total += v.frame.cloud.size();
    auto& m = scan.merged;
    m.points.reserve(total);
    m.colors.reserve(total);
    m.labels.reserve(total);
    const bool normals = rig.capture.normals;
    if (normals) m.normals.reserve(total);
    for (const auto& v : scan.views) {
      const auto& c = v.frame.cloud;
      for (const auto& p : c.points) m.points.push_back(v.true_pose * p);
      for (const auto& n : c.normals) m.normals.push_back(v.true_pose.linear() * n);
      m.colors.insert(m.colors.end(), c.colors.begin(), c.colors.end());
      m.labels.insert(m.labels.end(), c.labels.begin(), c.labels.end());
    }
  }
  return scan;
}

}  // namespace tb
