// Dataset directories (design.md, contract): a folder with manifest.csv,
// one row per sample:
//   sample_id,path,level,unit[,label][,species][,sensor][,group][,<trait id>...]
// Paths are relative to the folder; `unit` is the file's length unit; `label`
// selects the points whose label equals it (labelled multi-organ files);
// each trait column holds the truth in SI units, empty = unknown.
// Our additions, all optional: `up` ("0 0 1", the zenith in file
// coordinates, default +z), `label_column` (0-based column of a text file
// holding the labels, when the reader's own rule does not find it), key
// points `keypoint_base`, `keypoint_tip`, `keypoint_width_left`,
// `keypoint_width_right` ("x y z" in metres), `true_mesh` (the exact
// surface a synthetic sample was scanned from, for checking the truth; never
// given to methods), `views` (a views directory, datasets/views.hpp: the
// raw views a registration stage merges; the loaded Sample's `views` are
// read from it, and `path` may then be empty: the cloud is what the
// registration makes). A column named twice is refused.
// Other columns are ignored and listed in Dataset::ignored_columns.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/sample.hpp"
#include "datasets/read.hpp"

namespace tb {

// One manifest row: everything but the geometry, which load() reads.
struct SampleSource {
  Sample meta;                            // id, level, truth, key points, frame, metadata; no points
  std::filesystem::path path;             // absolute or relative to cwd
  std::optional<int> label;               // select points with this label
  std::optional<int> label_column;        // text files: where the labels are
  std::filesystem::path true_mesh;        // synthetic samples: their true mesh; empty: none
  std::filesystem::path views;            // views directory (datasets/views.hpp); empty: none
  std::function<Sample()> loader;         // set for in-memory (built-in) samples
  // The full sample: reads `path` (with meta.source_unit) and selects
  // `label`, and reads `views` when set, or calls `loader`. Throws
  // tb::Error naming the file.
  [[nodiscard]] Sample load() const;
};

// The manifest columns read_dataset knows besides the trait ids (the
// required ones, label, label_column, up, key points, ...).
[[nodiscard]] const std::set<std::string>& known_manifest_columns();

// Keeps only the points whose label is `label` (one organ of a labelled
// multi-organ file) and drops the mesh, which belongs to the whole file.
// Throws tb::Error (Input) naming the sample's file when it has no labels or
// no point carries the label.
void keep_label(Sample& sample, int label);

// A direction "x y z" (any length but zero), as a unit vector; throws
// tb::Error (Input) starting with `what` otherwise.
[[nodiscard]] Vec3 parse_direction(std::string_view text, const std::string& what);

// A file read into a Sample: geometry (metres), id, level, unit and source
// path; truth, key points and metadata empty. `report` receives the reader's.
[[nodiscard]] Sample read_sample(const std::filesystem::path& path, const ReadOptions& options, std::string id,
                                 Level level, ReadReport* report = nullptr);

struct Dataset {
  std::string name;                       // folder name, or "builtin"
  std::filesystem::path root;
  std::vector<SampleSource> samples;
  std::vector<std::size_t> lines;         // manifest line (1-based) of each sample; empty for in-memory sets
  std::vector<std::string> ignored_columns;
};

// A manifest cell read_dataset refuses: its line (1-based), column, the
// value as written, and why.
struct ManifestProblem {
  std::size_t line = 0;
  std::string column, value, why;
};

// Throws tb::Error (Input) naming the manifest, the line and the value on a
// missing required column, an unknown level or unit (only m, cm, mm), a
// duplicate sample_id, an unparsable number, a negative or non-finite truth
// value. With `problems`, a bad row is recorded there and left out instead
// (`traitbench check` reports every one); the manifest itself (missing,
// unreadable, a required column missing or a column named twice) still throws.
[[nodiscard]] Dataset read_dataset(const std::filesystem::path& dir);
[[nodiscard]] Dataset read_dataset(const std::filesystem::path& dir, std::vector<ManifestProblem>* problems);

// Wraps in-memory samples (the built-in data) as a dataset.
[[nodiscard]] Dataset dataset_from_samples(std::string name, std::vector<Sample> samples);

// Writes manifest.csv rows for samples whose geometry is already written at
// the given relative paths; used by the synthetic writer and tests. Atomic.
struct ManifestEntry {
  const Sample* sample;          // meta and truth written from here
  std::string relative_path;     // geometry file, relative to the folder
  LengthUnit unit = LengthUnit::Metre;
  std::optional<int> label;
  std::string true_mesh = {};    // the sample's true mesh, relative to the folder; empty: none
  std::string views = {};        // the sample's views directory (datasets/views.hpp), relative to the folder; empty: none
};
void write_manifest(const std::filesystem::path& dir, const std::vector<ManifestEntry>& entries);

}  // namespace tb
