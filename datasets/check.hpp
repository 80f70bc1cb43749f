// Checking a dataset before any run (`traitbench check`, issue 14 point 3):
// reads the manifest and every file it names and finds what would silently
// give wrong answers, each finding naming the manifest line, the column, the
// value, the file, the reason (with the numbers) and what to do. Data in,
// findings out: nothing is printed here (harness/commands/check.cpp prints,
// and `run` calls the same check through check_dataset_or_stop).
//
// What is checked, per manifest row (sample), with its severity:
//  - manifest cells read_dataset refuses (unknown level, a unit word other
//    than m, cm, mm, duplicate or empty sample_id, unparsable, negative or
//    non-finite truth, ...): error, every bad row, not only the first;
//  - the file (`path`) or `views` folder is missing or unreadable: error;
//    one file given with two different units: error;
//  - unit vs geometry: the diagonal of the axis-aligned bounding box of the
//    sample's points (their central 96 % along each axis, so that stray
//    points do not count; metres, after the declared unit) against plausible organ
//    sizes (kLeafSize, kPlantSize below); error outside the hard bounds,
//    warning outside the typical ones, naming the unit that would fit;
//  - truth vs its unit: each truth value against the sample's own extent, as
//    a dimensionless ratio (lengths / diagonal, areas / half the surface of
//    the bounding box, volumes / its volume; truth_ratios(), measured on the
//    presets and the real maize leaves, in check.cpp); error
//    outside the hard ratios, naming the conversion that would fit (a leaf
//    area typed in cm² as if m² is 10⁴ times too large); angles outside their
//    definition's range (0-90 deg inclination, 0-180 deg leaf angle): error;
//  - labels: a leaf row without `label` on a file whose points carry several
//    labels (the whole file would be measured as one leaf): error; a label
//    that no point carries, or a label on a file without labels: error;
//  - a truth column of the other level (a plant trait with values on leaf
//    rows: never scored): warning, one per column; a column the reader does
//    not know (a misspelt trait, "leaf_lenght"): warning naming the nearest
//    known name; two rows selecting the same points (same file and label):
//    warning (the organ counts twice); `label_column` on a file that is not
//    text (ignored by the readers): warning; fewer than kFewPoints points:
//    warning; a key point (metres, file frame) farther from the sample's
//    points than the sample's own diagonal: warning; every value of an
//    angle column at most pi/2 over at least 3 rows: warning (radians?).
// Rows whose only geometry is a `views` folder get the readability checks
// only: their cloud exists after registration.
//
// Thread safety: check_dataset keeps no state; files are read in parallel
// (TBB), each distinct (file, unit, label_column) once, whatever the number
// of rows selecting labels of it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "core/traits.hpp"

namespace tb {

struct CheckFinding {
  enum class Severity { Error, Warning };
  Severity severity = Severity::Error;
  // A stable name of the check, for scripts and tests: "manifest",
  // "file", "unit_geometry", "truth_unit", "angle_range", "label_missing",
  // "label_absent", "label_no_labels", "level_trait", "unknown_column",
  // "duplicate_points", "unit_conflict", "label_column_ignored",
  // "few_points", "key_point", "angle_radians".
  std::string code;
  std::filesystem::path manifest;  // the manifest the row is on
  std::size_t line = 0;            // 1-based manifest line; 0: the manifest as a whole
  std::string column;              // manifest column; empty when none
  std::string value;               // the cell as read; empty when none
  std::string sample_id;           // empty when not one sample's
  std::filesystem::path file;      // the data file concerned; empty when none
  std::string reason;              // what is wrong, with the numbers
  std::string advice;              // what to do
};

// What one sample's points are, for the report and the checks.
struct SampleExtent {
  std::string sample_id;
  std::size_t line = 0;
  std::size_t points = 0;  // after the label selection
  double box[3] = {0, 0, 0};  // sides of the box of the central 96 % of the points per axis, m, largest first
  [[nodiscard]] double diagonal() const noexcept;
};

struct CheckReport {
  std::filesystem::path manifest;
  std::size_t rows = 0;   // manifest rows
  std::size_t files = 0;  // distinct files read
  std::vector<CheckFinding> findings;   // by manifest line; the manifest as a whole (line 0) last
  std::vector<SampleExtent> extents;    // rows whose geometry was read, manifest order
  [[nodiscard]] std::size_t errors() const noexcept;
  [[nodiscard]] std::size_t warnings() const noexcept;
};

// Plausible sizes of one sample's points: the bounding-box diagonal, m.
// Outside [error_low, error_high] no organ of the five papers can be (an
// error); outside [typical_low, typical_high] it is unusual (a warning).
struct SizeBounds {
  double error_low, typical_low, typical_high, error_high;
};
// Leaves: the papers' leaves are 3 cm (a V3 maize seedling's first leaf,
// corn-tof; lettuce at day 28) to about 1.2 m (an adult maize leaf,
// corn-kinect); eggplant (eggplant-lw) and the ornamentals (mvs-ornamentals)
// lie between. Typical bounds 5 mm (a leaf seen by a few dozen points) and
// 2 m; hard bounds 2 mm and 5 m, so that a unit off by 1000 (mm declared for
// metres: the 0.00012 m leaf) is an error for every leaf of the
// papers, and one off by 100 is for most.
inline constexpr SizeBounds kLeafSize{0.002, 0.005, 2.0, 5.0};
// Plants: a row's whole file, which may hold the pot, the turntable and the
// room behind (the papers' scans; synth's scene clouds): 10 cm lettuce (day
// 28, lettuce-kinect) to 2.5 m of adult maize in its room (corn-kinect).
inline constexpr SizeBounds kPlantSize{0.005, 0.02, 10.0, 30.0};

// Dimensionless ratio of a truth value to the sample's own extent (length
// traits / the diagonal, area traits / half the bounding box's surface,
// volumes / its volume). Outside [error_low, error_high]: an error; 0 means
// no lower bound (plant files hold the pot and the room, so a plant trait
// has no lower bound against them).
struct TruthRatio {
  Trait trait;
  double error_low, error_high;
  const char* why;
};
[[nodiscard]] const std::vector<TruthRatio>& truth_ratios();

inline constexpr std::size_t kFewPoints = 10;  // fewer: most methods decline or are noise

// Throws tb::Error (Input) when there is nothing to check: `dir` is not a
// folder, has no manifest.csv, the manifest is not CSV, lacks a required
// column or names one twice (the message says which).
[[nodiscard]] CheckReport check_dataset(const std::filesystem::path& dir);

// One finding as a person reads it, one or two lines without a final
// newline: "error: <manifest>:<line>: column <c> = '<v>' (sample <id>, file
// <f>): <reason>\n  fix: <advice>".
[[nodiscard]] std::string finding_text(const CheckFinding& finding);

}  // namespace tb
