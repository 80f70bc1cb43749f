// Random leaf specs per crop: sizes, outlines, deformations and placement
// drawn from ranges typical of each crop at the growth stage its paper
// scanned. Where a range comes from a paper, the paper and table are named
// in crop_leaf_ranges()'s source text and in leaf_crops.cpp; every other
// range is ours, typical of the crop (general botanical knowledge), and
// says so.
//
//   eggplant       eggplant-lw: single ovate leaves with a cordate base
//   maranta        mvs-ornamentals: Maranta arundinacea, elliptic
//   dieffenbachia  mvs-ornamentals: Dieffenbachia picta, oblong-elliptic
//   maize          corn-tof: V3 seedlings, long straps with a pointed tip
//   lettuce        lettuce-kinect: butter lettuce, obovate, wavy margins
//
// A drawn spec has its blade base at the origin and azimuth uniform in
// [0, 360); plant models move it (pose.base, petiole insertion) to the
// stem. Deterministic: the same Rng state gives the same spec.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/random.hpp"
#include "synthetic/leaf_blade.hpp"

namespace tb {

enum class Crop { Eggplant, Maranta, Dieffenbachia, Maize, Lettuce };

[[nodiscard]] std::span<const Crop> all_crops() noexcept;
[[nodiscard]] std::string_view crop_name(Crop crop) noexcept;  // "eggplant", ...
[[nodiscard]] std::optional<Crop> find_crop(std::string_view name) noexcept;

// A closed interval drawn uniformly; lo == hi is a fixed value.
struct LeafRange {
  double lo = 0.0, hi = 0.0;
  [[nodiscard]] bool contains(double x) const noexcept { return x >= lo && x <= hi; }
};

// Ranges of one crop. Deformations are given as dimensionless turns so
// that they scale with the drawn size.
struct LeafRanges {
  OutlineFamily family = OutlineFamily::Gielis;
  LeafRange length;           // m, L
  LeafRange aspect;           // L / W
  LeafRange exponent;         // Gielis n1 = n2 = n3
  LeafRange ovate, notch_depth, notch_halfwidth, tip_extension, tip_halfwidth, margin_wave;
  LeafRange margin_wave_count;  // integer
  LeafRange base_width, widest_at;  // Strap
  LeafRange bend_turn;        // rad: curvature × L
  LeafRange droop_turn;       // rad: curvature_gain × L / 2, the turn the droop adds at the tip
  LeafRange cup_turn;         // rad: cup_curvature × W / 2, the margin's turn at the base
  LeafRange roll_turn;        // rad: cup_curvature_gain × W / 2, added toward the tip
  LeafRange twist;            // rad at the tip
  LeafRange wave_relative;    // wave_amplitude / W
  LeafRange wave_count;       // waves along L
  LeafRange elevation_deg;    // midrib at the base above horizontal
  LeafRange roll_deg;
  LeafRange thickness;        // m
  double petiole_probability = 0.0;
  LeafRange petiole_length;   // m, straight distance insertion to blade base
  LeafRange petiole_radius;   // m, at the insertion
  LeafRange petiole_taper;    // radius at the blade / radius at the insertion
  LeafRange petiole_rise_deg; // petiole elevation above the midrib's at the base
  // Maize only: a vertical stem axis this far (m) behind the blade base, so
  // that single leaves carry corn-tof's leaf_angle; 0 = none.
  double stem_offset = 0.0;
  std::string source;         // where the ranges come from
};

[[nodiscard]] const LeafRanges& crop_leaf_ranges(Crop crop) noexcept;

// Draws a spec from `ranges` (any caller's, e.g. a preset's later growth
// stage). Throws tb::Error (Usage) when a range is empty (lo > hi).
[[nodiscard]] LeafSpec random_leaf_spec(const LeafRanges& ranges, Rng& rng);
[[nodiscard]] LeafSpec random_leaf_spec(Crop crop, Rng& rng);

}  // namespace tb
