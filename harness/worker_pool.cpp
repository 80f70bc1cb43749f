#include "harness/worker_pool.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fmt/format.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/parse.hpp"

namespace tb {
namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_stop_signal(int) { g_stop = 1; }

// SIGINT and SIGTERM set g_stop while the pool runs (without SA_RESTART, so
// poll wakes up); the previous handlers come back after.
class StopSignals {
 public:
  StopSignals() {
    g_stop = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::send(fd, p, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t size) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

struct Slot {
  pid_t pid = -1;
  int fd = -1;
  bool busy = false;
  UnitRange range;
  std::size_t next = 0;      // the unit it is running
  Clock::time_point started;  // when it started `next`
  std::string buffer;         // bytes read, not yet a whole frame
};

[[noreturn]] void child_main(int fd, const WorkerPoolJob& job, bool tbb_clean) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
  if (job.memory_limit_bytes > 0) {
    const rlimit limit{job.memory_limit_bytes, job.memory_limit_bytes};
    ::setrlimit(RLIMIT_AS, &limit);
  }
  const auto emit = [fd](std::size_t k, const std::string& bytes) {
    const std::uint64_t head[2] = {k, bytes.size()};
    if (!write_all(fd, head, sizeof head) || !write_all(fd, bytes.data(), bytes.size())) ::_exit(0);
  };
  const int threads = tbb_clean ? std::max(1, job.threads_per_worker) : 1;
  std::uint64_t range[2];
  while (read_all(fd, range, sizeof range)) {
    const UnitRange r{static_cast<std::size_t>(range[0]), static_cast<std::size_t>(range[1])};
    if (threads > 1) {
      tbb::task_arena arena(threads);
      arena.execute([&] { job.child(r, emit); });
    } else {
      job.child(r, emit);
    }
  }
  std::fflush(nullptr);
  ::_exit(0);
}

// Joins TBB's worker threads so that forked children can start their own;
// false when TBB is in use elsewhere in the process.
bool finalize_tbb() {
  try {
    tbb::task_scheduler_handle handle{tbb::attach{}};
    return tbb::finalize(handle, std::nothrow);
  } catch (...) {
    return false;
  }
}

class Pool {
 public:
  explicit Pool(const WorkerPoolJob& job) : job_(job), pending_(job.ranges.begin(), job.ranges.end()) {
    parent_ = ::getpid();
    tbb_clean_ = finalize_tbb();
    slots_.resize(static_cast<std::size_t>(std::max(1, job.workers)));
  }
  ~Pool() { kill_all(); }
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  bool run() {
    while (!pending_.empty() || std::any_of(slots_.begin(), slots_.end(), [](const Slot& s) { return s.busy; })) {
      if (g_stop) {
        kill_all();
        return false;
      }
      dispatch();
      wait_and_read();
      enforce_timeouts();
    }
    close_all();
    return true;
  }

 private:
  void spawn(Slot& s) {
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
      fail_input(fmt::format("executor: cannot make a socket for a worker: {}", std::strerror(errno)));
    std::fflush(nullptr);  // else the child would print the parent's buffered output again
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(fds[0]);
      ::close(fds[1]);
      fail_input(fmt::format("executor: cannot start a worker process: {}", std::strerror(errno)));
    }
    if (pid == 0) {
      ::close(fds[0]);
      for (const auto& other : slots_)
        if (other.fd >= 0) ::close(other.fd);
      if (::getppid() != parent_) ::_exit(0);  // the parent died before PR_SET_PDEATHSIG
      child_main(fds[1], job_, tbb_clean_);
    }
    ::close(fds[1]);
    s = Slot{};
    s.pid = pid;
    s.fd = fds[0];
  }

  void dispatch() {
    for (auto& s : slots_) {
      if (s.busy || pending_.empty()) continue;
      if (s.pid < 0) spawn(s);
      const UnitRange r = pending_.front();
      pending_.pop_front();
      const std::uint64_t msg[2] = {r.first, r.last};
      if (!write_all(s.fd, msg, sizeof msg)) {
        // An idle child that died (killed from outside) has run nothing of
        // this range: a fresh one takes it.
        reap(s);
        spawn(s);
        if (!write_all(s.fd, msg, sizeof msg))
          fail_input(fmt::format("executor: a new worker process ({}) does not take work", s.pid));
      }
      s.busy = true;
      s.range = r;
      s.next = r.first;
      s.started = Clock::now();
    }
  }

  void wait_and_read() {
    std::vector<pollfd> fds;
    std::vector<Slot*> owners;
    for (auto& s : slots_)
      if (s.busy) {
        fds.push_back({s.fd, POLLIN, 0});
        owners.push_back(&s);
      }
    if (fds.empty()) return;
    int wait_ms = 1000;
    if (job_.timeout_seconds > 0) {
      for (const auto* s : owners) {
        const double left = job_.timeout_seconds - std::chrono::duration<double>(Clock::now() - s->started).count();
        wait_ms = std::min(wait_ms, static_cast<int>(std::ceil(std::max(0.0, left) * 1000.0)) + 1);
      }
    }
    const int n = ::poll(fds.data(), fds.size(), wait_ms);
    if (n <= 0) return;  // a timeout, or EINTR: g_stop is looked at next
    for (std::size_t i = 0; i < fds.size(); ++i)
      if (fds[i].revents != 0) read_from(*owners[i]);
  }

