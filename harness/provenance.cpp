#include "harness/provenance.hpp"

#include <cerrno>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "harness/build_info.hpp"

extern char** environ;

namespace tb {
namespace {

// Closes a file descriptor when it goes out of scope.
class Fd {
 public:
  explicit Fd(int fd = -1) noexcept : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  [[nodiscard]] int get() const noexcept { return fd_; }
  void reset() noexcept {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

// Spawn attributes and file actions, destroyed when they go out of scope.
struct SpawnSetup {
  posix_spawn_file_actions_t actions{};
  SpawnSetup() { ::posix_spawn_file_actions_init(&actions); }
  ~SpawnSetup() { ::posix_spawn_file_actions_destroy(&actions); }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

std::string trimmed_lines(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

}  // namespace

std::optional<std::string> run_program(const std::vector<std::string>& argv) {
  if (argv.empty()) return std::nullopt;
  int ends[2];
  // Close-on-exec: the child keeps only the write end, as its stdout.
  if (::pipe2(ends, O_CLOEXEC) != 0) return std::nullopt;
  Fd read_end(ends[0]), write_end(ends[1]);

  SpawnSetup setup;
  if (::posix_spawn_file_actions_addopen(&setup.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0) != 0 ||
      ::posix_spawn_file_actions_adddup2(&setup.actions, write_end.get(), STDOUT_FILENO) != 0 ||
      ::posix_spawn_file_actions_addopen(&setup.actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0) != 0)
    return std::nullopt;

  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (::posix_spawnp(&pid, args[0], &setup.actions, nullptr, args.data(), environ) != 0) return std::nullopt;
  write_end.reset();  // EOF once the child exits

  std::string out;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(read_end.get(), buf, sizeof buf);
    if (n > 0) out.append(buf, static_cast<std::size_t>(n));
    else if (n == 0 || errno != EINTR) break;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return std::nullopt;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return out;
}

SourceCommit commit_of(const std::filesystem::path& folder) {
  SourceCommit c;
  const std::string dir = folder.string();
  const auto head = run_program({"git", "-C", dir, "rev-parse", "--short=12", "HEAD"});
  if (!head || trimmed_lines(*head).empty()) return c;
  c.commit = trimmed_lines(*head);
  const auto status = run_program({"git", "-C", dir, "status", "--porcelain", "--untracked-files=no"});
  c.dirty = status && !trimmed_lines(*status).empty();
  return c;
}

std::string source_commit() { return commit_of(build_source_dir()).text(); }

}  // namespace tb
