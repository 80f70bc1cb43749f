// The checks of datasets/check.hpp: the manifest through read_dataset (its
// bad rows collected), then each distinct file read once, in parallel, and
// every row's points, labels and truth compared.
#include "datasets/check.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/units.hpp"
#include "datasets/manifest.hpp"
#include "datasets/read.hpp"
#include "datasets/views.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;
using Severity = CheckFinding::Severity;

// A length as a person reads it: mm below 1 cm, cm below 1 m, else m.
std::string length_text(double m) {
  if (m < 0.01) return format_significant(m * 1e3, 3) + " mm";
  if (m < 1.0) return format_significant(m * 1e2, 3) + " cm";
  return format_significant(m, 3) + " m";
}

std::string si_text(double v, int power) {
  static const char* units[] = {"", "m", "m²", "m³"};
  return format_significant(v, 4) + " " + units[power];
}

const char* typed_unit(LengthUnit u, int power) {
  static const char* cm[] = {"", "cm", "cm²", "cm³"};
  static const char* mm[] = {"", "mm", "mm²", "mm³"};
  return u == LengthUnit::Centimetre ? cm[power] : mm[power];
}

bool is_text_file(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".txt" || ext == ".xyz" || ext == ".csv";
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

constexpr LengthUnit kUnits[] = {LengthUnit::Metre, LengthUnit::Centimetre, LengthUnit::Millimetre};

const SizeBounds& size_bounds(Level level) { return level == Level::Leaf ? kLeafSize : kPlantSize; }

// The sample's own extent of a truth quantity's dimension: the diagonal
// (length), half the bounding box's surface (area: at least the one-sided
// area of a flat surface inside the box, whatever its orientation), the
// box's volume.
double extent_of(const double box[3], int power) {
  switch (power) {
    case 1: return std::sqrt(box[0] * box[0] + box[1] * box[1] + box[2] * box[2]);
    case 2: return box[0] * box[1] + box[0] * box[2] + box[1] * box[2];
    case 3: return box[0] * box[1] * box[2];
  }
  return 0.0;
}

const char* extent_words(int power) {
  switch (power) {
    case 1: return "the diagonal of its points' bounding box";
    case 2: return "half the surface of its points' bounding box";
    default: return "the volume of its points' bounding box";
  }
}

// The box holding the central 96 % of the points along each axis (all of
// them below 50 points): stray points (flying pixels, a Kinect's scattered
// second layer, both labelled as the leaf they came from in synth's scans)
// would otherwise make a 10 cm lettuce leaf's box 30 cm wide.
constexpr double kTrim = 0.02;

std::pair<Vec3, Vec3> robust_box(const PointCloud& cloud, const std::vector<std::size_t>* subset) {
  const std::size_t n = subset ? subset->size() : cloud.size();
  Vec3 lo, hi;
  std::vector<double> v(n);
  for (int axis = 0; axis < 3; ++axis) {
    for (std::size_t k = 0; k < n; ++k) v[k] = cloud.points[subset ? (*subset)[k] : k][axis];
    const std::size_t cut = n < 50 ? 0 : static_cast<std::size_t>(kTrim * static_cast<double>(n));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(cut), v.end());
    lo[axis] = v[cut];
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n - 1 - cut), v.end());
    hi[axis] = v[n - 1 - cut];
  }
  return {lo, hi};
}

// One row's check, filled by the file's task.
struct RowOutcome {
  std::vector<CheckFinding> findings;
  std::optional<SampleExtent> extent;
};

struct Checker {
  const Dataset& ds;
  fs::path manifest;

  [[nodiscard]] CheckFinding finding(Severity severity, std::string code, std::size_t i, std::string column,
                                     std::string value, std::string reason, std::string advice) const {
    const SampleSource& src = ds.samples[i];
    return {severity, std::move(code), manifest, ds.lines[i], std::move(column), std::move(value), src.meta.id,
            src.path.empty() ? src.views : src.path, std::move(reason), std::move(advice)};
  }

  [[nodiscard]] std::string label_census(const std::map<int, std::size_t>& labels) const {
    std::string s;
    std::size_t shown = 0;
    for (const auto& [label, n] : labels) {
      if (shown++ == 12) {
        s += fmt::format(", ... ({} labels)", labels.size());
        break;
      }
      s += fmt::format("{}{} ({} points)", s.empty() ? "" : ", ", label, n);
    }
    return s;
  }

