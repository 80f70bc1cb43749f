// `traitbench compare BASELINE CURRENT`: one line per regression, exit 1
// when there is any (harness/compare.hpp).
#include <fmt/format.h>

#include "harness/commands/commands.hpp"

namespace tb {

int compare_command(const CompareArgs& a) {
  const auto regressions = compare_summaries(a.baseline, a.current, a.options);
  for (const auto& r : regressions)
    fmt::print("REGRESSION {} {} {}: {} -> {}: {}\n", r.method, r.trait, r.metric, r.baseline, r.current, r.why);
  if (regressions.empty()) fmt::print("no regressions against {}\n", a.baseline);
  return regressions.empty() ? 0 : 1;
}

}  // namespace tb
