#include "synthetic/plant.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "synthetic/leaf_contact.hpp"
#include "synthetic/plant_truth.hpp"
#include "synthetic/sensor_targets.hpp"

namespace tb {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kGoldenAngleDeg = 137.50776405003785;  // 360 (1 - 1/phi): spiral phyllotaxis

// Unit vectors across the stem: e1 along the major axis, e2 = axis x e1.
std::pair<Vec3, Vec3> stem_frame(const StemSpec& s) {
  const Vec3 axis = s.axis.normalized();
  const Vec3 e1 = (s.major_direction - s.major_direction.dot(axis) * axis).normalized();
  return {e1, axis.cross(e1)};
}

// The point of the stem's surface at height h in horizontal direction
// azimuth: on the elliptic cross-section, along the ray from its centre.
Vec3 stem_surface_point(const StemSpec& s, double h, double azimuth_deg) {
  const Vec3 axis = s.axis.normalized();
  const auto [e1, e2] = stem_frame(s);
  const Vec3 dir(std::cos(azimuth_deg * kDeg), std::sin(azimuth_deg * kDeg), 0.0);
  // Direction within the cross-section plane, then the ellipse's radius along it.
  const Vec3 in_plane = (dir - dir.dot(axis) * axis).normalized();
  const double c = in_plane.dot(e1), sn = in_plane.dot(e2);
  const auto ab = stem_semi_axes(s, h);
  const double r = ab.x() * ab.y() / std::sqrt(std::pow(ab.y() * c, 2) + std::pow(ab.x() * sn, 2));
  return s.base + h * axis + r * in_plane;
}

void check_spec(const PlantSpec& p) {
  check_stem(p.stem);
  if (p.leaves.size() != p.placements.size())
    fail_usage(fmt::format("plant: {} leaves but {} placements", p.leaves.size(), p.placements.size()));
  for (std::size_t i = 0; i < p.placements.size(); ++i)
    if (!(p.placements[i].height >= 0 && p.placements[i].height <= p.stem.length))
      fail_usage(fmt::format("plant: leaf {} inserts at {} m, outside the stem's 0-{} m", i + 1,
                             p.placements[i].height, p.stem.length));
  if (p.pot) {
    check_pot(*p.pot);
    const double soil = p.pot->centre.z() + p.pot->soil_height;
    if (std::abs(p.stem.base.z() - soil) > 1e-9)
      fail_usage(fmt::format("plant: the stem base (z = {}) must stand on the soil (z = {})", p.stem.base.z(), soil));
  }
  if (!(p.turntable_radius >= 0)) fail_usage("plant: turntable_radius must be >= 0");
  if (!(p.stem_axes_height >= 0 && p.stem_axes_height <= p.stem.length))
    fail_usage(fmt::format("plant: stem_axes_height {} is outside the stem", p.stem_axes_height));
}

}  // namespace

void append_backdrop(Scene& scene, bool floor) {
  // Camera view 0 looks along +y (sensor_turntable.hpp): the wall stands
  // behind the plant at y = 1 m, the floor 3 cm below the table's top.
  const auto bg = scene.material(background_material());
  scene.append(quad_mesh(Vec3(1.5, 1.0, -0.5), Vec3(-3.0, 0, 0), Vec3(0, 0, 2.5)), organ::background, bg);
  if (floor) scene.append(quad_mesh(Vec3(-1.5, -1.5, -0.03), Vec3(3.0, 0, 0), Vec3(0, 2.5, 0)), organ::background, bg);
}