  void read_from(Slot& s) {
    char chunk[65536];
    const ssize_t n = ::read(s.fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) return;
    if (n <= 0) {
      lost(s, Failure::Crashed, "");
      return;
    }
    s.buffer.append(chunk, static_cast<std::size_t>(n));
    for (;;) {
      if (s.buffer.size() < 16) return;
      std::uint64_t head[2];
      std::memcpy(head, s.buffer.data(), sizeof head);
      if (s.buffer.size() < 16 + head[1]) return;
      const auto k = static_cast<std::size_t>(head[0]);
      std::string bytes = s.buffer.substr(16, static_cast<std::size_t>(head[1]));
      s.buffer.erase(0, 16 + static_cast<std::size_t>(head[1]));
      if (k != s.next) fail_input(fmt::format("executor: worker {} sent unit {} while running unit {}", s.pid, k, s.next));
      job_.finished(k, std::move(bytes));
      s.next = k + 1;
      s.started = Clock::now();
      if (s.next >= s.range.last) {
        s.busy = false;
        return;
      }
    }
  }

  void enforce_timeouts() {
    if (job_.timeout_seconds <= 0) return;
    for (auto& s : slots_) {
      if (!s.busy) continue;
      if (std::chrono::duration<double>(Clock::now() - s.started).count() < job_.timeout_seconds) continue;
      ::kill(s.pid, SIGKILL);
      lost(s, Failure::Timeout, fmt::format("timed out after {} s", format_shortest(job_.timeout_seconds)));
    }
  }

  // The slot's child is gone or killed: its unit `next` ends with
  // `failure`, the rest of its range goes back to the front of the queue.
  void lost(Slot& s, Failure failure, std::string message) {
    int status = 0;
    ::close(s.fd);
    while (::waitpid(s.pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (failure == Failure::Crashed) message = describe_wait_status(status);
    const UnitRange r = s.range;
    const std::size_t k = s.next;
    const bool busy = s.busy;
    s = Slot{};
    if (!busy) return;
    if (k + 1 < r.last) pending_.push_front({k + 1, r.last});
    job_.died(k, failure, message);
  }

  void reap(Slot& s) {
    ::close(s.fd);
    int status = 0;
    while (::waitpid(s.pid, &status, 0) < 0 && errno == EINTR) {
    }
    s = Slot{};
  }

  void kill_all() {
    for (auto& s : slots_) {
      if (s.pid < 0) continue;
      ::kill(s.pid, SIGKILL);
      reap(s);
    }
  }

  // Idle children exit when their socket closes.
  void close_all() {
    for (auto& s : slots_)
      if (s.pid >= 0) ::close(s.fd);
    for (auto& s : slots_) {
      if (s.pid < 0) continue;
      int status = 0;
      while (::waitpid(s.pid, &status, 0) < 0 && errno == EINTR) {
      }
      s = Slot{};
    }
  }

  const WorkerPoolJob& job_;
  std::deque<UnitRange> pending_;
  std::vector<Slot> slots_;
  pid_t parent_ = 0;
  bool tbb_clean_ = false;
};

}  // namespace

bool run_worker_pool(const WorkerPoolJob& job) {
  if (job.ranges.empty()) return true;
  StopSignals signals;
  Pool pool(job);
  return pool.run();
}

std::string describe_wait_status(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* abbrev = sigabbrev_np(sig);
    return fmt::format("killed by signal {} (SIG{})", sig, abbrev ? abbrev : "?");
  }
  if (WIFEXITED(status)) return fmt::format("exited with status {}", WEXITSTATUS(status));
  return fmt::format("ended with wait status {}", status);
}

std::uint64_t parse_memory_size(const std::string& text, const char* option) {
  const auto bad = [&]() -> std::uint64_t {
    fail_usage(fmt::format("{} expects a size such as 8G, 512M or a byte count (k, M, G, T: powers of 1024), "
                           "at least 16M, got '{}'",
                           option, text));
  };
  std::string number = text;
  if (!number.empty() && (number.back() == 'B' || number.back() == 'b')) number.pop_back();
  double scale = 1.0;
  if (!number.empty()) {
    switch (number.back()) {
      case 'k': case 'K': scale = 1024.0; break;
      case 'm': case 'M': scale = 1024.0 * 1024.0; break;
      case 'g': case 'G': scale = 1024.0 * 1024.0 * 1024.0; break;
      case 't': case 'T': scale = 1024.0 * 1024.0 * 1024.0 * 1024.0; break;
      default: break;
    }
    if (scale > 1.0) number.pop_back();
  }
  double v = 0.0;
  if (number.empty() || !parse_double(number, v) || !std::isfinite(v)) return bad();
  const double bytes = v * scale;
  if (bytes < 16.0 * 1024.0 * 1024.0 || bytes > 1e18) return bad();
  return static_cast<std::uint64_t>(bytes);
}

}  // namespace tb
