// Facts fixed when the binary was built: the source folder it was built
// from (reports name its commit, harness/provenance.hpp). Kept in one source file, so that the
// compile commands of every other file do not hold an absolute path (ccache
// then shares their objects between checkouts).
#pragma once

namespace tb {

// Absolute path of the repository the binary was built from.
[[nodiscard]] const char* build_source_dir() noexcept;

}  // namespace tb
