// Crop files (crop_file.hpp): the key table, the checked parser and the
// commented writer. The table is the one place a key is declared; parser,
// writer and the key listing all walk it in order.
#include "synthetic/crop_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "synthetic/sensor_depth_camera.hpp"

namespace tb {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A valid range; bounds inclusive unless marked open.
struct Bounds {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  [[nodiscard]] bool contains(double v) const {
    return !std::isnan(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  [[nodiscard]] std::string text() const {
    const auto num = [](double x) {
      if (std::isinf(x)) return std::string(x < 0 ? "-inf" : "inf");
      if (x == std::floor(x) && std::abs(x) < 1e9) return fmt::format("{}", static_cast<long long>(x));
      return fmt::format("{:.4g}", x);  // 4 pi as 12.57: a bound, not a value to round-trip
    };
    return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", num(lo), num(hi), hi_open ? ")" : "]");
  }
};
constexpr Bounds closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Bounds open_closed(double lo, double hi) { return {lo, hi, true, false}; }
constexpr Bounds closed_open(double lo, double hi) { return {lo, hi, false, true}; }
constexpr Bounds open(double lo, double hi) { return {lo, hi, true, true}; }

enum class Type { Real, Integer, Interval, IntegerInterval, IntegerList, Text, Name, Choice };

// A value as the table moves it between a Preset and a file.
struct Value {
  double number = 0.0;
  LeafRange interval;
  std::vector<int> list;
  std::string text;
};

struct Key {
  std::string path;  // "leaf.length_m"
  Type type = Type::Real;
  Bounds bounds;     // of the number, of each end, of each element
  std::vector<std::string> choices;
  std::string unit, meaning, source;
  // When the key is used; unused keys must be absent (a user editing one
  // would see no effect). `when` says it in words for the messages.
  std::function<bool(const Preset&)> applies;
  std::string when;
  bool list_may_be_empty = false;
  std::function<Value(const Preset&)> get;
  std::function<void(Preset&, const Value&)> set;
};

const std::vector<std::string> kSections = {"plant", "leaf", "rig", "mvs"};

std::string section_of(const std::string& path) {
  const auto dot = path.find('.');
  return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

bool always(const Preset&) { return true; }
bool plants(const Preset& p) { return p.plants; }
bool leaves(const Preset& p) { return !p.plants; }
bool lettuce(const Preset& p) { return p.plants && p.architecture == PlantKind::Lettuce; }
bool not_lettuce(const Preset& p) { return !lettuce(p); }
bool gielis(const Preset& p) { return p.leaf.family == OutlineFamily::Gielis; }
bool strap(const Preset& p) { return p.leaf.family == OutlineFamily::Strap; }
bool petioles(const Preset& p) { return p.leaf.petiole_probability > 0.0; }

// Builders of the table's rows. A row's `field` hands out a reference into
// a Preset; getters apply it to a const Preset through const_cast and only
// read, so one accessor serves both directions.
class Table {
 public:
  Table& real(std::string path, std::function<double&(Preset&)> field, Bounds b, std::string unit, std::string meaning,
              std::string source, std::function<bool(const Preset&)> applies = always, std::string when = "") {
    Key k = base(std::move(path), Type::Real, b, std::move(unit), std::move(meaning), std::move(source),
                 std::move(applies), std::move(when));
    k.get = [field](const Preset& p) { Value v; v.number = field(const_cast<Preset&>(p)); return v; };
    k.set = [field](Preset& p, const Value& v) { field(p) = v.number; };
    keys_.push_back(std::move(k));
    return *this;
  }
  Table& integer(std::string path, std::function<int&(Preset&)> field, Bounds b, std::string unit, std::string meaning,
                 std::string source, std::function<bool(const Preset&)> applies = always, std::string when = "") {
    Key k = base(std::move(path), Type::Integer, b, std::move(unit), std::move(meaning), std::move(source),
                 std::move(applies), std::move(when));
    k.get = [field](const Preset& p) { Value v; v.number = field(const_cast<Preset&>(p)); return v; };
    k.set = [field](Preset& p, const Value& v) { field(p) = static_cast<int>(v.number); };
    keys_.push_back(std::move(k));
    return *this;
  }
  Table& interval(std::string path, std::function<LeafRange&(Preset&)> field, Bounds b, std::string unit,
                  std::string meaning, std::string source, std::function<bool(const Preset&)> applies = always,
                  std::string when = "", bool integers = false) {
    Key k = base(std::move(path), integers ? Type::IntegerInterval : Type::Interval, b, std::move(unit),
                 std::move(meaning), std::move(source), std::move(applies), std::move(when));
    k.get = [field](const Preset& p) { Value v; v.interval = field(const_cast<Preset&>(p)); return v; };
    k.set = [field](Preset& p, const Value& v) { field(p) = v.interval; };
    keys_.push_back(std::move(k));
    return *this;
  }
  Table& leaf_range(std::string name, LeafRange LeafRanges::*field, Bounds b, std::string unit, std::string meaning,
                    std::string source, std::function<bool(const Preset&)> applies = always, std::string when = "") {
    return interval("leaf." + std::move(name), [field](Preset& p) -> LeafRange& { return p.leaf.*field; }, b,
                    std::move(unit), std::move(meaning), std::move(source), std::move(applies), std::move(when));
  }
  Table& integer_list(std::string path, std::function<std::vector<int>&(Preset&)> field, Bounds b, std::string unit,
                      std::string meaning, std::string source, bool may_be_empty,
                      std::function<bool(const Preset&)> applies = always, std::string when = "") {
    Key k = base(std::move(path), Type::IntegerList, b, std::move(unit), std::move(meaning), std::move(source),
                 std::move(applies), std::move(when));
    k.list_may_be_empty = may_be_empty;
    k.get = [field](const Preset& p) { Value v; v.list = field(const_cast<Preset&>(p)); return v; };
    k.set = [field](Preset& p, const Value& v) { field(p) = v.list; };
    keys_.push_back(std::move(k));
    return *this;
  }
  Table& text(std::string path, std::function<std::string&(Preset&)> field, std::string meaning, std::string source,
              bool name = false, std::function<bool(const Preset&)> applies = always, std::string when = "") {
    Key k = base(std::move(path), name ? Type::Name : Type::Text, {}, "", std::move(meaning), std::move(source),
                 std::move(applies), std::move(when));
    k.get = [field](const Preset& p) { Value v; v.text = field(const_cast<Preset&>(p)); return v; };
    k.set = [field](Preset& p, const Value& v) { field(p) = v.text; };
    keys_.push_back(std::move(k));
    return *this;
  }
  // An enumerated value: `names` in the order of `values`.
  template <class T>
  Table& choice(std::string path, std::function<T&(Preset&)> field, std::vector<std::string> names,
                std::vector<T> values, std::string meaning, std::string source,
                std::function<bool(const Preset&)> applies = always, std::string when = "") {
    Key k = base(std::move(path), Type::Choice, {}, "", std::move(meaning), std::move(source), std::move(applies),
                 std::move(when));
    k.choices = names;
    k.get = [field, names, values](const Preset& p) {
      Value v;
      const T& x = field(const_cast<Preset&>(p));
      for (std::size_t i = 0; i < values.size(); ++i)
        if (values[i] == x) v.text = names[i];
      return v;
    };
    k.set = [field, names, values](Preset& p, const Value& v) {
      for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == v.text) field(p) = values[i];
    };
    keys_.push_back(std::move(k));
    return *this;
  }
  [[nodiscard]] const std::vector<Key>& keys() const { return keys_; }

 private:
  static Key base(std::string path, Type type, Bounds b, std::string unit, std::string meaning, std::string source,
                  std::function<bool(const Preset&)> applies, std::string when) {
    Key k;
    k.path = std::move(path);
    k.type = type;
    k.bounds = b;
    k.unit = std::move(unit);
    k.meaning = std::move(meaning);
    k.source = std::move(source);
    k.applies = std::move(applies);
    k.when = std::move(when);
    return k;
  }
  std::vector<Key> keys_;
};

// The table. Order matters: a key's `applies` may read only keys above it
// (level, plant.architecture, leaf.outline, leaf.petiole_probability).
const std::vector<Key>& table() {
  static const Table t = [] {
    Table t;
    const std::string per_crop_leaf = "per crop: leaf.source";
    const std::string per_crop_rig = "per crop: rig.source";
    t.text("name", [](Preset& p) -> std::string& { return p.name; },
           "the preset's name: sample ids are NAME_0001, ...; it also seeds every draw, so a renamed copy draws "
           "other samples",
           "ours", true)
        .text("description", [](Preset& p) -> std::string& { return p.description; },
              "one line: the crop, the sensor, the paper and section it imitates", "ours")
        .text("species", [](Preset& p) -> std::string& { return p.species; }, "the manifest's species column",
              "the paper's crop")
        .choice<bool>("level", [](Preset& p) -> bool& { return p.plants; }, {"leaf", "plant"}, {false, true},
                      "single leaves (leaf rows only) or whole plants (a plant row and a row per seen leaf)",
                      "the paper's experiment")
        .integer("count", [](Preset& p) -> int& { return p.count; }, closed(1, 100000), "samples",
                 "samples written when synth has no --count", "the paper's sample count (description)")
        .choice<SensorKind>("sensor", [](Preset& p) -> SensorKind& { return p.sensor; },
                            {"kinect_v2", "sr4000", "mvs", "ideal"},
                            {SensorKind::KinectV2, SensorKind::Sr4000, SensorKind::Mvs, SensorKind::Ideal},
                            "the simulated sensor (synth --sensor overrides it)", "the paper's sensor")
        .text("group", [](Preset& p) -> std::string& { return p.group; },
              "the manifest's group of every sample; with several plant.leaf_counts GROUP_k (k the entry), with "
              "plant.days GROUP_DAY",
              "the paper's grouping");

    // Plants.
    t.choice<PlantKind>("plant.architecture", [](Preset& p) -> PlantKind& { return p.architecture; },
                        {"maize", "maize_tall", "lettuce", "maranta", "dieffenbachia"},
                        {PlantKind::Maize, PlantKind::MaizeTall, PlantKind::Lettuce, PlantKind::Maranta,
                         PlantKind::Dieffenbachia},
                        "stem, pot and phyllotaxis as synthetic/plant.hpp draws them: V3 maize seedling, tall maize, "
                        "lettuce rosette, potted ornamentals",
                        "corn-tof 3.1, corn-kinect Table 1, lettuce-kinect 2.7, mvs-ornamentals III-A", plants,
                        "level plant")
        .integer_list("plant.leaf_counts", [](Preset& p) -> std::vector<int>& { return p.leaf_counts; },
                      closed(1, 200), "leaves",
                      "leaves of sample i: entry i mod the list's length; [] draws the architecture's own range",
                      "mvs-ornamentals III-C (23 / 21 and 10 / 8 leaves); [] ours", true, plants, "level plant")
        .integer_list("plant.days", [](Preset& p) -> std::vector<int>& { return p.days; }, closed(28, 71), "days",
                      "days after sowing of sample i: entry i mod the list's length", "lettuce-kinect 2.7", false,
                      lettuce, "plant.architecture lettuce")
        .interval("plant.outer_leaf_length_m", [](Preset& p) -> LeafRange& { return p.outer_leaf_length; },
                  open_closed(0, 0.5), "m",
                  "the outer leaf's length at day 28 and at day 71, linear in between; inner leaves shorter",
                  "ours: typical of butter lettuce", lettuce, "plant.architecture lettuce")
        .choice<bool>("plant.separate_leaves", [](Preset& p) -> bool& { return p.separate_leaves; }, {"on", "off"},
                      {true, false},
                      "a leaf whose blade or petiole crosses an earlier leaf is turned about the stem (5 deg steps, "
                      "up to 90 deg) to the first azimuth where it only touches: real leaves lie on one another "
                      "but never pass through",
                      "mvs-ornamentals II-F, Fig. 5 (its overlaps are all contacts); steps ours; off keeps the drawn "
                      "azimuths", plants, "level plant");

    // Leaves.
    t.real("leaf.face_camera_within_deg", [](Preset& p) -> double& { return p.face_camera_within_deg; },
           open_closed(0, 90), "deg",
           "a leaf whose blade turns further from the camera is drawn again (a complete, unoccluded leaf)",
           "ours, after eggplant-lw 2.1", leaves, "level leaf")
        .choice<OutlineFamily>("leaf.outline", [](Preset& p) -> OutlineFamily& { return p.leaf.family; },
                               {"gielis", "strap"}, {OutlineFamily::Gielis, OutlineFamily::Strap},
                               "the outline family (synthetic/leaf_outline.hpp): Gielis superformula or maize strap",
                               per_crop_leaf)
        .leaf_range("length_m", &LeafRanges::length, open_closed(0, 2), "m",
                    "flattened blade length L (base junction to tip), drawn uniformly", per_crop_leaf, not_lettuce,
                    "level leaf or a plant.architecture other than lettuce (lettuce: plant.outer_leaf_length_m)")
        .leaf_range("aspect", &LeafRanges::aspect, closed(0.1, 100), "", "L / W, the blade's length over its width",
                    per_crop_leaf)
        .leaf_range("exponent", &LeafRanges::exponent, closed(1, 100), "", "Gielis exponents n1 = n2 = n3",
                    per_crop_leaf, gielis, "leaf.outline gielis")
        .leaf_range("ovate", &LeafRanges::ovate, closed(-1.5, 1.5), "",
                    "egg warp: < 0 widest toward the base, > 0 toward the tip", per_crop_leaf, gielis,
                    "leaf.outline gielis")
        .leaf_range("notch_depth", &LeafRanges::notch_depth, closed_open(0, 0.8), "",
                    "cordate notch at the base, fraction of the radius", per_crop_leaf, gielis, "leaf.outline gielis")
        .leaf_range("notch_halfwidth_rad", &LeafRanges::notch_halfwidth, open_closed(0.05, 1.5), "rad",
                    "angular half-width of the notch", per_crop_leaf, gielis, "leaf.outline gielis")
        .leaf_range("tip_extension", &LeafRanges::tip_extension, closed(0, 3), "",
                    "acuminate tip, relative lengthening of the radius", per_crop_leaf, gielis, "leaf.outline gielis")
        .leaf_range("tip_halfwidth_rad", &LeafRanges::tip_halfwidth, open_closed(0.05, 1.5), "rad",
                    "angular half-width of the tip", per_crop_leaf, gielis, "leaf.outline gielis")
        .leaf_range("margin_wave", &LeafRanges::margin_wave, closed_open(0, 0.3), "",
                    "in-plane undulation of the margin, relative radius", per_crop_leaf, gielis, "leaf.outline gielis")
        .interval("leaf.margin_wave_count", [](Preset& p) -> LeafRange& { return p.leaf.margin_wave_count; },
                  closed(0, 64), "count", "undulations around the margin, an integer drawn uniformly", per_crop_leaf,
                  gielis, "leaf.outline gielis", true)
        .leaf_range("base_width", &LeafRanges::base_width, open_closed(0, 1), "",
                    "strap width at the base as a fraction of W", per_crop_leaf, strap, "leaf.outline strap")
        .leaf_range("widest_at", &LeafRanges::widest_at, open(0, 1), "",
                    "position of the widest section as a fraction of L", per_crop_leaf, strap, "leaf.outline strap")
        .leaf_range("bend_turn_rad", &LeafRanges::bend_turn, closed(-4 * kPi, 4 * kPi), "rad",
                    "midrib bending, curvature x L (> 0 toward the upper side)", per_crop_leaf)
        .leaf_range("droop_turn_rad", &LeafRanges::droop_turn, closed(-4 * kPi, 4 * kPi), "rad",
                    "turn the tip droop adds at the tip (< 0 droops)", per_crop_leaf)
        .leaf_range("cup_turn_rad", &LeafRanges::cup_turn, closed(-kPi, kPi), "rad",
                    "the margin's turn at the base from cupping (> 0 margins up)", per_crop_leaf)
        .leaf_range("roll_turn_rad", &LeafRanges::roll_turn, closed(-kPi, kPi), "rad",
                    "cupping added toward the tip (rolled tips)", per_crop_leaf)
        .leaf_range("twist_rad", &LeafRanges::twist, closed(-2 * kPi, 2 * kPi), "rad",
                    "rotation of the cross-section about the midrib at the tip", per_crop_leaf)
        .leaf_range("wave_relative", &LeafRanges::wave_relative, closed(0, 1), "",
                    "out-of-plane margin waves, amplitude / W", per_crop_leaf)
        .leaf_range("wave_count", &LeafRanges::wave_count, closed(0, 100), "count", "waves along L", per_crop_leaf)
        .leaf_range("elevation_deg", &LeafRanges::elevation_deg, closed(-90, 90), "deg",
                    "midrib at the base above horizontal", per_crop_leaf, not_lettuce,
                    "level leaf or a plant.architecture other than lettuce (the rosette sets it by leaf age)")
        .leaf_range("roll_deg", &LeafRanges::roll_deg, closed(-180, 180), "deg",
                    "roll about the midrib at the base (> 0 lifts the left margin)", per_crop_leaf)
        .leaf_range("thickness_m", &LeafRanges::thickness, closed(0, 0.01), "m",
                    "blade thickness, for the volume_tissue truth", per_crop_leaf)
        .real("leaf.petiole_probability", [](Preset& p) -> double& { return p.leaf.petiole_probability; },
              closed(0, 1), "", "chance that a leaf has a petiole", per_crop_leaf)
        .leaf_range("petiole_length_m", &LeafRanges::petiole_length, open_closed(0, 1), "m",
                    "straight distance from the insertion on the stem to the blade base", per_crop_leaf, petioles,
                    "leaf.petiole_probability > 0")
        .leaf_range("petiole_radius_m", &LeafRanges::petiole_radius, open_closed(0, 0.05), "m",
                    "petiole radius at the insertion", per_crop_leaf, petioles, "leaf.petiole_probability > 0")
        .leaf_range("petiole_taper", &LeafRanges::petiole_taper, open_closed(0, 1), "",
                    "radius at the blade / radius at the insertion", per_crop_leaf, petioles,
                    "leaf.petiole_probability > 0")
        .leaf_range("petiole_rise_deg", &LeafRanges::petiole_rise_deg, closed(0, 90), "deg",
                    "petiole elevation above the midrib's at the base", per_crop_leaf, petioles,
                    "leaf.petiole_probability > 0")
        .real("leaf.stem_offset_m", [](Preset& p) -> double& { return p.leaf.stem_offset; }, closed(0, 0.1), "m",
              "a vertical stem axis this far behind the blade base gives single leaves corn-tof's leaf_angle truth; 0 "
              "none",
              "corn-tof Table 1 (a V3 stem's semi-major axis)")
        .text("leaf.source", [](Preset& p) -> std::string& { return p.leaf.source; },
              "where this crop's leaf ranges come from", "ours");

    // The turntable rig of the depth cameras.
    t.choice<std::string>("rig.camera", [](Preset& p) -> std::string& { return p.rig.camera.name; },
                          {"kinect_v2", "sr4000"}, {kinect_v2().name, sr4000().name},
                          "the depth camera the rig's distances were chosen for; another depth sensor stands at least "
                          "0.2 m beyond its minimum range",
                          per_crop_rig)
        .integer("rig.views", [](Preset& p) -> int& { return p.rig.views; }, closed(1, 3600), "views",
                 "views per sample, the table turning between them", per_crop_rig)
        .real("rig.step_deg", [](Preset& p) -> double& { return p.rig.step_deg; }, closed(-360, 360), "deg",
              "table rotation between views", per_crop_rig)
        .real("rig.aim_height_m", [](Preset& p) -> double& { return p.rig.aim_height; }, closed(0, 3), "m",
              "height above the table the optical axis aims at (single leaves: the blade's centre)", per_crop_rig)
        .real("rig.distance_m", [](Preset& p) -> double& { return p.rig.distance; }, open_closed(0, 10), "m",
              "camera centre to the aim point", per_crop_rig)
        .real("rig.tilt_down_deg", [](Preset& p) -> double& { return p.rig.tilt_down_deg; }, closed(-89, 89), "deg",
              "optical axis below horizontal", per_crop_rig)
        .integer("rig.frames_averaged", [](Preset& p) -> int& { return p.rig.capture.frames_averaged; },
                 closed(1, 1000), "frames", "depth frames averaged per view", per_crop_rig)
        .real("rig.noise_scale", [](Preset& p) -> double& { return p.rig.capture.noise_scale; }, closed(0, 100), "",
              "multiplies the camera's axial depth noise (1: its published model, 0: noise-free depths)",
              "ours: 1 keeps the sensor model (synthetic/sensor_noise.hpp); other values for ablations")
        .choice<bool>("rig.flying_pixels", [](Preset& p) -> bool& { return p.rig.capture.flying_pixels; },
                      {"on", "off"}, {true, false},
                      "mixed pixels at depth edges (a point between the surfaces a pixel straddles)",
                      "ours: on keeps the sensor model (synthetic/sensor_depth_camera.hpp); off for ablations")
        .real("rig.scatter_fraction", [](Preset& p) -> double& { return p.rig.capture.scatter_fraction; },
              closed(0, 1), "",
              "fraction of a translucent leaf's returns measured a few mm too deep (light scattered inside it)",
              "ours: 0.3 keeps the sensor model (synthetic/sensor_depth_camera.hpp, lettuce-kinect 2.4.1); 0 for "
              "ablations")
        .real("rig.crop_radius_m", [](Preset& p) -> double& { return p.crop_radius; }, open(0, 1), "m",
              "depth-camera and ideal scans keep the points within this distance of the table's axis (inside the "
              "wall 1 m behind it)",
              "ours: the papers' pass-through filters")
        .text("rig.source", [](Preset& p) -> std::string& { return p.rig_source; },
              "where this crop's rig numbers come from", "ours");

    // Multi-view stereo.
    t.real("mvs.target_height_fraction", [](Preset& p) -> double& { return p.mvs_target_height_fraction; },
           closed(0, 1), "", "cameras aim at this fraction of the plant's top", "ours (framing the plant)")
        .real("mvs.distance_per_height", [](Preset& p) -> double& { return p.mvs_distance_per_height; },
              open_closed(0, 10), "", "camera distance as a multiple of the plant's top", "ours (framing the plant)")
        .real("mvs.min_distance_m", [](Preset& p) -> double& { return p.mvs_min_distance; }, open_closed(0, 10), "m",
              "least camera distance", "ours (framing the plant)")
        .real("mvs.crop_radius_m", [](Preset& p) -> double& { return p.mvs_crop_radius; }, open(0, 1), "m",
              "multi-view stereo scans keep the points within this distance of the axis",
              "ours: mvs-ornamentals II-D's 0.5 m cube")
        .real("mvs.density_per_m2", [](Preset& p) -> double& { return p.mvs_density; }, open_closed(0, 1e8), "1/m2",
              "candidate surface samples per m^2, on each side of a surface, before holes",
              "ours: ~1 mm spacing, within mvs-ornamentals III-B's average point distances of 0.5 and 2 mm")
        .real("mvs.noise_sd_m", [](Preset& p) -> double& { return p.mvs_noise_sd; }, closed(0, 0.05), "m",
              "Gaussian noise of every point, per axis", "ours (\"small noise\")")
        .real("mvs.leaf_thickening_m", [](Preset& p) -> double& { return p.mvs_leaf_thickening; }, closed(0, 0.05), "m",
              "half-width of the uniform offset of leaf points along the normal",
              "ours, after mvs-ornamentals III-A: \"CMVS may produce redundant points, causing leaves to be thicker "
              "than real\"")
        .real("mvs.contrast_reference", [](Preset& p) -> double& { return p.mvs_contrast_reference; },
              open_closed(0, 10), "",
              "texture contrast at which 63 % of samples survive matching; higher: more holes in weakly textured "
              "surfaces",
              "ours")
        .integer("mvs.cameras_per_ring", [](Preset& p) -> int& { return p.mvs_cameras_per_ring; }, closed(1, 1000),
                 "cameras", "cameras on each of the two rings (20 and 50 deg elevation), evenly spaced in azimuth",
                 "ours: 2 x 24 = 48 views, within mvs-ornamentals III-A's 47-102 images");
    return t;
  }();
  return t.keys();
}

std::string type_text(const Key& k) {
  switch (k.type) {
    case Type::Real: return "number";
    case Type::Integer: return "integer";
    case Type::Interval: return "[min, max]";
    case Type::IntegerInterval: return "[min, max] of integers";
    case Type::IntegerList: return k.list_may_be_empty ? "list of integers" : "non-empty list of integers";
    case Type::Text: return "text";
    case Type::Name: return "name";
    case Type::Choice: {
      std::string s = "one of ";
      for (std::size_t i = 0; i < k.choices.size(); ++i) s += (i ? " | " : "") + k.choices[i];
      return s;
    }
  }
  return "";
}

// What a valid value looks like, for messages and comments.
std::string valid_text(const Key& k) {
  const std::string unit = k.unit.empty() ? "" : " " + k.unit;
  switch (k.type) {
    case Type::Real:
    case Type::Integer: return fmt::format("{} in {}{}", type_text(k), k.bounds.text(), unit);
    case Type::Interval:
    case Type::IntegerInterval:
      return fmt::format("{} with min <= max, both in {}{}", type_text(k), k.bounds.text(), unit);
    case Type::IntegerList: return fmt::format("{} in {}{}", type_text(k), k.bounds.text(), unit);
    case Type::Text: return "text";
    case Type::Name: return "a name of letters, digits, '-' and '_'";
    case Type::Choice: return type_text(k);
  }
  return "";
}

std::string number_text(double x) { return fmt::format("{}", x); }

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\n') {
      out += "\\n";  // YAML's escape: the value stays on its one commented line
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string value_text(const Key& k, const Value& v) {
  switch (k.type) {
    case Type::Real: return number_text(v.number);
    case Type::Integer: return fmt::format("{}", static_cast<long long>(v.number));
    case Type::Interval:
    case Type::IntegerInterval: return fmt::format("[{}, {}]", number_text(v.interval.lo), number_text(v.interval.hi));
    case Type::IntegerList: return fmt::format("[{}]", fmt::join(v.list, ", "));
    case Type::Text:
    case Type::Name: return quoted(v.text);
    case Type::Choice: return v.text;
  }
  return "";
}

std::string node_text(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return fmt::format("a list of {}", n.size());
  if (n.IsMap()) return "a section";
  return "nothing";
}

struct Parser {
  const std::string& file;

