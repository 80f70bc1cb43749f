#include "harness/organ_match.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>

#include "core/error.hpp"
#include "methods/stage.hpp"
#include "synthetic/scene.hpp"

namespace tb {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool is_true_stem(int label) { return label == organ::stem || label == organ::petiole; }

double share(std::size_t part, std::size_t whole) {
  return whole == 0 ? kNaN : static_cast<double>(part) / static_cast<double>(whole);
}

}  // namespace

SegmentationScore score_segmentation(const PointCloud& reference, const Sample& segmented,
                                     const std::set<int>& true_leaves) {
  if (!reference.has_labels())
    fail_input(fmt::format("organ matching: the reference cloud of {} has no labels", segmented.id));
  std::map<int, std::size_t> true_count;
  std::size_t true_leaf_points = 0, true_stem_points = 0;
  for (int l : reference.labels) {
    ++true_count[l];
    if (organ::is_leaf(l)) ++true_leaf_points;
    if (is_true_stem(l)) ++true_stem_points;
  }
  std::set<int> leaves = true_leaves;
  if (leaves.empty())
    for (const auto& [l, n] : true_count)
      if (organ::is_leaf(l)) leaves.insert(l);

  SegmentationScore s;
  s.leaves_true = leaves.size();
  std::size_t predicted_leaf_points = 0, predicted_leaf_true = 0;
  std::map<int, int> matched_by;  // true label -> number of parts matching it (at most 1 by the rule)
  std::map<int, std::size_t> merged_share;
  for (const auto& [name, part] : segmented.parts) {
    if (!is_leaf_part(name)) continue;
    if (!part.has_labels() && !part.empty())
      fail_input(fmt::format("organ matching: part {} of {} has no labels", name, segmented.id));
    ++s.leaves_predicted;
    std::map<int, std::size_t> count;
    for (int l : part.labels) ++count[l];
    OrganMatch m;
    m.part = name;
    m.predicted_points = part.size();
    predicted_leaf_points += part.size();
    for (const auto& [l, n] : count) {
      if (organ::is_leaf(l)) predicted_leaf_true += n;
      if (n > m.majority_points) {
        m.majority_points = n;
        m.majority_label = l;
      }
    }
    // Mutual majority.
    if (m.majority_label != 0 && leaves.count(m.majority_label) && 2 * m.majority_points > part.size()) {
      const std::size_t t = true_count[m.majority_label];
      if (2 * m.majority_points > t) {
        m.true_label = m.majority_label;
        m.true_points = t;
        m.overlap = m.majority_points;
        ++matched_by[m.true_label];
      }
    }
    if (2 * m.majority_points <= part.size() || !leaves.count(m.majority_label)) ++s.leaves_spurious;
    int big = 0;
    for (const auto& [l, n] : count)
      if (leaves.count(l) && 4 * n > true_count[l]) ++big;
    if (big >= 2) ++s.leaves_merged;
    s.matches.push_back(std::move(m));
  }
  s.leaves_found = matched_by.size();
  for (int l : leaves)
    if (!matched_by.count(l)) s.missed.push_back(l);
  // Split: an unmatched true leaf most of whose points reached leaf parts,
  // none of which holds a majority of them.
  for (int l : s.missed) {
    std::size_t in_parts = 0, best = 0;
    for (const auto& [name, part] : segmented.parts) {
      if (!is_leaf_part(name)) continue;
      const auto n = static_cast<std::size_t>(std::count(part.labels.begin(), part.labels.end(), l));
      in_parts += n;
      best = std::max(best, n);
    }
    if (2 * in_parts > true_count[l] && 2 * best <= true_count[l]) ++s.leaves_split;
  }
  s.leaf_precision = share(predicted_leaf_true, predicted_leaf_points);
  // Recall counts points of true leaves (any leaf label) that reached a leaf part.
  s.leaf_recall = share(predicted_leaf_true, true_leaf_points);
  if (auto it = segmented.parts.find(kPartStem); it != segmented.parts.end()) {
    const auto& stem = it->second;
    if (!stem.has_labels() && !stem.empty())
      fail_input(fmt::format("organ matching: part stem of {} has no labels", segmented.id));
    const auto hits = static_cast<std::size_t>(std::count_if(stem.labels.begin(), stem.labels.end(), is_true_stem));
    s.stem_precision = share(hits, stem.size());
    s.stem_recall = share(hits, true_stem_points);
  } else {
    s.stem_precision = kNaN;
    s.stem_recall = true_stem_points == 0 ? kNaN : 0.0;
  }
  return s;
}

}  // namespace tb