  void check_size(std::size_t i, const SampleExtent& e, RowOutcome& out, bool& size_error) const {
    const SampleSource& src = ds.samples[i];
    const SizeBounds& b = size_bounds(src.meta.level);
    const double d = e.diagonal();
    if (d >= b.typical_low && d <= b.typical_high) return;
    const bool error = d < b.error_low || d > b.error_high;
    size_error = error;
    const LengthUnit declared = src.meta.source_unit;
    std::string fits;
    for (LengthUnit u : kUnits) {
      if (u == declared) continue;
      const double scaled = d * metres_per(u) / metres_per(declared);
      if (scaled >= b.typical_low && scaled <= b.typical_high)
        fits += fmt::format("{}unit {} would make it {}", fits.empty() ? "" : "; ", unit_name(u), length_text(scaled));
    }
    const std::string level(level_name(src.meta.level));
    out.findings.push_back(finding(
        error ? Severity::Error : Severity::Warning, "unit_geometry", i, "unit", std::string(unit_name(declared)),
        fmt::format("the {}'s points span {} (bounding-box diagonal of the central 96 % of its {} points, read in {}), {} {} of the five "
                    "papers' plants ({} to {}{})",
                    level, length_text(d), e.points, unit_name(declared),
                    error ? "impossible for" : "unusual for", src.meta.level == Level::Leaf ? "leaves" : "plants", length_text(error ? b.error_low : b.typical_low),
                    length_text(error ? b.error_high : b.typical_high), error ? "" : " typically"),
        fits.empty() ? "check the file's coordinates and its unit"
                     : fmt::format("{}: set the unit column to the unit the file was written in", fits)));
  }

  void check_truth(std::size_t i, const SampleExtent& e, RowOutcome& out) const {
    const SampleSource& src = ds.samples[i];
    for (const auto& [trait, value] : src.meta.truth) {
      const TraitInfo& info = trait_info(trait);
      const std::string id(info.id);
      if (info.quantity == Quantity::Angle) {
        const double top = trait == Trait::LeafInclination ? 90.0 : 180.0;
        if (value > top)
          out.findings.push_back(finding(
              Severity::Error, "angle_range", i, id, format_shortest(value),
              fmt::format("{} = {} deg is outside its definition's range 0-{} deg ({})", id, format_shortest(value),
                          format_shortest(top), info.definition),
              "angles are in degrees; check the value"));
        continue;
      }
      const int power = length_power(info.quantity);
      const double extent = extent_of(e.box, power);
      const auto& ratios = truth_ratios();
      const auto r = std::find_if(ratios.begin(), ratios.end(), [&](const TruthRatio& t) { return t.trait == trait; });
      if (r == ratios.end() || !(extent > 0.0) || info.level != src.meta.level) continue;
      const double ratio = value / extent;
      if (ratio <= r->error_high && ratio >= r->error_low) continue;
      const auto fits = [&](double v, double ext) {
        const double q = v / ext;
        return q <= r->error_high && q >= r->error_low;
      };
      std::string advice;
      for (LengthUnit u : {LengthUnit::Centimetre, LengthUnit::Millimetre}) {
        const double si = value * std::pow(metres_per(u), power);
        if (ratio > r->error_high && fits(si, extent))
          advice += fmt::format("{}if it was typed in {}, write {} (truth is in SI: {})", advice.empty() ? "" : "; ",
                                typed_unit(u, power), format_significant(si, 6),
                                std::array{"", "m", "m²", "m³"}[static_cast<std::size_t>(power)]);
      }
      for (LengthUnit u : kUnits) {
        if (u == src.meta.source_unit) continue;
        const double g = metres_per(u) / metres_per(src.meta.source_unit);
        const SizeBounds& b = size_bounds(src.meta.level);
        const double d = e.diagonal() * g;
        if (d >= b.typical_low && d <= b.typical_high && fits(value, extent * std::pow(g, power)))
          advice += fmt::format("{}if the file is in {}, set unit to {}", advice.empty() ? "" : "; ", unit_name(u),
                                unit_name(u));
      }
      if (advice.empty()) advice = "check the value (SI units) and the file's unit";
      out.findings.push_back(finding(
          Severity::Error, "truth_unit", i, id, format_shortest(value),
          fmt::format("{} = {} is {} times {} ({}: {} x {} x {}); for {} that ratio lies between {} and {} ({})", id,
                      si_text(value, power), format_significant(ratio, 3), extent_words(power),
                      si_text(extent, power), length_text(e.box[0]), length_text(e.box[1]), length_text(e.box[2]),
                      id, format_significant(r->error_low, 3), format_significant(r->error_high, 3), r->why),
          advice));
    }
  }

