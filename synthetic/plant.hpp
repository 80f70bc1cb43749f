// Synthetic plants: a stem (an elliptic, tapering cylinder), leaves placed on
// it by phyllotaxis (leaf_blade.hpp), an optional pot with soil on a
// turntable, and a backdrop, assembled into one labelled Scene, with every
// plant trait computed from the model:
//   height_relative     top of the plant (highest point of stem, petioles,
//                       blades) above the pot bottom = the turntable surface,
//                       z = 0 (lettuce-kinect 2.6.1)
//   height_absolute     top of the plant above the stem base on the soil
//   height_extent       z range of the plant's organs (no pot), stalk along z
//                       (corn-kinect)
//   stem_height         stem base to stem top, vertically (the stem ends at
//                       the insertion of the second leaf from the top, as
//                       corn-tof 2.4.1 defines it)
//   stem_major_axis,    full axes of the stem's cross-section at
//   stem_minor_axis     PlantSpec::stem_axes_height above its base (ours:
//                       where a caliper is put, just above the soil)
//   total_leaf_area     sum of the blades' one-sided areas
//   projected_leaf_area exact area of the union of the blades' vertical
//                       projections (plant_truth.hpp; petioles and stem
//                       excluded)
//   volume_tissue       blades (area x thickness) plus petioles (closed
//                       tubes): lettuce-kinect's reference is the water
//                       displaced by the cut leaves
//   volume_envelope     convex hull of blades, petioles and stem above the
//                       soil (our definition of the canopy's envelope)
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/random.hpp"
#include "synthetic/leaf_blade.hpp"
#include "synthetic/leaf_crops.hpp"
#include "synthetic/plant_parts.hpp"
#include "synthetic/scene.hpp"

namespace tb {

// Where a leaf sits on the stem: its insertion height along the stem axis
// and the azimuth its midrib (and petiole) leaves in.
struct LeafPlacement {
  double height = 0.0;       // m above the stem base, along the axis
  double azimuth_deg = 0.0;  // about +z from +x
};

struct PlantSpec {
  Crop crop = Crop::Maize;
  StemSpec stem;
  // Each leaf spec as random_leaf_spec draws it (base at the origin); the
  // plant moves it to its placement, the petiole's (or, sessile, the
  // blade's) base on the stem surface.
  std::vector<LeafSpec> leaves;
  std::vector<LeafPlacement> placements;  // one per leaf, bottom to top
  std::optional<PotSpec> pot;             // none: the stem stands on the turntable
  double soil_roughness = 0.003;          // m (ours)
  double turntable_radius = 0.2;          // m; 0 = no turntable
  bool backdrop = true;                   // a black wall and floor fixed in the lab (lettuce-kinect 2.1)
  double stem_axes_height = 0.02;         // m above the stem base, for the stem axes truth
  std::uint64_t seed = 1;                 // soil unevenness
  // Real leaves touch but never pass through one another (leaf_contact.hpp).
  // On: build_plant turns a leaf about the stem when its blade crosses an
  // earlier leaf's blade or petiole (or lies closer to a blade than its
  // thickness, to a petiole than half of it) or its petiole crosses (or lies
  // within half a thickness of) an earlier blade; petioles are not tested
  // against petioles, which all leave the stem; 5 degrees at a time alternately either way up to 90 degrees (ours),
  // and keeps the first azimuth that clears; a leaf that clears nowhere keeps
  // the azimuth with the fewest crossing faces. Off: leaves stand where
  // they were drawn, crossing or not.
  bool separate_leaves = false;
};

struct PlantModel {
  Scene scene;                    // every organ labelled (scene.hpp), world = turntable frame, z up
  std::vector<LeafModel> leaves;  // bottom to top; leaf i has label organ::leaf(i + 1)
  StemSpec stem;
  std::optional<PotSpec> pot;
  std::map<Trait, double> truth;  // the plant traits above
  // Leaves turned from their drawn azimuth (PlantSpec::separate_leaves on),
  // and leaves whose blade or petiole crosses (or lies inside) an earlier
  // leaf's: with separate_leaves off every such leaf, on those no turn
  // cleared.
  int leaves_turned = 0;
  int leaves_crossing = 0;
};

// Throws tb::Error (Usage) naming the field on an inconsistent spec.
[[nodiscard]] PlantModel build_plant(const PlantSpec& spec);

// A plant of a crop as one of the papers grew it, drawn from `rng`:
//   Maize      V3 seedlings (corn-tof 3.1, Tables 1-2): stem 9-14 cm, axes
//              0.8-1.5 and 0.4-0.8 cm, 4-6 distichous leaves, in a pot
//   MaizeTall  corn-kinect's plants: stalk axes 25-41 and 21-31 mm (its
//              Table 1), 0.8-1.4 m tall (ours, from its 2.8 cm height RMSE
//              at 2.4 % MAPE), 8-12 leaves
//   Lettuce    butter lettuce `day` days after sowing, 28-71 (lettuce-
//              kinect 2.7): a rosette on a short stem, golden-angle
//              phyllotaxis, in the cone-frustum pot
//   Maranta, Dieffenbachia  potted ornamentals with petioles (mvs-
//              ornamentals III-A), `leaf_count` leaves (its 23 / 21 and 10 / 8)
// `leaf_count` 0 draws the crop's own range.
enum class PlantKind { Maize, MaizeTall, Lettuce, Maranta, Dieffenbachia };
// "maize", "maize_tall", "lettuce", "maranta", "dieffenbachia".
[[nodiscard]] std::string_view plant_kind_name(PlantKind kind) noexcept;
[[nodiscard]] std::optional<PlantKind> find_plant_kind(std::string_view name) noexcept;
struct PlantDraw {
  PlantKind kind = PlantKind::Maize;
  int day = 50;        // Lettuce only
  int leaf_count = 0;  // 0: the kind's own range
  // The leaves' ranges (a crop file's `leaf` section); null: the crop's own
  // (crop_leaf_ranges), with MaizeTall's longer, narrower, lower leaves.
  const LeafRanges* leaf_ranges = nullptr;
  // Lettuce only: the outer leaf's length at day 28 and at day 71, m,
  // linear in between (ours); inner leaves are shorter (plant.cpp).
  LeafRange outer_leaf_length{0.06, 0.16};
  bool separate_leaves = false;  // PlantSpec::separate_leaves
};
[[nodiscard]] PlantSpec random_plant_spec(const PlantDraw& draw, Rng& rng);

// The lab behind the set-up: a black wall 1 m behind the turntable's axis,
// facing view 0's camera (lettuce-kinect 2.1: "The background was built with
// black materials"), and, with `floor`, the floor 3 cm below the table top.
// Labelled organ::background, so it stays fixed in the lab in turntable scans.
void append_backdrop(Scene& scene, bool floor);

// Moves a drawn leaf spec so that it leaves the stem at `insertion` in the
// direction `azimuth_deg`: the petiole (or the sessile blade) starts at
// `insertion`, and the stem axis for leaf_angle is the plant's.
void place_leaf(LeafSpec& leaf, const Vec3& insertion, double azimuth_deg, const Vec3& stem_point,
                const Vec3& stem_direction);

}  // namespace tb
