// The commit a report was made from, read by running `git` with an argument
// vector (posix_spawnp, no shell): a folder name holding a quote or a space
// is one argument like any other, never part of a command line.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tb {

// Runs `argv[0]` (looked up on PATH) with the arguments, stdin and stderr on
// /dev/null, and returns its stdout when it exits with status 0; nullopt
// when it cannot be started, is killed or exits with another status.
[[nodiscard]] std::optional<std::string> run_program(const std::vector<std::string>& argv);

struct SourceCommit {
  std::string commit = "unknown";  // abbreviated to 12 hex digits; "unknown" outside a git checkout
  bool dirty = false;              // tracked files differ from the commit
  // "1a4d4d8c0e5f", "1a4d4d8c0e5f+uncommitted" or "unknown", as reports print it.
  [[nodiscard]] std::string text() const { return dirty ? commit + "+uncommitted" : commit; }
};

// The commit checked out in `folder` and whether its tracked files changed.
[[nodiscard]] SourceCommit commit_of(const std::filesystem::path& folder);

// The commit of the source folder the binary was built from
// (build_source_dir()), as reports print it: the file plus this commit
// replays a run.
[[nodiscard]] std::string source_commit();

}  // namespace tb