  void check_key_points(std::size_t i, const SampleExtent& e, const Vec3& lo, const Vec3& hi, RowOutcome& out) const {
    const SampleSource& src = ds.samples[i];
    const KeyPoints& k = src.meta.key_points;
    const double d = e.diagonal();
    const std::pair<const char*, const std::optional<Vec3>*> points[] = {
        {"keypoint_base", &k.base}, {"keypoint_tip", &k.tip}, {"keypoint_width_left", &k.width_left},
        {"keypoint_width_right", &k.width_right}};
    for (const auto& [column, p] : points) {
      if (!*p) continue;
      const Vec3 outside = (lo - **p).cwiseMax(**p - hi).cwiseMax(Vec3::Zero());
      const double away = outside.norm();
      if (away <= std::max(d, 0.01)) continue;
      std::string advice = "key points are in metres, in the file's frame";
      if (src.meta.source_unit != LengthUnit::Metre) {
        const Vec3 scaled = **p * metres_per(src.meta.source_unit);
        if (((lo - scaled).cwiseMax(scaled - hi).cwiseMax(Vec3::Zero())).norm() <= std::max(d, 0.01))
          advice += fmt::format(": it looks typed in {} (times {} it lies on the sample)", unit_name(src.meta.source_unit),
                                format_shortest(metres_per(src.meta.source_unit)));
      }
      out.findings.push_back(finding(Severity::Warning, "key_point", i, column,
                                     fmt::format("{} {} {}", format_shortest((**p).x()), format_shortest((**p).y()),
                                                 format_shortest((**p).z())),
                                     fmt::format("the key point lies {} outside the sample's points, which span {}",
                                                 length_text(away), length_text(d)),
                                     advice));
    }
  }