  [[noreturn]] void fail_at(int line, const Key& k, const std::string& problem) const {
    fail_usage(fmt::format("{}:{}: {}: {}; valid: {}", file, line, k.path, problem, valid_text(k)));
  }

  double number(const YAML::Node& n, const Key& k, int line, bool integer, const std::string& what) const {
    double x = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, x))
      fail_at(line, k, fmt::format("{} is not a number: {}", what, node_text(n)));
    if (integer && (x != std::floor(x) || !std::isfinite(x)))
      fail_at(line, k, fmt::format("{} is not an integer: {}", what, node_text(n)));
    if (!k.bounds.contains(x)) fail_at(line, k, fmt::format("{} {} is outside {}", what, n.Scalar(), k.bounds.text()));
    return x;
  }

  Value parse(const YAML::Node& n, const Key& k, int line) const {
    Value v;
    switch (k.type) {
      case Type::Real:
      case Type::Integer: v.number = number(n, k, line, k.type == Type::Integer, "value"); break;
      case Type::Interval:
      case Type::IntegerInterval: {
        if (!n.IsSequence() || n.size() != 2) fail_at(line, k, fmt::format("expected [min, max], got {}", node_text(n)));
        const bool integer = k.type == Type::IntegerInterval;
        v.interval.lo = number(n[0], k, line, integer, "min");
        v.interval.hi = number(n[1], k, line, integer, "max");
        if (v.interval.lo > v.interval.hi)
          fail_at(line, k, fmt::format("min {} is above max {}", n[0].Scalar(), n[1].Scalar()));
        break;
      }
      case Type::IntegerList: {
        if (!n.IsSequence()) fail_at(line, k, fmt::format("expected a list [a, b, ...], got {}", node_text(n)));
        if (n.size() == 0 && !k.list_may_be_empty) fail_at(line, k, "the list is empty");
        for (std::size_t i = 0; i < n.size(); ++i)
          v.list.push_back(static_cast<int>(number(n[i], k, line, true, fmt::format("entry {}", i + 1))));
        break;
      }
      case Type::Text:
      case Type::Name: {
        if (!n.IsScalar()) fail_at(line, k, fmt::format("expected text, got {}", node_text(n)));
        v.text = n.Scalar();
        if (k.type == Type::Name) {
          const bool ok = !v.text.empty() && std::all_of(v.text.begin(), v.text.end(), [](char c) {
            return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
          });
          if (!ok) fail_at(line, k, fmt::format("'{}' is not a name", v.text));
        }
        break;
      }
      case Type::Choice: {
        if (!n.IsScalar() || std::find(k.choices.begin(), k.choices.end(), n.Scalar()) == k.choices.end())
          fail_at(line, k, fmt::format("{} is not a known value", node_text(n)));
        v.text = n.Scalar();
        break;
      }
    }
    return v;
  }
};

