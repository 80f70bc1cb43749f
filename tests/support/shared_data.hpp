// Where the tests find the material that lives beside the project rather
// than in it (the real scans' licences forbid copying them in): the data
// root ($TRAITBENCH_DATA, default ../shared/data next to the repository) and
// the papers' tables ($TRAITBENCH_PAPER_TABLES, default ../shared/paper-tables).
// Tests that need them GTEST_SKIP with the path they looked at when absent.
#pragma once

#include <cstdlib>
#include <filesystem>

#include "support/paths.hpp"

namespace tb::test {

// Absolute, from CMake: the tests find ../shared from any working folder.
inline std::filesystem::path repository_root() { return source_dir(); }

inline std::filesystem::path data_root() {
  if (const char* env = std::getenv("TRAITBENCH_DATA"); env && *env) return env;
  return (repository_root() / ".." / "shared" / "data").lexically_normal();
}

inline std::filesystem::path paper_tables_root() {
  if (const char* env = std::getenv("TRAITBENCH_PAPER_TABLES"); env && *env) return env;
  return (repository_root() / ".." / "shared" / "paper-tables").lexically_normal();
}

}  // namespace tb::test
