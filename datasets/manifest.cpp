#include "datasets/manifest.hpp"

#include <charconv>
#include <memory>
#include <cmath>
#include <fmt/format.h>
#include <set>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/parse.hpp"
#include "datasets/read.hpp"
#include "datasets/views.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;

// A bad cell: a tb::Error (Input) with the usual message that also keeps
// its parts, so that read_dataset can collect it instead (ManifestProblem).
struct RowError : Error {
  ManifestProblem problem;
  RowError(const std::string& message, ManifestProblem p) : Error(Kind::Input, message), problem(std::move(p)) {}
};

struct RowContext {
  const fs::path& manifest;
  std::size_t line;
  [[noreturn]] void bad(const std::string& column, const std::string& value, const std::string& why) const {
    throw RowError(fmt::format("manifest: {}: line {}: column {} = '{}': {}", manifest.string(), line, column,
                               value, why),
                   {line, column, value, why});
  }
};

double parse_number(const RowContext& ctx, const std::string& column, const std::string& text) {
  double v = 0.0;
  if (!parse_double(trim(text), v)) ctx.bad(column, text, "not a number");
  if (!std::isfinite(v)) ctx.bad(column, text, "not a finite number");
  return v;
}

Vec3 parse_vec3(const RowContext& ctx, const std::string& column, const std::string& text) {
  std::istringstream ss(text);
  std::string a, b, c, extra;
  if (!(ss >> a >> b >> c) || (ss >> extra)) ctx.bad(column, text, "expected three numbers 'x y z'");
  return {parse_number(ctx, column, a), parse_number(ctx, column, b), parse_number(ctx, column, c)};
}

int parse_label(const RowContext& ctx, const std::string& column, const std::string& text) {
  int v = 0;
  if (!parse_int(trim(text), v)) ctx.bad(column, text, "not an integer label");
  return v;
}

std::string vec3_text(const Vec3& v) { return fmt::format("{:.17g} {:.17g} {:.17g}", v.x(), v.y(), v.z()); }

}  // namespace

const std::set<std::string>& known_manifest_columns() {
  static const std::set<std::string> cols{"sample_id", "path",   "level",  "unit",
                                          "label",     "label_column", "species", "sensor", "group",
                                          "up",        "true_mesh", "views", "keypoint_base", "keypoint_tip",
                                          "keypoint_width_left", "keypoint_width_right"};
  return cols;
}

void keep_label(Sample& sample, int label) {
  if (!sample.cloud.has_labels())
    fail_input(fmt::format("sample {}: {}: label {} selected but the file has no label column", sample.id,
                           sample.source_path, label));
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < sample.cloud.size(); ++i)
    if (sample.cloud.labels[i] == label) keep.push_back(i);
  if (keep.empty())
    fail_input(fmt::format("sample {}: {}: no point has label {}", sample.id, sample.source_path, label));
  sample.cloud = sample.cloud.subset(keep);
  sample.mesh.reset();
}

Vec3 parse_direction(std::string_view text, const std::string& what) {
  std::istringstream ss{std::string(text)};
  std::string parts[3], extra;
  if (!(ss >> parts[0] >> parts[1] >> parts[2]) || (ss >> extra))
    fail_input(fmt::format("{}: '{}': expected three numbers 'x y z'", what, text));
  Vec3 v;
  for (int i = 0; i < 3; ++i)
    if (!parse_double(parts[i], v[i]) || !std::isfinite(v[i]))
      fail_input(fmt::format("{}: '{}': '{}' is not a finite number", what, text, parts[i]));
  // Scale before normalising: (1e300, 1e300, 0) has an infinite norm.
  const Vec3 unit = v.stableNormalized();
  if (!(unit.allFinite() && std::abs(unit.norm() - 1.0) < 1e-12))
    fail_input(fmt::format("{}: '{}': not a direction (zero vector)", what, text));
  return unit;
}