void place_leaf(LeafSpec& leaf, const Vec3& insertion, double azimuth_deg, const Vec3& stem_point,
                const Vec3& stem_direction) {
  // Turn the drawn leaf about the vertical through its base to the new
  // azimuth, then move it so that its insertion lands on the stem.
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd((azimuth_deg - leaf.pose.azimuth_deg) * kDeg, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 base_from_insertion = leaf.petiole ? Vec3(turn * (leaf.pose.base - leaf.petiole->insertion)) : Vec3::Zero();
  leaf.pose.azimuth_deg = azimuth_deg;
  leaf.pose.base = insertion + base_from_insertion;
  if (leaf.petiole) leaf.petiole->insertion = insertion;
  const double radius = leaf.stem_axis ? leaf.stem_axis->radius : 0.05;  // corn-tof 2.4.3
  leaf.stem_axis = LeafStemAxis{stem_point, stem_direction, radius};
}

PlantModel build_plant(const PlantSpec& spec) {
  check_spec(spec);
  PlantModel plant;
  plant.stem = spec.stem;
  plant.pot = spec.pot;
  Scene& scene = plant.scene;
  const auto leaf_mat = scene.material(leaf_material());
  const auto stem_mat = scene.material(stem_material());

  const TriangleMesh stem = stem_mesh(spec.stem);
  scene.append(stem, organ::stem, stem_mat);
  std::vector<const TriangleMesh*> blades, organs{&stem};
  double tissue = 0.0;
  OrganObstacles placed_blades, placed_petioles;
  for (std::size_t i = 0; i < spec.leaves.size(); ++i) {
    const auto& at = spec.placements[i];
    const auto leaf_at = [&](double azimuth_deg) {
      LeafSpec leaf = spec.leaves[i];
      place_leaf(leaf, stem_surface_point(spec.stem, at.height, azimuth_deg), azimuth_deg, spec.stem.base,
                 spec.stem.axis);
      try {
        return build_leaf(leaf);
      } catch (const Error& e) {
        fail_usage(fmt::format("plant: leaf {}: {}", i + 1, e.what()));
      }
    };
    LeafModel leaf = leaf_at(at.azimuth_deg);
    if (!placed_blades.empty()) {
      // Its blade against earlier blades (closer than its thickness is inside
      // one) and petioles (half of it); its petiole against earlier blades.
      const double t = spec.leaves[i].thickness;
      const auto contact = [&](const LeafModel& m) {
        MeshContact c = placed_blades.contact(m.blade, t);
        const MeshContact p = placed_petioles.contact(m.blade, 0.5 * t);
        c.crossing_faces += p.crossing_faces;
        c.interpenetrates = c.interpenetrates || p.interpenetrates;
        if (m.petiole) {
          const MeshContact q = placed_blades.contact(*m.petiole, 0.5 * t);
          c.crossing_faces += q.crossing_faces;
          c.interpenetrates = c.interpenetrates || q.interpenetrates;
        }
        return c;
      };
      MeshContact c = contact(leaf);
      if (c.interpenetrates && !spec.separate_leaves) {
        ++plant.leaves_crossing;
      } else if (c.interpenetrates) {
        constexpr double kStepDeg = 5.0, kMaxTurnDeg = 90.0;  // ours
        std::optional<std::pair<LeafModel, std::size_t>> fewest;
        bool cleared = false;
        for (double turn = kStepDeg; turn <= kMaxTurnDeg + 1e-9 && !cleared; turn += kStepDeg)
          for (double sign : {1.0, -1.0}) {
            LeafModel tried = leaf_at(at.azimuth_deg + sign * turn);
            const MeshContact ct = contact(tried);
            if (!ct.interpenetrates) {
              leaf = std::move(tried);
              cleared = true;
              break;
            }
            if (!fewest || ct.crossing_faces < fewest->second) fewest.emplace(std::move(tried), ct.crossing_faces);
          }
        if (!cleared) {
          ++plant.leaves_crossing;
          if (fewest && fewest->second < c.crossing_faces) leaf = std::move(fewest->first);
        }
        if (cleared || (fewest && fewest->second < c.crossing_faces)) ++plant.leaves_turned;
      }
    }
    placed_blades.add(leaf.blade);
    if (leaf.petiole) placed_petioles.add(*leaf.petiole);
    plant.leaves.push_back(std::move(leaf));
  }
  for (std::size_t i = 0; i < plant.leaves.size(); ++i) {
    const auto& m = plant.leaves[i];
    scene.append(m.blade, organ::leaf(static_cast<int>(i) + 1), leaf_mat);
    blades.push_back(&m.blade);
    organs.push_back(&m.blade);
    if (m.petiole) {
      scene.append(*m.petiole, organ::petiole, stem_mat);
      organs.push_back(&*m.petiole);
      tissue += enclosed_volume(*m.petiole);
    }
    if (auto v = m.truth.find(Trait::VolumeTissue); v != m.truth.end()) tissue += v->second;
  }

  // The set-up: pot and soil, the turntable, a black wall and floor.
  if (spec.pot) {
    scene.append(pot_mesh(*spec.pot), organ::pot, scene.material(pot_material()));
    scene.append(soil_mesh(*spec.pot, spec.soil_roughness, spec.seed), organ::soil, scene.material(soil_material()));
  }
  if (spec.turntable_radius > 0)
    scene.append(disk_mesh(Vec3::Zero(), spec.turntable_radius), organ::turntable, scene.material(turntable_material()));
  if (spec.backdrop) append_backdrop(scene, true);
  scene.validate();

  // Truth.
  double top = -std::numeric_limits<double>::infinity(), bottom = -top;
  for (const auto* m : organs)
    for (const auto& v : m->vertices) top = std::max(top, v.z()), bottom = std::min(bottom, v.z());
  const Vec3 stem_top = spec.stem.base + spec.stem.length * spec.stem.axis.normalized();
  auto& t = plant.truth;
  t[Trait::HeightRelative] = top;  // the pot bottom is the turntable surface, z = 0
  t[Trait::HeightAbsolute] = top - spec.stem.base.z();
  t[Trait::HeightExtent] = top - bottom;
  t[Trait::StemHeight] = stem_top.z() - spec.stem.base.z();
  const auto ab = stem_semi_axes(spec.stem, spec.stem_axes_height);
  t[Trait::StemMajorAxis] = 2.0 * ab.x();
  t[Trait::StemMinorAxis] = 2.0 * ab.y();
  double area = 0.0;
  for (const auto& m : plant.leaves) area += m.truth.at(Trait::LeafArea);
  t[Trait::TotalLeafArea] = area;
  t[Trait::ProjectedLeafArea] = projected_union_area(blades);
  if (tissue > 0.0) t[Trait::VolumeTissue] = tissue;
  t[Trait::VolumeEnvelope] = convex_hull_volume(organs);
  return plant;
}

std::string_view plant_kind_name(PlantKind kind) noexcept {
  switch (kind) {
    case PlantKind::Maize: return "maize";
    case PlantKind::MaizeTall: return "maize_tall";
    case PlantKind::Lettuce: return "lettuce";
    case PlantKind::Maranta: return "maranta";
    case PlantKind::Dieffenbachia: return "dieffenbachia";
  }
  return "?";
}

std::optional<PlantKind> find_plant_kind(std::string_view name) noexcept {
  for (auto k : {PlantKind::Maize, PlantKind::MaizeTall, PlantKind::Lettuce, PlantKind::Maranta, PlantKind::Dieffenbachia})
    if (plant_kind_name(k) == name) return k;
  return std::nullopt;
}

PlantSpec random_plant_spec(const PlantDraw& draw, Rng& rng) {
  PlantSpec p;
  p.seed = rng.below(std::numeric_limits<std::uint64_t>::max());
  p.separate_leaves = draw.separate_leaves;
  LeafRanges ranges;
  int leaves = 0;
  std::vector<double> heights_fraction;  // insertion heights as a fraction of the stem
  double azimuth0 = rng.uniform(0.0, 360.0);
  bool distichous = false;
  const auto count = [&](int lo, int hi) {
    return draw.leaf_count > 0 ? draw.leaf_count : lo + static_cast<int>(rng.below(static_cast<std::uint64_t>(hi - lo + 1)));
  };
  PotSpec pot;
  StemSpec& s = p.stem;
  switch (draw.kind) {
    case PlantKind::Maize: {
      // corn-tof Table 1: stem heights 9.4-13.8 cm, major axes 0.79-1.49 cm,
      // minor 0.42-0.79 cm; Table 2: 4-6 leaves per plant.
      p.crop = Crop::Maize;
      ranges = crop_leaf_ranges(Crop::Maize);
      leaves = count(4, 6);
      s.length = rng.uniform(0.09, 0.14);
      s.semi_major_base = rng.uniform(0.004, 0.0075);
      s.semi_minor_base = s.semi_major_base * rng.uniform(0.45, 0.65);
      distichous = true;
      break;
    }
    case PlantKind::MaizeTall: {
      // corn-kinect Table 1: stalk long axes 25-41 mm, short 21-31 mm.
      p.crop = Crop::Maize;
      ranges = crop_leaf_ranges(Crop::Maize);
      if (!draw.leaf_ranges) {
        ranges.length = {0.40, 0.85};   // ours: mature maize leaves
        ranges.aspect = {8.0, 12.0};
        ranges.elevation_deg = {20, 60};
      }
      leaves = count(8, 12);
      s.length = rng.uniform(0.55, 0.95);
      s.semi_major_base = rng.uniform(0.0125, 0.0205);
      s.semi_minor_base = s.semi_major_base * rng.uniform(0.7, 0.9);
      pot = PotSpec{Vec3::Zero(), 0.10, 0.13, 0.25, 0.005, 0.21, 96};
      distichous = true;
      break;
    }
    case PlantKind::Lettuce: {
      // lettuce-kinect 2.7: butter lettuce, weekly from day 28 to day 71.
      // Sizes grow linearly with age (ours): 8-20 leaves, the outer leaves
      // 6-16 cm; pot and soil as its eq. 6-7 thresholds imply.
      if (draw.day < 28 || draw.day > 71) fail_usage(fmt::format("lettuce: day must be in [28, 71], got {}", draw.day));
      p.crop = Crop::Lettuce;
      ranges = crop_leaf_ranges(Crop::Lettuce);
      const double age = (draw.day - 28) / 43.0;
      leaves = count(7 + static_cast<int>(std::lround(10 * age)), 9 + static_cast<int>(std::lround(11 * age)));
      s.length = 0.005 + 0.02 * age;
      s.semi_major_base = rng.uniform(0.004, 0.006) * (1 + age);
      s.semi_minor_base = s.semi_major_base * rng.uniform(0.8, 0.95);
      if (draw.leaf_ranges) ranges = *draw.leaf_ranges;
      const LeafRange& o = draw.outer_leaf_length;
      if (!(o.lo > 0.0 && o.lo <= o.hi))
        fail_usage(fmt::format("lettuce: outer leaf length must satisfy 0 < day-28 length <= day-71 length, got [{}, {}]",
                               o.lo, o.hi));
      const double outer = o.lo + (o.hi - o.lo) * age;
      ranges.length = {outer, outer};  // scaled per leaf below
      break;
    }
    case PlantKind::Maranta: {
      p.crop = Crop::Maranta;
      ranges = crop_leaf_ranges(Crop::Maranta);
      leaves = count(21, 23);  // mvs-ornamentals III-C: 23 and 21 leaves
      s.length = rng.uniform(0.08, 0.15);
      s.semi_major_base = rng.uniform(0.002, 0.003);
      s.semi_minor_base = s.semi_major_base * rng.uniform(0.85, 1.0);
      break;
    }
    case PlantKind::Dieffenbachia: {
      p.crop = Crop::Dieffenbachia;
      ranges = crop_leaf_ranges(Crop::Dieffenbachia);
      leaves = count(8, 10);  // mvs-ornamentals III-C: 10 and 8 leaves
      s.length = rng.uniform(0.10, 0.25);
      s.semi_major_base = rng.uniform(0.008, 0.012);
      s.semi_minor_base = s.semi_major_base * rng.uniform(0.85, 1.0);
      break;
    }
  }
  if (draw.leaf_ranges && draw.kind != PlantKind::Lettuce) ranges = *draw.leaf_ranges;
  s.semi_major_top = s.semi_major_base * rng.uniform(0.6, 0.8);
  s.semi_minor_top = std::min(s.semi_major_top, s.semi_minor_base * rng.uniform(0.6, 0.8));
  s.major_direction = Vec3(std::cos(azimuth0 * kDeg), std::sin(azimuth0 * kDeg), 0.0);
  s.axis = Vec3::UnitZ();
  p.pot = pot;
  s.base = Vec3(0.0, 0.0, pot.soil_height);
  p.stem_axes_height = std::min(p.stem_axes_height, 0.5 * s.length);  // lettuce stems are shorter than 2 cm

  for (int k = 0; k < leaves; ++k) {
    const double f = leaves > 1 ? static_cast<double>(k) / (leaves - 1) : 0.0;  // 0 = lowest
    LeafRanges r = ranges;
    double height;
    if (draw.kind == PlantKind::Lettuce) {
      // Outer (older, lower) leaves larger and flatter, inner ones smaller
      // and upright (ours).
      const double L = ranges.length.lo * (1.0 - 0.55 * f) * rng.uniform(0.9, 1.1);
      r.length = {std::clamp(L, 0.03, 0.20), std::clamp(L, 0.03, 0.20)};
      r.elevation_deg = {10 + 45 * f, 25 + 45 * f};
      height = s.length * f;
    } else if (distichous) {
      // The top two leaves leave the whorl at the stem top (corn-tof 2.4.1
      // measures the stem to the second leaf from the top).
      height = k >= leaves - 2 ? s.length : s.length * (0.1 + 0.85 * k / std::max(1, leaves - 2));
    } else {
      height = s.length * (0.2 + 0.8 * f);
    }
    LeafSpec leaf = random_leaf_spec(r, rng);
    const double azimuth = distichous ? azimuth0 + 180.0 * (k % 2) + rng.uniform(-15.0, 15.0)
                                      : azimuth0 + kGoldenAngleDeg * k;
    p.leaves.push_back(std::move(leaf));
    p.placements.push_back({height, std::fmod(azimuth, 360.0)});
  }
  return p;
}

}  // namespace tb
