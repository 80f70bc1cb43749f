// The organ label convention of every labelled cloud traitbench reads or
// writes: the per-point label column of synthetic scans (synthetic/scene.hpp
// writes it), of the labelled real maize scans in ../shared/data/real (1 =
// stem, k >= 2 = leaf k - 1, leaves counted from the bottom), and what
// segmentation stages and organ matching read. Every other part is
// negative, the petioles included (the papers exclude them from blade
// traits, and they are not stem either).
#pragma once

namespace tb::organ {

constexpr int background = -1;  // nothing of the plant set-up (walls, floor), and flying pixels into it
constexpr int pot = -2;
constexpr int soil = -3;
constexpr int turntable = -4;
constexpr int petiole = -5;
constexpr int stem = 1;
// Label of leaf `index` (1-based, from the bottom).
constexpr int leaf(int index) { return 1 + index; }
constexpr bool is_leaf(int label) { return label >= 2; }
constexpr int leaf_index(int label) { return label - 1; }
// Stem, leaves and petioles: the plant itself, not its set-up.
constexpr bool is_plant(int label) { return label >= stem || label == petiole; }

}  // namespace tb::organ
