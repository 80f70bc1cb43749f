// lw.chord: leaf length and width as straight distances between the key
// points, the baseline eggplant-lw 1 cites ("the linear distance between
// leaf petiole and tip [3-6]"): |p_lend - p_lstart| and |p_wend - p_wstart|.
//
// What it measures: the chord. On a flat leaf that is the length and width
// along the surface; on a leaf bent along its midrib onto an arc of radius R
// it is 2 R sin(a / R) for a midrib 2a long, shorter than the leaf_length
// truth (the midrib's arc length), by design: it answers "how far apart are
// base and tip", not "how long is the midrib".
//
// Key points: from the sample where it has them (option
// use_sample_key_points), else the automatic rule of eggplant-lw 2.2
// (methods/common/key_points.hpp).
//
// Preconditions: at least 3 points, not all coincident, not collinear (the
// PCA frame of the automatic rule; checked in both modes so that a leaf is
// accepted or refused whatever the mode); the key points of each trait
// distinct. Complexity O(n).
#pragma once

#include "core/sample.hpp"
#include "methods/common/key_points.hpp"
#include "methods/method.hpp"

namespace tb {

// The key-point mode is its only option (methods/common/key_points.hpp).
using ChordOptions = KeyPointOptions;

struct ChordResult {
  double leaf_length = 0.0;  // m, |p_lend - p_lstart|
  double leaf_width = 0.0;   // m, |p_wend - p_wstart|
  LeafKeyPoints key_points;  // the key points used, and where they came from
};

[[nodiscard]] ChordResult lw_chord(const Sample& leaf, const ChordOptions& options = {});

// The catalogue entry (methods/catalogue.cpp).
[[nodiscard]] Method lw_chord_method();

}  // namespace tb
