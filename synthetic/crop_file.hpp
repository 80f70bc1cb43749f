// Crop files: a preset as one YAML data file (the crop, its plant
// architecture, its leaves, its sensor and its rig). The six built-in ones
// are synthetic/crops/<name>.yaml, built into the binary at build time
// (cmake/embed_files.cmake); a user's edited copy is read from a path.
//
// Every key is declared once, in crop_file.cpp's key table, with its
// meaning, unit, valid range and source; from that table come the parser's
// checks and messages and the comment `crop_file_text` writes on every key.
// A file is checked completely before any sample is drawn: an unknown key,
// a value of the wrong type, a value outside its range, a missing key or a
// key the crop's level or architecture does not use throws tb::Error
// (Usage) "FILE:LINE: KEY: problem; valid: RANGE".
//
// Layout (`traitbench crop show eggplant-kinect` prints a complete one):
//   name, description, species, level (leaf | plant), count, sensor, group
//   plant:  architecture, leaf_counts, days, outer_leaf_length_m    (level plant)
//   leaf:   outline, length_m: [min, max], aspect, ... , source      (ranges drawn uniformly)
//   rig:    camera, views, step_deg, distance_m, ..., source         (depth cameras)
//   mvs:    target_height_fraction, distance_per_height, ...         (multi-view stereo)
// Numbers are written in their shortest exact form, so a printed file
// parses back to the same doubles and the same samples.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/embedded_file.hpp"
#include "synthetic/presets.hpp"

namespace tb {

// The crop files built into the binary (synthetic/CMakeLists.txt lists
// them), in the order `traitbench list presets` shows them.
[[nodiscard]] std::span<const EmbeddedFile> embedded_crop_files() noexcept;

// Parses and checks a crop file's text; `file` names it in messages.
[[nodiscard]] Preset parse_crop_text(std::string_view text, const std::string& file);
// Reads and parses a crop file; throws tb::Error (Usage) naming the file
// when it cannot be read.
[[nodiscard]] Preset load_crop_file(const std::filesystem::path& path);
// A built-in preset's name (traitbench list presets) or a crop file's path:
// what `synth --crop`, `select --crop` and experiment files accept. A name
// wins over a file of the same name in the working folder; neither throws
// tb::Error (Usage) listing the presets.
[[nodiscard]] Preset resolve_crop(const std::string& name_or_path);

// The preset as a crop file, with a one-line comment on every key (meaning,
// unit, valid range, source): what `traitbench crop show` prints and what
// synthetic/crops/*.yaml hold.
[[nodiscard]] std::string crop_file_text(const Preset& preset);

// Every built-in file parsed (the name must be the file's stem); what
// all_presets() holds.
[[nodiscard]] std::vector<Preset> load_builtin_crops();

// One key of the table, for documentation and tests.
struct CropKeyInfo {
  std::string key;      // "leaf.length_m"
  std::string type;     // "number", "integer", "[min, max]", "list of integers", "text", "one of a | b"
  std::string unit;     // "m", "deg", "rad", "count", "" for dimensionless
  std::string range;    // "(0, 2]"
  std::string meaning;  // one line
  std::string source;   // a paper section or "ours: ..."
  std::string applies;  // "" (always) or when the key is used, e.g. "level plant"
};
[[nodiscard]] std::vector<CropKeyInfo> crop_keys();

}  // namespace tb
