// `traitbench history`: the standard suite's baselines over the commits
// that changed them (harness/history.hpp). Exit 0, or 2 when the folder is
// not a git checkout or a baseline cannot be read.
#include <fmt/format.h>

#include "core/error.hpp"
#include "harness/build_info.hpp"
#include "harness/commands/commands.hpp"
#include "harness/history.hpp"

namespace tb {

int history_command(const HistoryArgs& a) {
  HistoryOptions o;
  o.repository = a.repository.empty() ? std::filesystem::path(build_source_dir()) : std::filesystem::path(a.repository);
  if (!a.trait.empty()) o.trait = parse_trait(a.trait);
  std::vector<HistoryPoint> points;
  try {
    points = baseline_history(o);
  } catch (const Error& e) {
    // Not a git checkout, or a baseline git cannot show: unreadable input,
    // exit 2 as compare does.
    fmt::print(stderr, "traitbench: {}\n", e.what());
    return 2;
  }
  (void)write_history(a.out, points);
  std::size_t beyond = 0;
  for (const auto& p : points) beyond += p.verdict == "worse" || p.verdict == "better";
  fmt::print("{} points over the baseline commits of {} ({} beyond noise against the commit before)\n"
             "wrote {}/history.md, {}/history.csv, {}/plots/\n",
             points.size(), o.repository.string(), beyond, a.out, a.out, a.out);
  return 0;
}

}  // namespace tb
