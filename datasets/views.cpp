// Views directories (see views.hpp): synth's view_NN.ply + poses.csv, and
// raw depth frames described by views.csv; the 16-bit depth PNG reader.
#include "datasets/views.hpp"

#include <png.h>

#include <cmath>
#include <csetjmp>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <numbers>
#include <set>
#include <string>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/parse.hpp"
#include "datasets/read.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

std::string read_bytes(const fs::path& path, const char* who) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_input(fmt::format("{}: {}: cannot open the file", who, path.string()));
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A CSV file with '#' comment lines emptied (line numbers kept for messages).
CsvTable read_commented_csv(const fs::path& path) {
  const std::string text = read_bytes(path, "views");
  std::string kept;
  kept.reserve(text.size());
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::size_t first = start;
    while (first < end && (text[first] == ' ' || text[first] == '\t')) ++first;
    if (!(first < end && text[first] == '#')) kept.append(text, start, end - start);
    if (end < text.size()) kept += '\n';
    start = end + 1;
  }
  return parse_csv(kept, path.string());
}

struct Row {
  const fs::path& file;
  const CsvTable& table;
  std::size_t r;
  [[nodiscard]] std::size_t line() const { return table.line_numbers[r]; }
  [[nodiscard]] std::string get(const char* column) const {
    const int c = table.column(column);
    return c < 0 ? std::string() : std::string(trim(table.rows[r][static_cast<std::size_t>(c)]));
  }
  [[noreturn]] void bad(const std::string& column, const std::string& value, const std::string& why) const {
    fail_input(fmt::format("views: {}: line {}: column {} = '{}': {}", file.string(), line(), column, value, why));
  }
  [[nodiscard]] double number(const std::string& column) const {
    const std::string text = get(column.c_str());
    double v = 0.0;
    if (text.empty()) bad(column, text, "empty");
    if (!parse_double(text, v) || !std::isfinite(v)) bad(column, text, "not a finite number");
    return v;
  }
  [[nodiscard]] double number_or(const char* column, double fallback) const {
    return get(column).empty() ? fallback : number(column);
  }
  [[nodiscard]] int integer(const char* column) const {
    const std::string text = get(column);
    int v = 0;
    if (!parse_int(text, v)) bad(column, text, "not an integer");
    return v;
  }
};

void require_columns(const fs::path& file, const CsvTable& table, const std::vector<std::string>& columns) {
  for (const auto& c : columns)
    if (table.column(c) < 0) fail_input(fmt::format("views: {}: missing column '{}'", file.string(), c));
}

std::vector<std::string> matrix_columns(const char* which) {
  std::vector<std::string> out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) out.push_back(fmt::format("{}_{}{}", which, r, c));
  return out;
}

// A 3x4 matrix from 12 columns, checked to be a rotation (orthonormal, det
// +1, to 1e-6: poses are written with 17 digits, but a hand-written file
// may round).
Eigen::Isometry3d pose_of(const Row& row, const char* which) {
  const auto cols = matrix_columns(which);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int k = 0; k < 12; ++k) m(k / 4, k % 4) = row.number(cols[static_cast<std::size_t>(k)]);
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const double off = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (off > 1e-6 || r.determinant() < 0.0)
    row.bad(std::string(which) + "_00..", fmt::format("{}", r.determinant()),
            fmt::format("not a rotation (|R^T R - I| = {:.3g}, det = {:.6g})", off, r.determinant()));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.matrix() = m;
  return pose;
}

fs::path resolve(const fs::path& base, const std::string& rel) {
  const fs::path p(rel);
  return p.is_absolute() ? p : base / p;
}

}  // namespace

