// `traitbench twin`: the sim-to-real check of a crop file (issue 14, point
// 4). `select` on the real dataset into OUT/real and on the crop's samples
// into OUT/synthetic, with the same methods, traits, seed, ROPE and
// clustering; then harness/twin.hpp compares the two decisions into
// OUT/twin.md and OUT/twin.json. Exit 0 on success, 2 on usage errors and
// unreadable input (either side), 1 when the real dataset fails its checks.
#include <filesystem>
#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "harness/commands/commands.hpp"
#include "harness/twin.hpp"

namespace tb {

namespace fs = std::filesystem;

int twin_command(const TwinArgs& a) {
  if (a.real.empty() || a.select.crop.empty()) {
    fmt::print(stderr, "traitbench: twin: give the real dataset (--real DIR) and its twin's crop (--crop FILE)\n");
    return 2;
  }
  SelectArgs real = a.select;
  real.dataset = a.real;
  real.crop.clear();
  real.count = 0;
  real.out = (fs::path(a.out) / "real").string();
  SelectArgs synthetic = a.select;
  synthetic.out = (fs::path(a.out) / "synthetic").string();

  const SelectOutcome r = select_and_write(real);
  if (r.status != 0) return r.status;
  const SelectOutcome s = select_and_write(synthetic);
  if (s.status != 0) return s.status;

  std::vector<TwinTrait> traits;
  try {
    traits = compare_twin(r.selections, r.rows, s.selections, s.rows);
  } catch (const Error& e) {
    fmt::print(stderr, "traitbench: {}\n", e.what());
    return 2;
  }
  std::vector<std::string> context{fmt::format("command: `{}`", a.select.command_line)};
  for (const auto& [side, o] : {std::pair{"real", &r}, std::pair{"synthetic", &s}})
    for (const auto& c : o->context)
      if (c.rfind("command:", 0) != 0) context.push_back(fmt::format("{}: {}", side, c));
  write_file_atomic(fs::path(a.out) / "twin.md", twin_markdown(traits, context));
  write_file_atomic(fs::path(a.out) / "twin.json", twin_json(traits) + "\n");
  if (a.json) {
    fmt::print("{}\n", twin_json(traits));
    return 0;
  }
  fmt::print("{}", twin_text(traits));
  fmt::print("wrote {0}/twin.md, {0}/twin.json; each side's select files in {0}/real and {0}/synthetic\n", a.out);
  return 0;
}

}  // namespace tb