Sample read_sample(const fs::path& path, const ReadOptions& options, std::string id, Level level,
                   ReadReport* report) {
  Geometry g = read_geometry(path, options);
  Sample s;
  s.id = std::move(id);
  s.level = level;
  s.source_unit = options.unit;
  s.source_path = path.string();
  s.cloud = std::move(g.cloud);
  s.mesh = std::move(g.mesh);
  if (report) *report = g.report;
  return s;
}

Sample SampleSource::load() const {
  if (loader) return loader();
  Sample s = meta;
  if (!path.empty()) {
    ReadOptions opts;
    opts.unit = meta.source_unit;
    opts.label_column = label_column;
    Sample read = read_sample(path, opts, meta.id, meta.level);
    s.cloud = std::move(read.cloud);
    s.mesh = std::move(read.mesh);
    s.source_path = read.source_path;
    if (label) keep_label(s, *label);
  }
  if (!views.empty()) {
    s.views = read_views(views);
    if (path.empty()) s.source_path = views.string();
  }
  return s;
}

Dataset read_dataset(const fs::path& dir) { return read_dataset(dir, nullptr); }

Dataset read_dataset(const fs::path& dir, std::vector<ManifestProblem>* problems) {
  const fs::path manifest = dir / "manifest.csv";
  if (!fs::is_directory(dir)) fail_input(fmt::format("dataset: {}: not a directory", dir.string()));
  if (!fs::exists(manifest)) fail_input(fmt::format("dataset: {}: no manifest.csv", dir.string()));
  const CsvTable table = read_csv(manifest);
  for (const char* req : {"sample_id", "path", "level", "unit"})
    if (table.column(req) < 0)
      fail_input(fmt::format("manifest: {}: missing required column '{}' (header: sample_id,path,level,unit,...)",
                             manifest.string(), req));
  for (std::size_t c = 0; c < table.header.size(); ++c)
    for (std::size_t d = 0; d < c; ++d)
      if (table.header[c] == table.header[d])
        fail_input(fmt::format("manifest: {}: column '{}' appears twice (columns {} and {})", manifest.string(),
                               table.header[c], d + 1, c + 1));
  Dataset ds;
  ds.name = fs::absolute(dir).lexically_normal().filename().string();
  if (ds.name.empty()) ds.name = fs::absolute(dir).lexically_normal().parent_path().filename().string();
  ds.root = dir;
  std::vector<std::pair<int, Trait>> trait_cols;
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    const auto& h = table.header[c];
    if (auto t = find_trait(h)) trait_cols.emplace_back(static_cast<int>(c), *t);
    else if (!known_manifest_columns().count(h)) ds.ignored_columns.push_back(h);
  }
  std::set<std::string> ids;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    const RowContext ctx{manifest, table.line_numbers[r]};
    const auto get = [&](const char* col) -> std::string {
      const int c = table.column(col);
      return c < 0 ? std::string() : row[static_cast<std::size_t>(c)];
    };
    try {
      SampleSource src;
      Sample& m = src.meta;
      m.id = get("sample_id");
      if (m.id.empty()) ctx.bad("sample_id", m.id, "empty sample id");
      if (!ids.insert(m.id).second) ctx.bad("sample_id", m.id, "duplicate sample id");
      const std::string rel = get("path"), views = get("views");
      if (!views.empty()) src.views = fs::path(views).is_absolute() ? fs::path(views) : dir / views;
      if (rel.empty() && views.empty()) ctx.bad("path", rel, "empty path (and no views)");
      if (!rel.empty()) src.path = fs::path(rel).is_absolute() ? fs::path(rel) : dir / rel;
      const std::string level = get("level"), unit = get("unit");
      if (level != "leaf" && level != "plant") ctx.bad("level", level, "expected leaf or plant");
      m.level = parse_level(level);
      try {
        m.source_unit = parse_length_unit(unit);
      } catch (const Error&) {
        ctx.bad("unit", unit, "expected m, cm or mm");
      }
      if (auto l = get("label"); !l.empty()) {
        if (rel.empty()) ctx.bad("label", l, "a label selects points of `path`, which is empty");
        src.label = parse_label(ctx, "label", l);
      }
      if (auto c = get("label_column"); !c.empty()) {
        src.label_column = parse_label(ctx, "label_column", c);
        if (*src.label_column < 0) ctx.bad("label_column", c, "columns count from 0");
      }
      if (auto mesh = get("true_mesh"); !mesh.empty())
        src.true_mesh = fs::path(mesh).is_absolute() ? fs::path(mesh) : dir / mesh;
      m.species = get("species");
      m.sensor = get("sensor");
      m.group = get("group");
      if (auto up = get("up"); !up.empty()) {
        try {
          m.frame.up = parse_direction(up, "up");
        } catch (const Error& e) {
          ctx.bad("up", up, e.what());
        }
      }
      const auto key = [&](const char* col, std::optional<Vec3>& dst) {
        if (auto t = get(col); !t.empty()) dst = parse_vec3(ctx, col, t);
      };
      key("keypoint_base", m.key_points.base);
      key("keypoint_tip", m.key_points.tip);
      key("keypoint_width_left", m.key_points.width_left);
      key("keypoint_width_right", m.key_points.width_right);
      for (const auto& [c, trait] : trait_cols) {
        const auto& text = row[static_cast<std::size_t>(c)];
        if (text.empty()) continue;
        const double v = parse_number(ctx, std::string(trait_id(trait)), text);
        if (v < 0.0) ctx.bad(std::string(trait_id(trait)), text, "truth values are non-negative");
        m.truth[trait] = v;
      }
      m.source_path = src.path.empty() ? src.views.string() : src.path.string();
      ds.samples.push_back(std::move(src));
      ds.lines.push_back(ctx.line);
    } catch (const RowError& e) {
      if (!problems) throw;
      problems->push_back(e.problem);
    }
  }
  return ds;
}

