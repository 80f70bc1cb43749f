// Organ matching: how well a pipeline's segmentation found the true organs,
// scored the same way for every pipeline (issue 6; mvs-ornamentals III-B,
// III-C). The reference is the labelled cloud that entered the pipeline's
// first segmentation stage (after registration, filters and smoothing, so
// that points those stages removed or resampled are not counted as
// segmentation losses: the pipeline reports them per stage), labelled with
// synthetic organ labels of
// synthetic/scene.hpp, or a labelled real file using the same rule: 1 =
// stem, k >= 2 = leaf k - 1); the prediction is the leaf parts
// ("leaf_001", ...) and the "stem" part a segmentation left in a Sample
// (methods/stage.hpp), whose points carry the same true labels.
//
// Rules (ours; the papers counted leaves by eye):
//   match      a predicted leaf P and a true leaf T match when more than
//              half of P's points are T's and P holds more than half of the
//              points T has in the reference ("mutual majority"). Each
//              predicted leaf and each true leaf has at most one match, so no
//              assignment problem arises and the rule is deterministic.
//   found      leaves found = true leaves with a match (III-C's "leaves
//              found of leaves true"); split = a true leaf whose points are
//              mostly spread over several predicted leaves none of which
//              holds a majority; merged = a predicted leaf holding more than
//              a quarter of each of two or more true leaves; spurious = a
//              predicted leaf with no majority true leaf.
//   points     leaf precision = share of predicted leaf points (all leaf
//              parts) whose true label is a leaf; leaf recall = share of the
//              reference's true leaf points that ended in some leaf part;
//              the same for the stem part against the true stem (label 1)
//              and petioles (organ::petiole), which III-B counts as stem.
//              Undefined shares (nothing predicted, nothing true) are NaN.
//   true leaves  the leaves the dataset lists for the file (its leaf rows'
//              labels), else every leaf label of the reference.
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "core/sample.hpp"

namespace tb {

struct OrganMatch {
  std::string part;               // predicted leaf part, e.g. "leaf_003"
  int true_label = 0;             // matched true leaf label; 0: none (spurious)
  std::size_t predicted_points = 0;
  std::size_t true_points = 0;    // points of the matched true leaf in the reference
  std::size_t overlap = 0;        // points of the part with the matched label
  int majority_label = 0;         // the part's most frequent true label (0 when it has no labels)
  std::size_t majority_points = 0;
};

struct SegmentationScore {
  std::size_t leaves_true = 0;
  std::size_t leaves_predicted = 0;
  std::size_t leaves_found = 0;        // true leaves matched
  std::size_t leaves_split = 0;
  std::size_t leaves_merged = 0;       // predicted leaves that merge two or more true leaves
  std::size_t leaves_spurious = 0;     // predicted leaves without a majority true leaf
  double leaf_precision = 0.0, leaf_recall = 0.0;   // points; NaN when undefined
  double stem_precision = 0.0, stem_recall = 0.0;
  std::vector<OrganMatch> matches;     // one per predicted leaf, in part order
  std::vector<int> missed;             // true leaf labels without a match
};

// `reference`: the labelled cloud the segmentation started from. `true_leaves`:
// the labels that count as true leaves (empty: every leaf label of the
// reference). Throws tb::Error (Input) when the reference or a part lacks
// labels.
[[nodiscard]] SegmentationScore score_segmentation(const PointCloud& reference, const Sample& segmented,
                                                   const std::set<int>& true_leaves = {});

}  // namespace tb
