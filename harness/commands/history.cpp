// `traitbench history`: the standard suite's baselines over the commits
// that changed them (harness/history.hpp).
#include <fmt/format.h>

#include "harness/build_info.hpp"
#include "harness/commands/commands.hpp"
#include "harness/history.hpp"

namespace tb {

int history_command(const HistoryArgs& a) {
  HistoryOptions o;
  o.repository = a.repository.empty() ? std::filesystem::path(build_source_dir()) : std::filesystem::path(a.repository);
  if (!a.trait.empty()) o.trait = parse_trait(a.trait);
  const auto points = baseline_history(o);
  (void)write_history(a.out, points);
  std::size_t beyond = 0;
  for (const auto& p : points) beyond += p.verdict == "worse" || p.verdict == "better";
  fmt::print("{} points over the baseline commits of {} ({} beyond noise against the commit before)\n"
             "wrote {}/history.md, {}/history.csv, {}/plots/\n",
             points.size(), o.repository.string(), beyond, a.out, a.out, a.out);
  return 0;
}

}  // namespace tb
