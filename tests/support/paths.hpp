// Absolute paths fixed at configure time: the traitbench binary the CLI
// tests run and the repository root. Defined in one source file
// (tests/support/paths.cpp), so that no other test's compile command holds
// an absolute path (ccache then shares their objects between checkouts).
#pragma once

namespace tb::test {

[[nodiscard]] const char* traitbench_binary() noexcept;
[[nodiscard]] const char* source_dir() noexcept;

}  // namespace tb::test
