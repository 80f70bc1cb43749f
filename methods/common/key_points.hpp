// The key points of eggplant-lw 2.2 (Fig. 2, Alg. 1) that every length and
// width method starts from: the two ends of the length (p_lstart at the
// petiole junction, p_lend at the tip) and of the width (p_wstart, p_wend).
//
// Two modes, selectable per method (option use_sample_key_points):
//   from the sample  the sample's own key points (synthetic truth carries
//                    them; the paper picked p_lstart by hand because "the
//                    point where the bounding box intersects with the u axis
//                    is not the petiole" on a cordate eggplant leaf);
//   automatic        the paper's rule: in the PCA frame (u, v, w), the
//                    points of least and greatest v are the width ends, the
//                    point of greatest u the length end and, where the paper
//                    chose by hand, the point of least u the length start.
// Width ends fall back to the automatic rule when the sample has none.
// Automatic key points are leaf points; sample key points need not be (they
// lie on the true surface): methods that need graph nodes snap them to the
// nearest point.
#pragma once

#include <cstddef>
#include <span>
#include <string>

#include "core/sample.hpp"
#include "methods/common/pca.hpp"
#include "methods/options.hpp"

namespace tb {

// The key-point mode of every length and width method that starts from key
// points (lw.chord, lw.cross_section, lw.cutting_plane, lw.geodesic_*):
// their options derive from it.
struct KeyPointOptions {
  bool use_sample_key_points = true;  // from the sample where it has them, else automatic
  [[nodiscard]] static const OptionTable<KeyPointOptions>& table();
};

struct LeafKeyPoints {
  Vec3 length_start, length_end;  // p_lstart (base), p_lend (tip)
  Vec3 width_start, width_end;    // p_wstart, p_wend
  bool length_from_sample = false;
  bool width_from_sample = false;
  // What a report should say: "key points: sample (length), automatic (width)" ...
  [[nodiscard]] std::string note() const;
};

[[nodiscard]] LeafKeyPoints leaf_key_points(const Sample& sample, const PcaFrame& frame, bool use_sample_key_points);

// Index of the point nearest to `p` (ties: the lowest index). Precondition:
// `points` not empty.
[[nodiscard]] std::size_t nearest_point(std::span<const Vec3> points, const Vec3& p);

}  // namespace tb