const Key* find_key(const std::string& path) {
  for (const auto& k : table())
    if (k.path == path) return &k;
  return nullptr;
}

std::string known_keys_of(const std::string& section) {
  std::string out;
  for (const auto& k : table())
    if (section_of(k.path) == section)
      out += (out.empty() ? "" : ", ") + (section.empty() ? k.path : k.path.substr(section.size() + 1));
  if (section.empty())
    for (const auto& s : kSections) out += ", " + s;
  return out;
}

std::string comment_of(const Key& k) {
  std::string c = k.meaning;
  c += "; " + valid_text(k);
  if (!k.when.empty()) c += "; only for " + k.when;
  c += "; source: " + k.source;
  return c;
}

std::string read_text(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail_usage(fmt::format("crop file {}: is a folder", path.string()));
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_usage(fmt::format("crop file {}: cannot be read (no such file?)", path.string()));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

Preset parse_crop_text(std::string_view text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    fail_usage(fmt::format("{}:{}: not valid YAML: {}", file, e.mark.line + 1, e.msg));
  }
  if (!root.IsMap())
    fail_usage(fmt::format("{}:1: a crop file is a map of keys (traitbench crop show eggplant-kinect prints one)", file));

  // Every value by its dotted path, with its line; unknown keys refused first.
  struct Found {
    YAML::Node node;
    int line = 1;
  };
  std::map<std::string, Found> found;
  std::map<std::string, int> section_line;
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    const int line = kv.first.Mark().line + 1;
    const bool section = std::find(kSections.begin(), kSections.end(), key) != kSections.end();
    if (section) {
      if (!kv.second.IsMap())
        fail_usage(fmt::format("{}:{}: {}: expected a section of keys ({}), got {}", file, line, key,
                               known_keys_of(key), node_text(kv.second)));
      section_line[key] = line;
      for (const auto& inner : kv.second) {
        const std::string path = key + "." + inner.first.Scalar();
        const int inner_line = inner.first.Mark().line + 1;
        if (!find_key(path))
          fail_usage(fmt::format("{}:{}: {}: unknown key (known in {}: {})", file, inner_line, path, key,
                                 known_keys_of(key)));
        found[path] = {inner.second, inner_line};
      }
    } else {
      if (!find_key(key) || !section_of(key).empty())
        fail_usage(fmt::format("{}:{}: {}: unknown key (known: {})", file, line, key, known_keys_of("")));
      found[key] = {kv.second, line};
    }
  }

  Preset p;
  const Parser parser{file};
  for (const auto& k : table()) {
    const auto it = found.find(k.path);
    if (!k.applies(p)) {
      if (it != found.end())
        fail_usage(fmt::format("{}:{}: {}: not used here: only for {} (remove it)", file, it->second.line, k.path,
                               k.when));
      continue;
    }
    if (it == found.end()) {
      const std::string section = section_of(k.path);
      const auto s = section_line.find(section);
      const int line = s == section_line.end() ? 1 : s->second;
      fail_usage(fmt::format("{}:{}: {}: missing key{}; valid: {}", file, line, k.path,
                             s == section_line.end() && !section.empty() ? fmt::format(" (no section {})", section) : "",
                             valid_text(k)));
    }
    k.set(p, parser.parse(it->second.node, k, it->second.line));
  }
  // The rig's sensor optics follow its camera's name.
  const std::string camera = p.rig.camera.name;
  p.rig.camera = camera == sr4000().name ? sr4000() : kinect_v2();
  p.rig.name = p.name;
  try {
    check_rig(p.rig);
  } catch (const Error& e) {
    fail_usage(fmt::format("{}: {}", file, e.what()));
  }
  return p;
}