  // Reads one file and checks every row that selects from it.
  void check_file(const std::vector<std::size_t>& rows, std::vector<RowOutcome>& outcomes) const {
    const SampleSource& first = ds.samples[rows.front()];
    RowOutcome& head = outcomes[rows.front()];
    std::string also;
    for (std::size_t k = 1; k < rows.size(); ++k) also += fmt::format("{}{}", also.empty() ? "" : ", ", ds.lines[rows[k]]);
    const std::string others = also.empty() ? "" : fmt::format(" (also the rows at lines {})", also);
    if (!fs::exists(first.path)) {
      head.findings.push_back(finding(Severity::Error, "file", rows.front(), "path", first.path.string(),
                                      fmt::format("no such file{}", others),
                                      fmt::format("paths are relative to the manifest's folder ({})",
                                                  fs::absolute(ds.root).lexically_normal().string())));
      return;
    }
    Geometry g;
    try {
      ReadOptions opts;
      opts.unit = first.meta.source_unit;
      opts.label_column = first.label_column;
      g = read_geometry(first.path, opts);
    } catch (const Error& e) {
      head.findings.push_back(finding(Severity::Error, "file", rows.front(), "path", first.path.string(),
                                      fmt::format("unreadable: {}{}", e.what(), others),
                                      "fix or replace the file (traitbench measure reads one file the same way)"));
      return;
    }
    const PointCloud& cloud = g.cloud;
    std::map<int, std::size_t> labels;
    for (int l : cloud.labels) ++labels[l];
    for (std::size_t i : rows) {
      const SampleSource& src = ds.samples[i];
      RowOutcome& out = outcomes[i];
      if (src.label_column && !is_text_file(src.path))
        out.findings.push_back(finding(Severity::Warning, "label_column_ignored", i, "label_column",
                                       std::to_string(*src.label_column),
                                       "label_column is read from text files only (.txt, .xyz, .csv); the "
                                       "readers of this format take the label their format names",
                                       "leave label_column empty for this file"));
      std::vector<std::size_t> keep;
      if (src.label) {
        const std::string value = std::to_string(*src.label);
        if (!cloud.has_labels()) {
          out.findings.push_back(finding(
              Severity::Error, "label_no_labels", i, "label", value, "the file's points carry no labels",
              is_text_file(src.path)
                  ? "name the label column in the file's header (label, class, ...) or give label_column (0-based)"
                  : "give the file a label property (ply: label or scalar_label; pcd: label), or drop label"));
          continue;
        }
        if (!labels.count(*src.label)) {
          out.findings.push_back(finding(Severity::Error, "label_absent", i, "label", value,
                                         fmt::format("no point carries label {}; the file's labels: {}", *src.label,
                                                     label_census(labels)),
                                         "choose one of the file's labels, or drop the row"));
          continue;
        }
        for (std::size_t p = 0; p < cloud.size(); ++p)
          if (cloud.labels[p] == *src.label) keep.push_back(p);
      } else if (src.meta.level == Level::Leaf && labels.size() > 1) {
        out.findings.push_back(finding(
            Severity::Error, "label_missing", i, "label", "",
            fmt::format("a leaf row without a label on a file whose points carry {} labels ({}): the whole file "
                        "would be measured as one leaf",
                        labels.size(), label_census(labels)),
            "give the leaf's label (one row per leaf), or make the row level plant"));
        continue;
      }
      SampleExtent e;
      e.sample_id = src.meta.id;
      e.line = ds.lines[i];
      e.points = src.label ? keep.size() : cloud.size();
      if (e.points == 0) continue;
      const auto [lo, hi] = robust_box(cloud, src.label ? &keep : nullptr);
      const Vec3 side = hi - lo;
      e.box[0] = side.x(), e.box[1] = side.y(), e.box[2] = side.z();
      std::sort(std::begin(e.box), std::end(e.box), std::greater<>());
      if (e.points < kFewPoints)
        out.findings.push_back(finding(Severity::Warning, "few_points", i, src.label ? "label" : "path",
                                       src.label ? std::to_string(*src.label) : src.path.string(),
                                       fmt::format("only {} points", e.points),
                                       "most methods decline so few points; check the label or the file"));
      bool size_error = false;
      check_size(i, e, out, size_error);
      // A wrong geometry unit makes every ratio wrong too; the unit finding
      // says what to fix first.
      if (!size_error) check_truth(i, e, out);
      check_key_points(i, e, lo, hi, out);
      out.extent = e;
    }
  }

  void check_views(std::size_t i, RowOutcome& out) const {
    const SampleSource& src = ds.samples[i];
    const std::string value = src.views.string();
    if (!fs::is_directory(src.views)) {
      out.findings.push_back(finding(Severity::Error, "file", i, "views", value, "no such folder",
                                     "views names a folder (poses.csv or views.csv inside), relative to the manifest's"));
      return;
    }
    if (!fs::exists(src.views / "poses.csv") && !fs::exists(src.views / "views.csv")) {
      out.findings.push_back(finding(Severity::Error, "file", i, "views", value, "the folder holds neither poses.csv nor views.csv",
                                     "see datasets/views.hpp for the two layouts"));
      return;
    }
    // Without `path` the views are the geometry: read them all now.
    if (!src.path.empty()) return;
    try {
      (void)read_views(src.views);
    } catch (const Error& e) {
      out.findings.push_back(finding(Severity::Error, "file", i, "views", value, fmt::format("unreadable: {}", e.what()),
                                     "fix the views index or the files it names"));
    }
  }
};

}  // namespace

double SampleExtent::diagonal() const noexcept { return extent_of(box, 1); }

std::size_t CheckReport::errors() const noexcept {
  return static_cast<std::size_t>(
      std::count_if(findings.begin(), findings.end(), [](const auto& f) { return f.severity == Severity::Error; }));
}
std::size_t CheckReport::warnings() const noexcept { return findings.size() - errors(); }