DepthImage read_depth_png(const fs::path& path) {
  const std::string bytes = read_bytes(path, "depth png reader");
  const auto bad = [&](const std::string& why) {
    fail_input(fmt::format("depth png reader: {}: {}", path.string(), why));
  };
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    bad("not a PNG file");
  struct Reader {
    const std::string* bytes;
    std::size_t at = 8;
    static void read(png_structp png, png_bytep out, png_size_t n) {
      auto* self = static_cast<Reader*>(png_get_io_ptr(png));
      if (self->at + n > self->bytes->size()) png_error(png, "truncated data");
      std::memcpy(out, self->bytes->data() + self->at, n);
      self->at += n;
    }
  } reader{&bytes};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    bad("libpng could not start");
  }
  DepthImage image;
  std::string problem;
  // libpng reports errors by longjmp: nothing with a destructor may be
  // created between setjmp and the reads below except `image`, which
  // lives outside.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    bad("corrupt or truncated PNG data");
  }
  png_set_read_fn(png, &reader, &Reader::read);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  const int bit_depth = png_get_bit_depth(png, info), colour = png_get_color_type(png, info);
  if (colour != PNG_COLOR_TYPE_GRAY || (bit_depth != 16 && bit_depth != 8)) {
    png_destroy_read_struct(&png, &info, nullptr);
    bad(fmt::format("expected 16-bit greyscale depth, got colour type {} at {} bits", colour, bit_depth));
  }
  if (w == 0 || h == 0 || w > 100000 || h > 100000 || static_cast<std::uint64_t>(w) * h > 400000000ull) {
    png_destroy_read_struct(&png, &info, nullptr);
    bad(fmt::format("implausible size {} x {}", w, h));
  }
  if (bit_depth == 16) png_set_swap(png);  // PNG stores big-endian; we want host order (little-endian)
  png_read_update_info(png, info);
  image.width = static_cast<int>(w);
  image.height = static_cast<int>(h);
  image.depth.assign(static_cast<std::size_t>(w) * h, 0);
  if (bit_depth == 16) {
    for (png_uint_32 j = 0; j < h; ++j)
      png_read_row(png, reinterpret_cast<png_bytep>(image.depth.data() + static_cast<std::size_t>(j) * w), nullptr);
  } else {
    std::vector<png_byte> row(w);
    for (png_uint_32 j = 0; j < h; ++j) {
      png_read_row(png, row.data(), nullptr);
      for (png_uint_32 i = 0; i < w; ++i) image.depth[static_cast<std::size_t>(j) * w + i] = row[i];
    }
  }
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

PointCloud depth_to_cloud(const DepthImage& image, const DepthIntrinsics& k, const std::string& what) {
  if (!(k.fx > 0.0 && k.fy > 0.0 && std::isfinite(k.fx) && std::isfinite(k.fy)))
    fail_input(fmt::format("{}: focal lengths must be > 0, got fx = {}, fy = {}", what, k.fx, k.fy));
  if (!std::isfinite(k.cx) || !std::isfinite(k.cy) || !std::isfinite(k.pixel_offset))
    fail_input(fmt::format("{}: principal point ({}, {}) or pixel offset {} not finite", what, k.cx, k.cy,
                           k.pixel_offset));
  if (!(k.depth_unit > 0.0 && std::isfinite(k.depth_unit)))
    fail_input(fmt::format("{}: depth unit must be > 0 m, got {}", what, k.depth_unit));
  if (image.depth.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    fail_input(fmt::format("{}: {} depths for {} x {} pixels", what, image.depth.size(), image.width, image.height));
  PointCloud cloud;
  for (int j = 0; j < image.height; ++j)
    for (int i = 0; i < image.width; ++i) {
      const std::uint16_t d = image.depth[static_cast<std::size_t>(j) * image.width + i];
      if (d == 0) continue;
      const double z = d * k.depth_unit;
      if (z < k.min_depth || z > k.max_depth) continue;
      cloud.points.emplace_back((i + k.pixel_offset - k.cx) / k.fx * z, (j + k.pixel_offset - k.cy) / k.fy * z, z);
    }
  return cloud;
}

std::vector<ScanView> read_synth_views(const fs::path& poses_csv) {
  const CsvTable table = read_commented_csv(poses_csv);
  std::vector<std::string> required{"view", "table_angle_deg"};
  for (auto& c : matrix_columns("reported")) required.push_back(c);
  require_columns(poses_csv, table, required);
  bool has_true = true;
  for (const auto& c : matrix_columns("true")) has_true = has_true && table.column(c) >= 0;
  if (table.rows.empty()) fail_input(fmt::format("views: {}: no views (no rows)", poses_csv.string()));
  const fs::path dir = poses_csv.parent_path();
  std::vector<ScanView> views;
  std::set<int> seen;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const Row row{poses_csv, table, r};
    const int v = row.integer("view");
    if (v < 0) row.bad("view", row.get("view"), "views count from 0");
    if (!seen.insert(v).second) row.bad("view", row.get("view"), "view listed twice");
    ScanView view;
    view.table_angle_deg = row.number("table_angle_deg");
    view.reported_pose = pose_of(row, "reported");
    if (has_true && !row.get("true_00").empty()) view.true_pose = pose_of(row, "true");
    const fs::path cloud = dir / fmt::format("view_{:02d}.ply", v);
    if (!fs::exists(cloud))
      fail_input(fmt::format("views: {}: line {}: view {}: no file {}", poses_csv.string(), row.line(), v,
                             cloud.string()));
    ReadOptions ro;
    ro.allow_empty = true;  // a view may see nothing (all out of range)
    view.cloud = read_geometry(cloud, ro).cloud;
    views.push_back(std::move(view));
  }
  return views;
}

