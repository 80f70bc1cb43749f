// The predicted organs of a plant sample, as the plant-level stem and
// height methods read them: leaf parts "leaf_001".. in name order and the
// part "stem" (what a leaf segmentation stage leaves, methods/stage.hpp).
// With `use_labels`, a sample without leaf parts but with organ labels gets
// them from the labels instead (organ::leaf(k), organ::stem; synthetic
// samples only: the truth, not a prediction).
#pragma once

#include <string>
#include <vector>

#include "core/sample.hpp"

namespace tb {

struct PlantOrgans {
  std::vector<PointCloud> leaves;  // in the parts' order (or by label, bottom to top)
  PointCloud stem;                 // may be empty
  bool from_labels = false;
};

// Throws tb::Error naming `method` when there are no leaves.
[[nodiscard]] PlantOrgans plant_organs(const Sample& sample, bool use_labels, const std::string& method);

}  // namespace tb
