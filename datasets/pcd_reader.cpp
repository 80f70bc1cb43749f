// PCD reader (PCL's Point Cloud Data format, v0.7; v0.6 and v0.5 headers
// too): DATA ascii, binary and binary_compressed.
//
// Takes the fields x y z (required), normal_x normal_y normal_z, rgb (packed
// float or uint32, 0x00RRGGBB) or rgba, and label (integer values); every
// other field, of any SIZE and COUNT, is skipped. Missing SIZE, TYPE or
// COUNT lines default to 4, F and 1 (as older writers omitted them); a
// missing POINTS line is WIDTH × HEIGHT.
//
// binary_compressed stores two uint32 sizes and then LZF-compressed data
// that, once decompressed, is column-major (all x, then all y, ...). The
// sizes are checked against the header and the file before anything is
// allocated, and the LZF decoding is PCL's own (pcl::lzfDecompress).
#include <pcl/io/lzf.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/pcl_console.hpp"
#include "datasets/reader_support.hpp"

namespace tb::internal {
namespace {

enum class PcdData { Ascii, Binary, BinaryCompressed };

struct PcdField {
  std::string name;
  ScalarType type = ScalarType::Float32;
  std::size_t count = 1;
  std::size_t offset = 0;  // bytes from the start of a point's record
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::size_t point_bytes = 0;
  std::uint64_t points = 0;
  PcdData data = PcdData::Ascii;
  std::size_t body_offset = 0;
  std::size_t body_first_line = 0;
};

std::optional<ScalarType> pcd_type(char type, std::uint64_t size) {
  switch (type) {
    case 'I':
      if (size == 1) return ScalarType::Int8;
      if (size == 2) return ScalarType::Int16;
      if (size == 4) return ScalarType::Int32;
      if (size == 8) return ScalarType::Int64;
      break;
    case 'U':
      if (size == 1) return ScalarType::UInt8;
      if (size == 2) return ScalarType::UInt16;
      if (size == 4) return ScalarType::UInt32;
      if (size == 8) return ScalarType::UInt64;
      break;
    case 'F':
      if (size == 4) return ScalarType::Float32;
      if (size == 8) return ScalarType::Float64;
      break;
    default: break;
  }
  return std::nullopt;
}

PcdHeader parse_header(const Source& source, std::string_view data) {
  LineCursor lines(data);
  std::string_view line;
  std::vector<std::string_view> words;
  std::vector<std::string> names;
  std::vector<std::uint64_t> sizes, counts;
  std::string types;
  std::optional<std::uint64_t> width, height, points;
  std::optional<PcdData> encoding;
  const auto where = [&] { return "header line " + std::to_string(lines.line_number()) + ": "; };
  const auto numbers = [&](std::string_view key) {
    std::vector<std::uint64_t> out;
    for (std::size_t i = 1; i < words.size(); ++i) {
      std::uint64_t v;
      if (!parse_uint64(words[i], v))
        source.fail(where() + std::string(key) + " value " + shown(words[i]) + " is not a non-negative integer");
      out.push_back(v);
    }
    return out;
  };
  const auto one_number = [&](std::string_view key) {
    const auto values = numbers(key);
    if (values.size() != 1) source.fail(where() + std::string(key) + " needs one value");
    return values[0];
  };

  while (!encoding) {
    if (!lines.next(line)) source.fail("header has no DATA line");
    split(line, kWhitespace, words);
    if (words.empty() || words[0].front() == '#') continue;
    const std::string_view key = words[0];
    if (key == "VERSION") {
      continue;
    } else if (key == "FIELDS" || key == "COLUMNS") {
      names.assign(words.begin() + 1, words.end());
    } else if (key == "SIZE") {
      sizes = numbers(key);
    } else if (key == "TYPE") {
      types.clear();
      for (std::size_t i = 1; i < words.size(); ++i) {
        if (words[i].size() != 1) source.fail(where() + "TYPE " + shown(words[i]) + " is not one of I, U, F");
        types += words[i][0];
      }
    } else if (key == "COUNT") {
      counts = numbers(key);
    } else if (key == "WIDTH") {
      width = one_number(key);
    } else if (key == "HEIGHT") {
      height = one_number(key);
    } else if (key == "POINTS") {
      points = one_number(key);
    } else if (key == "VIEWPOINT") {
      continue;
    } else if (key == "DATA") {
      const std::string_view kind = words.size() > 1 ? words[1] : std::string_view{};
      if (kind == "ascii")
        encoding = PcdData::Ascii;
      else if (kind == "binary")
        encoding = PcdData::Binary;
      else if (kind == "binary_compressed")
        encoding = PcdData::BinaryCompressed;
      else
        source.fail(where() + "unknown DATA " + shown(kind) + " (known: ascii, binary, binary_compressed)");
    } else {
      source.fail(where() + "unknown header entry " + shown(key) + " (not a PCD file?)");
    }
  }

  if (names.empty()) source.fail("header has no FIELDS line");
  const std::size_t n = names.size();
  if (sizes.empty()) sizes.assign(n, 4);
  if (types.empty()) types.assign(n, 'F');
  if (counts.empty()) counts.assign(n, 1);
  if (sizes.size() != n || types.size() != n || counts.size() != n)
    source.fail("header lists " + std::to_string(n) + " FIELDS but " + std::to_string(sizes.size()) + " SIZE, " +
                std::to_string(types.size()) + " TYPE and " + std::to_string(counts.size()) + " COUNT values");

  PcdHeader header;
  for (std::size_t i = 0; i < n; ++i) {
    const auto type = pcd_type(types[i], sizes[i]);
    if (!type)
      source.fail("field '" + names[i] + "' has TYPE " + std::string(1, types[i]) + " with SIZE " +
                  std::to_string(sizes[i]) + ", not a known type");
    // The COUNT bound keeps point_bytes far from overflow.
    if (counts[i] == 0 || counts[i] > 1'000'000)
      source.fail("field '" + names[i] + "' has COUNT " + std::to_string(counts[i]));
    header.fields.push_back({names[i], *type, static_cast<std::size_t>(counts[i]), header.point_bytes});
    header.point_bytes += size_of(*type) * static_cast<std::size_t>(counts[i]);
  }
  if (points) {
    header.points = *points;
  } else if (width) {
    const std::uint64_t h = height.value_or(1);
    if (h != 0 && *width > std::numeric_limits<std::uint64_t>::max() / h)
      source.fail("WIDTH " + std::to_string(*width) + " × HEIGHT " + std::to_string(h) + " overflows");
    header.points = *width * h;
  } else {
    source.fail("header has neither POINTS nor WIDTH");
  }
  // Keeps points × point_bytes (compared with the file's size later) exact.
  if (header.points > std::numeric_limits<std::uint64_t>::max() / header.point_bytes)
    source.fail("header declares " + std::to_string(header.points) + " points, more than any file can hold");
  header.data = *encoding;
  header.body_offset = lines.offset();
  header.body_first_line = lines.line_number() + 1;
  return header;
}

// What a field is used for.
enum class Role { Skip, X, Y, Z, NX, NY, NZ, Rgb, Label };
constexpr std::size_t kRoles = static_cast<std::size_t>(Role::Label) + 1;
using RoleValues = std::array<double, kRoles>;

std::vector<Role> field_roles(const Source& source, const std::vector<PcdField>& fields) {
  struct Named {
    std::string_view name;
    Role role;
  };
  static constexpr std::array kNames{
      Named{"x", Role::X},         Named{"y", Role::Y},         Named{"z", Role::Z},
      Named{"normal_x", Role::NX}, Named{"normal_y", Role::NY}, Named{"normal_z", Role::NZ},
      Named{"rgb", Role::Rgb},     Named{"rgba", Role::Rgb},    Named{"label", Role::Label},
  };
  std::vector<Role> roles(fields.size(), Role::Skip);
  std::vector<Role> taken;
  for (std::size_t i = 0; i < fields.size(); ++i)
    for (const auto& n : kNames)
      if (n.name == fields[i].name && std::find(taken.begin(), taken.end(), n.role) == taken.end()) {
        if (fields[i].count != 1)
          source.fail("field '" + fields[i].name + "' has COUNT " + std::to_string(fields[i].count) + ", expected 1");
        if (n.role == Role::Rgb && size_of(fields[i].type) != 4)
          source.fail("field '" + fields[i].name + "' has SIZE " + std::to_string(size_of(fields[i].type)) +
                      ", expected 4 (packed colour)");
        roles[i] = n.role;
        taken.push_back(n.role);
      }
  for (const auto& [role, name] : {std::pair{Role::X, "x"}, std::pair{Role::Y, "y"}, std::pair{Role::Z, "z"}})
    if (std::find(taken.begin(), taken.end(), role) == taken.end())
      source.fail(std::string("header has no field '") + name + "'");
  const bool normals = std::count_if(taken.begin(), taken.end(),
                                     [](Role r) { return r == Role::NX || r == Role::NY || r == Role::NZ; }) == 3;
  if (!normals)
    for (auto& r : roles)
      if (r == Role::NX || r == Role::NY || r == Role::NZ) r = Role::Skip;
  return roles;
}

Rgb unpack_rgb(std::uint32_t packed) {
  return {static_cast<std::uint8_t>((packed >> 16) & 0xff), static_cast<std::uint8_t>((packed >> 8) & 0xff),
          static_cast<std::uint8_t>(packed & 0xff)};
}

// Fills the cloud, one point at a time, from the values of the fields that
// field_roles() picked.
class CloudBuilder {
 public:
  CloudBuilder(const Source& source, const PcdHeader& header, PointCloud& cloud, std::size_t reserve)
      : source_(source), roles_(field_roles(source, header.fields)), cloud_(cloud) {
    const auto has = [&](Role r) { return std::find(roles_.begin(), roles_.end(), r) != roles_.end(); };
    normals_ = has(Role::NX);
    colours_ = has(Role::Rgb);
    labels_ = has(Role::Label);
    cloud_.points.reserve(reserve);
    if (normals_) cloud_.normals.reserve(reserve);
    if (colours_) cloud_.colors.reserve(reserve);
    if (labels_) cloud_.labels.reserve(reserve);
  }

