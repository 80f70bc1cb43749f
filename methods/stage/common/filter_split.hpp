// What a cleanup filter (filter.box, filter.colour,
// filter.statistical_outlier, filter.radius_outlier) does to a sample: its
// kept points become the cloud, with their colours, normals and labels, and
// the removed ones go to a named part; the report counts both.
#pragma once

#include <cstddef>
#include <vector>

#include "core/sample.hpp"
#include "methods/stage.hpp"

namespace tb {

// The part both outlier filters leave their removed points in.
inline constexpr const char* kPartOutliers = "outliers";

// The kept and removed indices of a filter, each ascending, together all of
// the input.
struct FilterSplit {
  std::vector<std::size_t> kept;
  std::vector<std::size_t> removed;
};

// Index i kept when keep[i] is non-zero, for i < n.
[[nodiscard]] FilterSplit split_by(std::size_t n, const std::vector<char>& keep);

// Report values kept_points and removed_points and a note "<id>: kept ...".
void report_split(const char* id, const FilterSplit& split, const char* part, StageReport& report);

// Replaces the cloud by its kept points, the removed ones into `part`.
void apply_split(Sample& sample, const FilterSplit& split, const char* part);

}  // namespace tb