// Measured (robust box) on the six synthetic presets (491 leaves with the
// real maize leaves, 40 plants; seeds 1 and 7): leaf_length / diagonal
// 0.42-1.55, leaf_width 0.04-0.92, leaf_perimeter 0.89-3.24, leaf_area /
// half box surface 0.021-0.87; plant heights / diagonal at most 0.94 (plant
// files hold the pot and the room), stem axes 0.035, total leaf area 0.60,
// projected 0.37, volumes 0.73. The bounds leave a margin of 3 to 10 (a
// hand-measured leaf whose scan misses its tip) and still catch what the
// units do: truth typed in cm as if m is 100 (length), 10^4 (area), 10^6
// (volume) times too large; a file in cm declared mm (or mm declared cm)
// shrinks (grows) the extent 10 times, so length ratios 10 and area ratios
// 100 times, which the lower bounds of leaf rows catch for most leaves.
const std::vector<TruthRatio>& truth_ratios() {
  static const std::vector<TruthRatio> t{
      {Trait::LeafLength, 0.12, 8.0, "a leaf's flattened length is 0.4-1.6 times its points' diagonal"},
      {Trait::LeafWidth, 0.0, 8.0, "a leaf's width is at most about its points' diagonal"},
      {Trait::LeafPerimeter, 0.3, 20.0, "a leaf's margin is 0.9-3.3 times its points' diagonal"},
      {Trait::LeafArea, 0.004, 20.0, "a leaf's one-sided area is 0.02-0.9 times half its points' box surface"},
      {Trait::HeightRelative, 0.0, 5.0, "a plant's height is at most its file's diagonal"},
      {Trait::HeightAbsolute, 0.0, 5.0, "a plant's height is at most its file's diagonal"},
      {Trait::HeightExtent, 0.0, 5.0, "a plant's height is at most its file's diagonal"},
      {Trait::StemHeight, 0.0, 5.0, "a stem's height is at most its file's diagonal"},
      {Trait::StemMajorAxis, 0.0, 1.0, "a stem's diameter is a small fraction of its plant's extent"},
      {Trait::StemMinorAxis, 0.0, 1.0, "a stem's diameter is a small fraction of its plant's extent"},
      {Trait::TotalLeafArea, 0.0, 20.0, "a plant's leaves stack a few layers deep inside its box"},
      {Trait::ProjectedLeafArea, 0.0, 5.0, "a plant's footprint is at most about its box's"},
      {Trait::VolumeTissue, 0.0, 5.0, "a plant's tissue lies inside its box"},
      {Trait::VolumeEnvelope, 0.0, 5.0, "a plant's hull lies inside its box"},
  };
  return t;
}

