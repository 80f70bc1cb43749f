// The traitbench binary run as a user or a script runs it: a shell command
// in a working folder under `timeout 120`, its exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/paths.hpp"
#include "support/temp_dir.hpp"

namespace tb::test {

struct CliResult {
  int code = -1;
  std::string out, err;
};

inline CliResult run_cli(const std::string& args, const std::filesystem::path& cwd = process_scratch().path()) {
  const auto out = process_scratch().path() / "stdout.txt", err = process_scratch().path() / "stderr.txt";
  const std::string cmd = "cd '" + cwd.string() + "' && timeout 120 '" + std::string(traitbench_binary()) + "' " + args +
                          " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

}  // namespace tb::test
