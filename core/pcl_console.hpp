// The one place PCL's console output is decided (PCL's pcl::console: the
// warnings and errors its algorithms print themselves, e.g. greedy
// projection's "Not enough neighbors are considered", straight to stderr).
// By default PCL is quiet: a method or stage reports what went wrong through
// its own result or tb::Error, and PCL's lines, with no sample or method
// named, only confuse the user's terminal. `--verbose` on the commands that
// run methods (run, measure, select, experiment, register) shows them.
//
// Debian 12's PCL 1.13 has no log-sink hook (pcl::console::setLogCallback
// came with PCL 1.14), so the mechanism is its process-wide verbosity level:
//   quiet    L_ALWAYS: nothing but PCL_ALWAYS lines (none of the algorithms
//            the project calls prints one);
//   verbose  L_WARN: PCL's errors and warnings, on stderr. Not L_INFO: PCL
//            prints its info lines on stdout, which `measure` keeps for its
//            JSON.
// The level is a global of PCL's library: forked worker processes
// (harness/worker_pool.hpp) inherit it, and a child that calls PCL first
// applies the same setting (use_pcl_console below). This header includes no
// PCL (performance.md: PCL headers cost 10-40 s per unit).
#pragma once

namespace tb {

// Shows (true) or hides (false, the default) PCL's console output from now
// on, in this process and in the worker processes it forks later.
// Thread-safe.
void set_pcl_console_verbose(bool verbose);

// Whether PCL's console output is shown.
[[nodiscard]] bool pcl_console_verbose();

// Every project source that calls into PCL calls this first: it applies
// the default (quiet) the first time when set_pcl_console_verbose was never
// called, so that a method called directly (a test, a benchmark) is as quiet
// as one run by the CLI. Cheap after the first call. Thread-safe.
void use_pcl_console();

}  // namespace tb
