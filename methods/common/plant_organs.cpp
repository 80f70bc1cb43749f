#include "methods/common/plant_organs.hpp"

#include <fmt/format.h>
#include <map>

#include "core/error.hpp"
#include "core/organ.hpp"
#include "methods/stage.hpp"

namespace tb {

PlantOrgans plant_organs(const Sample& sample, bool use_labels, const std::string& method) {
  PlantOrgans o;
  for (const auto& [name, cloud] : sample.parts)
    if (is_leaf_part(name)) o.leaves.push_back(cloud);  // std::map: name order
  if (const auto it = sample.parts.find(kPartStem); it != sample.parts.end()) o.stem = it->second;
  if (!o.leaves.empty()) return o;
  if (!use_labels)
    fail(fmt::format("{}: the sample has no leaf parts (leaf_001, ...): run a leaf segmentation stage first "
                     "(seg.corn_leaf_cut), or set use_labels=true to take the true organ labels",
                     method));
  if (!sample.cloud.has_labels())
    fail(fmt::format("{}: use_labels=true but the sample has neither leaf parts nor point labels", method));
  std::map<int, std::vector<std::size_t>> by_leaf;
  std::vector<std::size_t> stem;
  for (std::size_t i = 0; i < sample.cloud.size(); ++i) {
    const int l = sample.cloud.labels[i];
    if (organ::is_leaf(l)) by_leaf[l].push_back(i);
    if (l == organ::stem) stem.push_back(i);
  }
  if (by_leaf.empty()) fail(fmt::format("{}: use_labels=true but no point carries a leaf label", method));
  for (const auto& [label, idx] : by_leaf) o.leaves.push_back(sample.cloud.subset(idx));
  if (o.stem.empty()) o.stem = sample.cloud.subset(stem);
  o.from_labels = true;
  return o;
}

}  // namespace tb