Dataset dataset_from_samples(std::string name, std::vector<Sample> samples) {
  Dataset ds;
  ds.name = std::move(name);
  for (auto& s : samples) {
    SampleSource src;
    src.meta = s;
    src.meta.cloud = {};
    src.meta.mesh.reset();
    auto shared = std::make_shared<const Sample>(std::move(s));
    src.loader = [shared] { return *shared; };
    ds.samples.push_back(std::move(src));
  }
  return ds;
}

void write_manifest(const fs::path& dir, const std::vector<ManifestEntry>& entries) {
  std::set<Trait> traits;
  bool meshes = false, views = false;
  for (const auto& e : entries) {
    for (const auto& [t, v] : e.sample->truth) traits.insert(t);
    meshes = meshes || !e.true_mesh.empty();
    views = views || !e.views.empty();
  }
  std::string out =
      "sample_id,path,level,unit,label,species,sensor,group,up,keypoint_base,keypoint_tip,"
      "keypoint_width_left,keypoint_width_right";
  if (meshes) out += ",true_mesh";
  if (views) out += ",views";
  for (auto t : traits) out += fmt::format(",{}", trait_id(t));
  out += '\n';
  const auto opt = [](const std::optional<Vec3>& v) { return v ? vec3_text(*v) : std::string(); };
  for (const auto& e : entries) {
    const Sample& s = *e.sample;
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}", csv_field(s.id), csv_field(e.relative_path),
                       level_name(s.level), unit_name(e.unit), e.label ? std::to_string(*e.label) : "",
                       csv_field(s.species), csv_field(s.sensor), csv_field(s.group), vec3_text(s.frame.up),
                       opt(s.key_points.base), opt(s.key_points.tip), opt(s.key_points.width_left),
                       opt(s.key_points.width_right));
    if (meshes) out += "," + csv_field(e.true_mesh);
    if (views) out += "," + csv_field(e.views);
    for (auto t : traits) {
      auto it = s.truth.find(t);
      out += it == s.truth.end() ? std::string(",") : fmt::format(",{:.17g}", it->second);
    }
    out += '\n';
  }
  write_file_atomic(dir / "manifest.csv", out);
}

}  // namespace tb
