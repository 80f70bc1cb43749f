// A Sample is one unit of measurement: a segmented leaf or a whole plant,
// as points and/or a mesh, with the frame it lives in, its key points and the
// truth known for it. Methods read Samples; readers and the synthetic
// generator write them.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/traits.hpp"
#include "core/units.hpp"

namespace tb {

// Named key points of a leaf, in metres (eggplant-lw 2.2: the length start
// at the petiole junction, the tip, and the two width ends). Any may be
// missing; methods then fall back on their paper's automatic rule.
struct KeyPoints {
  std::optional<Vec3> base;         // petiole junction (length start)
  std::optional<Vec3> tip;          // leaf tip (length end)
  std::optional<Vec3> width_left;   // one end of the widest cross-section
  std::optional<Vec3> width_right;  // the other end
  [[nodiscard]] bool has_length_ends() const noexcept { return base && tip; }
};

// The frame the coordinates are given in. Gravity points along -up: `up` is
// the zenith, the axis that inclination is measured from and heights along.
struct Frame {
  Vec3 up = Vec3::UnitZ();  // unit vector
};

// One view of a multi-view scan: its points in the camera frame and the
// pose the rig reported for it (camera -> turntable frame, z up). Synthetic
// views also carry their true pose, so that a registration's residual can be
// measured.
struct ScanView {
  PointCloud cloud;                                                // camera frame, m
  Eigen::Isometry3d reported_pose = Eigen::Isometry3d::Identity();  // camera -> turntable
  std::optional<Eigen::Isometry3d> true_pose;                       // synthetic views only
  double table_angle_deg = 0.0;                                     // turntable angle of this view
};

struct Sample {
  std::string id;
  Level level = Level::Leaf;
  PointCloud cloud;                   // metres
  // Point sets processing stages separated from `cloud`, by name ("soil",
  // "non_plant", ...; see methods/stage.hpp); empty for a sample read from a file.
  std::map<std::string, PointCloud> parts;
  std::optional<TriangleMesh> mesh;   // metres
  // The raw views the cloud was (or is to be) merged from, for registration
  // stages; empty when the sample is a single cloud.
  std::vector<ScanView> views;
  Frame frame;
  LengthUnit source_unit = LengthUnit::Metre;  // the unit the file was written in
  KeyPoints key_points;
  std::map<Trait, double> truth;      // SI; absent = unknown
  std::string species, sensor, group; // metadata, may be empty
  std::string source_path;            // file the sample was read from, for messages
};

}  // namespace tb
