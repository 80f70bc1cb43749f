// `traitbench experiment FILE.yaml --out DIR [--resume] [--force]`: an
// experiment file run end to end (harness/experiment.hpp), or an interrupted
// one gone on with.
#include <fmt/format.h>

#include "harness/commands/commands.hpp"
#include "harness/experiment.hpp"

namespace tb {

int experiment_command(const ExperimentArgs& a) {
  ExperimentContext ctx;
  ctx.paper_tables = default_paper_tables();
  ctx.command_line = a.command_line;
  ctx.jobs = a.jobs;
  ctx.execution = execution_policy(a.execution);
  ctx.resume = a.resume;
  ctx.force = a.force;
  Progress progress("experiment", progress_mode(a.execution));
  ctx.progress = &progress;
  try {
    (void)run_experiment(read_experiment(a.file), a.out, ctx);
  } catch (const ExperimentInterrupted& e) {
    fmt::print(stderr, "traitbench: {}\n", e.what());
    return 130;  // 128 + SIGINT, as `run` and a shell report it
  }
  fmt::print("wrote {}/report.md\n", a.out);
  return 0;
}

}  // namespace tb