std::vector<ScanView> read_depth_views(const fs::path& views_csv) {
  const CsvTable table = read_commented_csv(views_csv);
  require_columns(views_csv, table,
                  {"view", "depth", "fx", "fy", "cx", "cy", "table_angle_deg", "axis_x", "axis_y", "axis_z",
                   "axis_dx", "axis_dy", "axis_dz"});
  if (table.rows.empty()) fail_input(fmt::format("views: {}: no views (no rows)", views_csv.string()));
  const fs::path dir = views_csv.parent_path();
  std::vector<ScanView> views;
  std::set<int> seen;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const Row row{views_csv, table, r};
    const int v = row.integer("view");
    if (!seen.insert(v).second) row.bad("view", row.get("view"), "view listed twice");
    DepthIntrinsics k;
    k.fx = row.number("fx");
    k.fy = row.number("fy");
    k.cx = row.number("cx");
    k.cy = row.number("cy");
    if (!(k.fx > 0.0)) row.bad("fx", row.get("fx"), "must be > 0");
    if (!(k.fy > 0.0)) row.bad("fy", row.get("fy"), "must be > 0");
    k.depth_unit = row.number_or("depth_unit_m", 0.001);
    if (!(k.depth_unit > 0.0)) row.bad("depth_unit_m", row.get("depth_unit_m"), "must be > 0");
    k.pixel_offset = row.number_or("pixel_offset", 0.5);
    k.min_depth = row.number_or("min_depth_m", 0.0);
    k.max_depth = row.number_or("max_depth_m", std::numeric_limits<double>::infinity());
    if (!(k.min_depth <= k.max_depth))
      row.bad("min_depth_m", row.get("min_depth_m"), fmt::format("above max_depth_m = {}", k.max_depth));
    const Vec3 point(row.number("axis_x"), row.number("axis_y"), row.number("axis_z"));
    const Vec3 dir3(row.number("axis_dx"), row.number("axis_dy"), row.number("axis_dz"));
    if (!(dir3.norm() > 0.0)) row.bad("axis_dx", row.get("axis_dx"), "the axis direction is the zero vector");
    const std::string depth = row.get("depth");
    if (depth.empty()) row.bad("depth", depth, "empty path");
    const fs::path png = resolve(dir, depth);
    if (!fs::exists(png)) row.bad("depth", depth, fmt::format("no file {}", png.string()));
    ScanView view;
    view.table_angle_deg = row.number("table_angle_deg");
    try {
      view.reported_pose = turntable_pose_from_axis(point, dir3, view.table_angle_deg);
    } catch (const Error& e) {
      row.bad("axis_dx", row.get("axis_dx"), e.what());
    }
    view.cloud = depth_to_cloud(read_depth_png(png), k, fmt::format("views: {}: line {}", views_csv.string(), row.line()));
    views.push_back(std::move(view));
  }
  return views;
}

std::vector<ScanView> read_views(const fs::path& dir) {
  if (!fs::is_directory(dir)) fail_input(fmt::format("views: {}: not a directory", dir.string()));
  const fs::path poses = dir / "poses.csv", depth = dir / "views.csv";
  const bool has_poses = fs::exists(poses), has_depth = fs::exists(depth);
  if (has_poses && has_depth)
    fail_input(fmt::format("views: {}: holds both poses.csv and views.csv: which views are meant?", dir.string()));
  if (has_poses) return read_synth_views(poses);
  if (has_depth) return read_depth_views(depth);
  fail_input(fmt::format("views: {}: no poses.csv (synthetic views) or views.csv (depth frames)", dir.string()));
}

}  // namespace tb
