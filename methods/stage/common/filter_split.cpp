#include "methods/stage/common/filter_split.hpp"

#include <fmt/format.h>

namespace tb {

FilterSplit split_by(std::size_t n, const std::vector<char>& keep) {
  FilterSplit s;
  for (std::size_t i = 0; i < n; ++i) (keep[i] ? s.kept : s.removed).push_back(i);
  return s;
}

void report_split(const char* id, const FilterSplit& s, const char* part, StageReport& report) {
  report.values["kept_points"] = static_cast<double>(s.kept.size());
  report.values["removed_points"] = static_cast<double>(s.removed.size());
  report.notes.push_back(fmt::format("{}: kept {} of {} points, {} to part '{}'", id, s.kept.size(),
                                     s.kept.size() + s.removed.size(), s.removed.size(), part));
}

void apply_split(Sample& sample, const FilterSplit& s, const char* part) {
  sample.parts[part] = sample.cloud.subset(s.removed);
  sample.cloud = sample.cloud.subset(s.kept);
}

}  // namespace tb