  [[nodiscard]] Role role(std::size_t field) const { return roles_[field]; }

  // One point from its used fields' values (indexed by Role), and the packed
  // colour bits.
  void add(std::uint64_t index, const RoleValues& v, std::uint32_t rgb_bits) {
    const auto at = [&](Role r) { return v[static_cast<std::size_t>(r)]; };
    cloud_.points.emplace_back(at(Role::X), at(Role::Y), at(Role::Z));
    if (normals_) cloud_.normals.emplace_back(at(Role::NX), at(Role::NY), at(Role::NZ));
    if (colours_) cloud_.colors.push_back(unpack_rgb(rgb_bits));
    if (labels_) {
      if (!is_int_value(at(Role::Label)))
        source_.fail("point " + std::to_string(index) + ": label " + std::to_string(at(Role::Label)) +
                     " is not an integer that fits an int");
      cloud_.labels.push_back(static_cast<int>(at(Role::Label)));
    }
  }

 private:
  const Source& source_;
  std::vector<Role> roles_;
  PointCloud& cloud_;
  bool normals_ = false, colours_ = false, labels_ = false;
};

std::string data_ends(const PcdHeader& header, std::uint64_t complete, bool binary) {
  return std::string(binary ? "truncated binary data: " : "") + "header declares " + std::to_string(header.points) +
         " points, data ends after " + std::to_string(complete);
}

// Binary point data where field f of point i starts at
// base + column_start[f] + i * point_stride[f]: row-major for DATA binary,
// column-major for decompressed binary_compressed.
void read_binary_points(const Source& source, const PcdHeader& header, const char* base,
                        const std::vector<std::size_t>& column_start, const std::vector<std::size_t>& point_stride,
                        PointCloud& cloud) {
  CloudBuilder builder(source, header, cloud, static_cast<std::size_t>(header.points));
  RoleValues v{};
  for (std::uint64_t i = 0; i < header.points; ++i) {
    std::uint32_t rgb_bits = 0;
    for (std::size_t f = 0; f < header.fields.size(); ++f) {
      const Role role = builder.role(f);
      if (role == Role::Skip) continue;
      const char* at = base + column_start[f] + static_cast<std::size_t>(i) * point_stride[f];
      if (role == Role::Rgb)
        std::memcpy(&rgb_bits, at, sizeof rgb_bits);
      else
        v[static_cast<std::size_t>(role)] = decode_scalar(at, header.fields[f].type, false);
    }
    builder.add(i, v, rgb_bits);
  }
}

void read_binary(const Source& source, const PcdHeader& header, std::string_view body, PointCloud& cloud) {
  const std::uint64_t complete = body.size() / header.point_bytes;
  if (complete < header.points) source.fail(data_ends(header, complete, true));
  std::vector<std::size_t> start, stride;
  for (const auto& f : header.fields) {
    start.push_back(f.offset);
    stride.push_back(header.point_bytes);
  }
  read_binary_points(source, header, body.data(), start, stride, cloud);
}

void read_compressed(const Source& source, const PcdHeader& header, std::string_view body, PointCloud& cloud) {
  if (body.size() < 8)
    source.fail("truncated binary data: binary_compressed needs 8 bytes of sizes, the file has " +
                std::to_string(body.size()) + " after the header");
  std::uint32_t compressed = 0, uncompressed = 0;
  std::memcpy(&compressed, body.data(), 4);
  std::memcpy(&uncompressed, body.data() + 4, 4);
  const std::string_view payload = body.substr(8);
  const std::uint64_t expected = header.points * header.point_bytes;
  if (uncompressed != expected)
    source.fail("binary_compressed uncompressed size " + std::to_string(uncompressed) + " bytes, but the header's " +
                std::to_string(header.points) + " points of " + std::to_string(header.point_bytes) +
                " bytes need " + std::to_string(expected));
  if (compressed > payload.size())
    source.fail("truncated binary data: binary_compressed size " + std::to_string(compressed) + " bytes, the file has " +
                std::to_string(payload.size()) + " after the header");
  if (expected == 0) return;
  // One LZF back reference (3 bytes) expands to at most 264 bytes, so a
  // larger claim is corrupt: refusing it keeps allocation proportional to
  // the file. pcl::lzfDecompress also reads one byte before checking its
  // input length, so it must never get an empty input.
  constexpr std::uint64_t kMaxLzfExpansion = 88;
  if (compressed == 0 || expected > kMaxLzfExpansion * compressed)
    source.fail("binary_compressed claims " + std::to_string(compressed) + " compressed bytes for " +
                std::to_string(expected) + " uncompressed, more than LZF can expand them to");

  std::vector<char> raw(static_cast<std::size_t>(expected));
  use_pcl_console();
  const unsigned got = pcl::lzfDecompress(payload.data(), compressed, raw.data(), uncompressed);
  if (got != uncompressed)
    source.fail("binary_compressed data is corrupt: LZF decoding gave " + std::to_string(got) + " of " +
                std::to_string(uncompressed) + " bytes");
  std::vector<std::size_t> start, stride;
  for (const auto& f : header.fields) {
    start.push_back(f.offset * static_cast<std::size_t>(header.points));
    stride.push_back(size_of(f.type) * f.count);
  }
  read_binary_points(source, header, raw.data(), start, stride, cloud);
}

// A packed colour written as text: PCL writes the uint32 (since 1.7),
// older writers the float whose bits are the colour.
bool parse_rgb_token(std::string_view token, std::uint32_t& bits) {
  std::uint64_t as_int;
  if (parse_uint64(token, as_int) && as_int <= std::numeric_limits<std::uint32_t>::max()) {
    bits = static_cast<std::uint32_t>(as_int);
    return true;
  }
  double as_double;
  if (!parse_double(token, as_double)) return false;
  bits = std::bit_cast<std::uint32_t>(static_cast<float>(as_double));
  return true;
}

void read_ascii(const Source& source, const PcdHeader& header, std::string_view body, PointCloud& cloud) {
  std::size_t values_per_point = 0;
  for (const auto& f : header.fields) values_per_point += f.count;
  CloudBuilder builder(source, header, cloud, reservable(header.points, body.size(), 2 * values_per_point));

  LineCursor lines(body);
  std::string_view line;
  std::vector<std::string_view> tokens;
  RoleValues v{};
  std::uint64_t point = 0;
  while (point < header.points) {
    if (!lines.next(line)) source.fail(data_ends(header, point, false));
    split(line, kWhitespace, tokens);
    if (tokens.empty()) continue;
    const std::size_t line_number = header.body_first_line + lines.line_number() - 1;
    if (tokens.size() != values_per_point)
      source.fail("line " + std::to_string(line_number) + ": " + std::to_string(tokens.size()) +
                  " values, the header declares " + std::to_string(values_per_point) + " per point");
    std::uint32_t rgb_bits = 0;
    std::size_t t = 0;
    for (std::size_t f = 0; f < header.fields.size(); t += header.fields[f].count, ++f) {
      const Role role = builder.role(f);
      if (role == Role::Skip) continue;
      double& value = v[static_cast<std::size_t>(role)];
      const bool ok = role == Role::Rgb ? parse_rgb_token(tokens[t], rgb_bits) : parse_double(tokens[t], value);
      // The declared type holds the value, as in the binary encodings.
      if (role != Role::Rgb && header.fields[f].type == ScalarType::Float32) value = to_float_precision(value);
      if (!ok)
        source.fail("line " + std::to_string(line_number) + ": " + shown(tokens[t]) + " in field '" +
                    header.fields[f].name + "' is not a number");
    }
    builder.add(point, v, rgb_bits);
    ++point;
  }
}

}  // namespace

RawGeometry read_pcd(const Source& source, std::string_view data, const ReadOptions&) {
  const PcdHeader header = parse_header(source, data);
  const std::string_view body = data.substr(header.body_offset);
  RawGeometry out;
  switch (header.data) {
    case PcdData::Ascii:
      read_ascii(source, header, body, out.cloud);
      out.format = "pcd-ascii";
      break;
    case PcdData::Binary:
      read_binary(source, header, body, out.cloud);
      out.format = "pcd-binary";
      break;
    case PcdData::BinaryCompressed:
      read_compressed(source, header, body, out.cloud);
      out.format = "pcd-binary_compressed";
      break;
  }
  return out;
}

}  // namespace tb::internal
