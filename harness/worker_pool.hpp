// Worker processes for the executor (harness/executor.hpp): the part of
// process isolation that knows nothing of units' types. The parent forks
// `workers` children; each is sent a range of consecutive unit positions
// over a Unix socket, runs them in order and sends back, after each, that
// unit's output as bytes (its JSON). The parent reads them as they come.
//
//   crash     a child that dies (a signal, the kernel's OOM killer, exit())
//             costs the unit it was running: died(k, Crashed, "killed by
//             signal 11 (SIGSEGV)"); the rest of its range goes to a fresh
//             child, nothing else is lost.
//   timeout   a unit running past timeout_seconds (counted from the moment
//             the child started it: the previous unit's output, or the
//             range's dispatch) has its child killed (SIGKILL):
//             died(k, Timeout, "timed out after 2 s").
//   memory    each child runs under setrlimit(RLIMIT_AS, memory_limit): an
//             allocation past it fails in the child (std::bad_alloc), which
//             the executor turns into a `memory` row; a child the limit
//             kills otherwise (an allocation failure that aborts) is a crash.
//   Ctrl-C    SIGINT and SIGTERM to the parent stop it cleanly: the children
//             (which ignore both) are killed, the units they were running
//             are not reported, and run_worker_pool returns false. Children
//             die with the parent (PR_SET_PDEATHSIG), even a SIGKILLed one.
//
// TBB: a forked child of a process whose TBB workers are running gets no
// worker threads. The parent joins its TBB workers (tbb::finalize) before
// forking, so each child starts TBB afresh with threads_per_worker threads;
// when that is refused (TBB busy elsewhere in the process) children run
// single-threaded.
// Linux only (prctl, fork).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "harness/result_rows.hpp"

namespace tb {

// Units [first, last) run by one child in order, with one worker state.
struct UnitRange {
  std::size_t first = 0, last = 0;
};

struct WorkerPoolJob {
  std::vector<UnitRange> ranges;     // dispatched in this order
  int workers = 1;                   // child processes at once, >= 1
  int threads_per_worker = 1;        // TBB threads inside each child
  double timeout_seconds = 0.0;      // per unit; 0: none
  std::uint64_t memory_limit_bytes = 0;  // per child (RLIMIT_AS); 0: none
  // In the child: run the units of `range` in order, calling emit(k, bytes)
  // after each. Must not throw (the executor's caller catches per unit).
  std::function<void(const UnitRange& range, const std::function<void(std::size_t, const std::string&)>& emit)> child;
  // In the parent, as units end, in the order they end: unit k's bytes.
  std::function<void(std::size_t k, std::string bytes)> finished;
  // In the parent: unit k's child died (Crashed) or was killed (Timeout).
  std::function<void(std::size_t k, Failure failure, const std::string& message)> died;
};

// Runs the job; returns true when every unit ended (finished or died),
// false when SIGINT or SIGTERM stopped it (see above). An exception from
// finished or died kills the children and propagates. Throws tb::Error
// when a child or socket cannot be made.
[[nodiscard]] bool run_worker_pool(const WorkerPoolJob& job);

// "killed by signal 11 (SIGSEGV)", "exited with status 3": a waitpid status.
[[nodiscard]] std::string describe_wait_status(int status);

// "8G", "512M", "64k", "1.5G", "1000000" (bytes; k, M, G, T are powers of
// 1024, case-insensitive, an optional trailing B): bytes. Throws tb::Error
// (Usage) naming `option`, the value and the valid form; at least 16 MiB.
[[nodiscard]] std::uint64_t parse_memory_size(const std::string& text, const char* option);

}  // namespace tb
