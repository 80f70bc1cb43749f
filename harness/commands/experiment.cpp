// `traitbench experiment FILE.yaml --out DIR`: an experiment file run end
// to end (harness/experiment.hpp).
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
  Progress progress("experiment", progress_mode(a.execution));
  ctx.progress = &progress;
  (void)run_experiment(read_experiment(a.file), a.out, ctx);
  fmt::print("wrote {}/report.md\n", a.out);
  return 0;
}

}  // namespace tb