CheckReport check_dataset(const fs::path& dir) {
  std::vector<ManifestProblem> problems;
  const Dataset ds = read_dataset(dir, &problems);
  CheckReport report;
  report.manifest = dir / "manifest.csv";
  report.rows = ds.samples.size() + problems.size();
  const Checker checker{ds, report.manifest};
  std::vector<RowOutcome> outcomes(ds.samples.size());

  // Rows grouped by what is read: one task per (file, unit, label_column).
  std::map<std::tuple<std::string, int, int>, std::vector<std::size_t>> groups;
  std::map<std::string, std::pair<LengthUnit, std::size_t>> unit_of_file;
  std::map<std::tuple<std::string, int, Level>, std::size_t> selection_line;
  for (std::size_t i = 0; i < ds.samples.size(); ++i) {
    const SampleSource& src = ds.samples[i];
    if (!src.views.empty()) checker.check_views(i, outcomes[i]);
    if (src.path.empty()) continue;
    const std::string path = fs::absolute(src.path).lexically_normal().string();
    const auto [u, inserted] = unit_of_file.try_emplace(path, src.meta.source_unit, ds.lines[i]);
    if (!inserted && u->second.first != src.meta.source_unit) {
      outcomes[i].findings.push_back(checker.finding(
          Severity::Error, "unit_conflict", i, "unit", std::string(unit_name(src.meta.source_unit)),
          fmt::format("line {} reads the same file in {}", u->second.second, unit_name(u->second.first)),
          "a file has one unit: give every row of it the same"));
      // Still checked in its own unit: the other findings say which is right.
    }
    const auto [s, fresh] =
        selection_line.try_emplace({path, src.label.value_or(std::numeric_limits<int>::min()), src.meta.level}, ds.lines[i]);
    if (!fresh)
      outcomes[i].findings.push_back(checker.finding(
          Severity::Warning, "duplicate_points", i, src.label ? "label" : "path",
          src.label ? std::to_string(*src.label) : src.path.string(),
          fmt::format("line {} selects the same points of the same file", s->second),
          "each organ once: a duplicate counts twice in every metric"));
    groups[{path, static_cast<int>(src.meta.source_unit), src.label_column.value_or(-1)}].push_back(i);
  }
  std::vector<const std::vector<std::size_t>*> tasks;
  for (const auto& [key, rows] : groups) tasks.push_back(&rows);
  report.files = tasks.size();
  tbb::parallel_for(std::size_t{0}, tasks.size(), [&](std::size_t t) { checker.check_file(*tasks[t], outcomes); });

  // Manifest order: the refused rows and the checked ones by line.
  for (const auto& p : problems)
    report.findings.push_back({Severity::Error, "manifest", report.manifest, p.line, p.column, p.value, "", {}, p.why,
                               "correct the cell (the manifest's columns: README, Datasets)"});
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    for (auto& f : outcomes[i].findings) report.findings.push_back(std::move(f));
    if (outcomes[i].extent) report.extents.push_back(*outcomes[i].extent);
  }
  // Dataset-wide: columns.
  for (const auto& column : ds.ignored_columns) {
    std::string nearest;
    std::size_t best = 3;  // suggest within two edits
    const auto consider = [&](const std::string& known) {
      const std::size_t d = edit_distance(column, known);
      if (d < best) best = d, nearest = known;
    };
    for (const auto& known : known_manifest_columns()) consider(known);
    for (const auto& info : all_traits()) consider(std::string(info.id));
    report.findings.push_back({Severity::Warning, "unknown_column", report.manifest, 1, column, "", "", {},
                               "not a column traitbench reads: its values are ignored",
                               nearest.empty() ? "rename it to a trait id (traitbench list traits) or leave it"
                                               : fmt::format("did you mean {}?", nearest)});
  }
  for (const auto& info : all_traits()) {
    std::size_t other = 0, first = 0;
    std::vector<double> angles;
    for (std::size_t i = 0; i < ds.samples.size(); ++i) {
      const auto it = ds.samples[i].meta.truth.find(info.trait);
      if (it == ds.samples[i].meta.truth.end()) continue;
      if (ds.samples[i].meta.level != info.level && other++ == 0) first = ds.lines[i];
      if (info.quantity == Quantity::Angle) angles.push_back(it->second);
    }
    const std::string id(info.id);
    if (other > 0) {
      const std::string other_level(level_name(info.level == Level::Leaf ? Level::Plant : Level::Leaf));
      report.findings.push_back({Severity::Warning, "level_trait", report.manifest, first, id, "", "", {},
                                 fmt::format("{} {} rows have a value of {}, a {} trait: never scored on them", other,
                                             other_level, id, level_name(info.level)),
                                 fmt::format("move the value to the {} row, or leave the cell empty", level_name(info.level))});
    }
    if (angles.size() >= 3 && *std::max_element(angles.begin(), angles.end()) <= std::numbers::pi / 2)
      report.findings.push_back({Severity::Warning, "angle_radians", report.manifest, 0, id, "", "", {},
                                 fmt::format("all {} values of {} are at most pi/2 = 1.5708: radians?", angles.size(), id),
                                 "angles are in degrees: multiply radians by 180/pi"});
  }
  // By manifest line; findings about the manifest as a whole (line 0) last.
  std::stable_sort(report.findings.begin(), report.findings.end(), [](const CheckFinding& a, const CheckFinding& b) {
    return (a.line == 0 ? SIZE_MAX : a.line) < (b.line == 0 ? SIZE_MAX : b.line);
  });
  return report;
}

std::string finding_text(const CheckFinding& f) {
  std::string head = fmt::format("{}: {}", f.severity == Severity::Error ? "error" : "warning", f.manifest.string());
  if (f.line) head += fmt::format(":{}", f.line);
  std::string what;
  if (!f.column.empty())
    what = f.value.empty() ? fmt::format("column {}", f.column) : fmt::format("column {} = '{}'", f.column, f.value);
  std::string about;
  if (!f.sample_id.empty()) about = "sample " + f.sample_id;
  if (!f.file.empty() && f.column != "path" && f.column != "views")
    about += (about.empty() ? "file " : ", file ") + f.file.string();
  if (!about.empty()) what += (what.empty() ? "(" : " (") + about + ")";
  if (!what.empty()) head += ": " + what;
  return fmt::format("{}: {}\n  fix: {}", head, f.reason, f.advice);
}

}  // namespace tb