Preset load_crop_file(const std::filesystem::path& path) { return parse_crop_text(read_text(path), path.string()); }

Preset resolve_crop(const std::string& name_or_path) {
  for (const auto& p : all_presets())
    if (p.name == name_or_path) return p;
  std::error_code ec;
  if (std::filesystem::exists(name_or_path, ec)) return load_crop_file(name_or_path);
  std::string known;
  for (const auto& p : all_presets()) known += (known.empty() ? "" : ", ") + p.name;
  fail_usage(fmt::format("crop '{}': neither a preset ({}) nor a crop file", name_or_path, known));
}

std::string crop_file_text(const Preset& preset) {
  std::string out = fmt::format(
      "# Crop file {}: a crop, its plant architecture, its leaves, its sensor and its rig (traitbench crop show {}).\n"
      "# Ranges [min, max] are drawn uniformly per leaf or plant; SI units. Each comment: meaning; valid values;\n"
      "# source. Edit a copy and run `traitbench synth --crop FILE --out DIR`; the same seed gives the same files.\n",
      preset.name, preset.name);
  std::string section;
  for (const auto& k : table()) {
    if (!k.applies(preset)) continue;
    const std::string s = section_of(k.path);
    if (s != section) {
      section = s;
      static const std::map<std::string, std::string> what = {
          {"plant", "the plant's architecture (level plant)"},
          {"leaf", "every leaf's shape, deformation and pose"},
          {"rig", "the turntable set-up of the depth cameras (kinect_v2, sr4000)"},
          {"mvs", "the multi-view stereo camera rings (sensor mvs)"}};
      out += fmt::format("{}:  # {}\n", s, what.at(s));
    }
    const std::string name = s.empty() ? k.path : "  " + k.path.substr(s.size() + 1);
    const std::string line = fmt::format("{}: {}", name, value_text(k, k.get(preset)));
    out += fmt::format("{:<36}  # {}\n", line, comment_of(k));
  }
  return out;
}

std::vector<Preset> load_builtin_crops() {
  std::vector<Preset> out;
  for (const auto& f : embedded_crop_files()) {
    Preset p = parse_crop_text(f.text, std::string(f.path));
    const std::string stem = std::filesystem::path(f.path).stem().string();
    if (p.name != stem) fail_usage(fmt::format("{}: name '{}' must be the file's name '{}'", f.path, p.name, stem));
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<CropKeyInfo> crop_keys() {
  std::vector<CropKeyInfo> out;
  for (const auto& k : table()) {
    const bool numeric = k.type == Type::Real || k.type == Type::Integer || k.type == Type::Interval ||
                         k.type == Type::IntegerInterval || k.type == Type::IntegerList;
    out.push_back({k.path, type_text(k), k.unit, numeric ? k.bounds.text() : "", k.meaning, k.source, k.when});
  }
  return out;
}

}  // namespace tb
