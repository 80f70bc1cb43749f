// filter.colour (mvs-ornamentals II-D: a point whose colour "is very close
// to the bright white or the pure black" is removed). Ours: near white is
// min(R, G, B) >= white_min (default 220: all three channels within 14 % of
// saturation, so the colour is both bright and grey: chroma <= 35), near
// black is max(R, G, B) <= black_max (default 30: 12 % of full scale). A
// green leaf (about (70, 140, 50)) stays from 0.22 of its brightness (green
// channel 31) to 4.4 times it (blue channel 219), so shading and highlights
// do not remove leaf points; the synthetic pot (40, 40, 42), soil and a
// bright yellow stay too (tests/methods/stage/filter/colour_test.cpp). The
// kept points become the cloud; the removed ones go to
// parts["colour_removed"].
//
// Preconditions: one colour per point. Throws tb::Error naming the value
// otherwise. Deterministic; O(n).
#pragma once

#include "core/geometry.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"
#include "methods/stage/common/filter_split.hpp"

namespace tb {

inline constexpr const char* kPartColourRemoved = "colour_removed";

struct ColourFilterOptions {
  int white_min = 220;  // near white: min(R, G, B) >= this; 256 removes no white
  int black_max = 30;   // near black: max(R, G, B) <= this; -1 removes no black
  [[nodiscard]] static const OptionTable<ColourFilterOptions>& table();
};

[[nodiscard]] bool is_near_white(const Rgb& c, const ColourFilterOptions& options = {}) noexcept;
[[nodiscard]] bool is_near_black(const Rgb& c, const ColourFilterOptions& options = {}) noexcept;
// Throws when the cloud has no colours (or not one per point).
[[nodiscard]] FilterSplit colour_filter(const PointCloud& cloud, const ColourFilterOptions& options = {});

// The catalogue entry (methods/stage/catalogue.cpp).
[[nodiscard]] Stage filter_colour_stage();

}  // namespace tb
