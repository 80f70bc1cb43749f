// `traitbench compare BASELINE CURRENT`: per method x trait, did the change
// make the method worse, judged on the paired per-sample errors
// (harness/run_comparison.hpp). Exit 1 when anything is worse (or, with
// --fail-on-truth-change, when the runs scored different truth), 0
// otherwise, 2 for usage errors and unreadable runs.
#include <fmt/format.h>

#include "core/error.hpp"
#include "harness/commands/commands.hpp"

namespace tb {

int compare_command(const CompareArgs& a) {
  RunComparisonOptions o = a.options;
  o.seed = parse_seed(a.seed, "--seed");
  if (a.runtime_gate > 0) {
    o.runtime = true;
    o.runtime_gate = a.runtime_gate;
  }
  RunComparison c;
  try {
    if (!a.rope_file.empty())
      for (const auto& [t, v] : read_tolerance_file(a.rope_file)) o.tolerance[t] = v;
    c = compare_runs(a.baseline, a.current, o);
  } catch (const Error& e) {
    // An unreadable run is not a regression of anything: exit 2, as usage.
    fmt::print(stderr, "traitbench: {}\n", e.what());
    return 2;
  }
  fmt::print("{}", a.json ? comparison_json(c) + "\n" : comparison_text(c));
  if (c.any_worse()) return 1;
  if (a.fail_on_truth_change && c.any_truth_changed()) return 1;
  return 0;
}

}  // namespace tb
