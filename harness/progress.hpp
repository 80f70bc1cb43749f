// The progress line of long commands (run, experiment, synth) on stderr:
//   run: 37/120 units, 2 failed, 0:42 elapsed, ~1:30 left, slowest lw.geodesic_dijkstra 3.2 s
// redrawn in place (carriage return) at most five times a second and once
// at the end. Shown when stderr is a terminal, so CI logs and pipes stay
// clean; --progress and --quiet force it on or off. Estimated time left is
// this session's mean time per unit times the units left (units a resumed
// run had done already count as done, not as time). Thread-safe.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <string>

namespace tb {

enum class ProgressMode { Auto, On, Off };

class Progress {
 public:
  // `what` starts the line ("run", "synth"); Auto: on when stderr is a terminal.
  explicit Progress(std::string what, ProgressMode mode = ProgressMode::Auto, std::FILE* out = stderr);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  [[nodiscard]] bool shown() const { return shown_; }
  // A new stretch of `total` units of which `done_before` are done already.
  void start(std::size_t total, std::size_t done_before = 0, std::string what = "");
  // One unit ended; `label` (a method id) and its seconds feed "slowest".
  void unit_done(bool failed, const std::string& label, double seconds);
  // Draws the last state and ends the line.
  void finish();

  // The line as drawn now (for tests).
  [[nodiscard]] std::string line() const;

 private:
  void draw(bool force);
  [[nodiscard]] std::string line_locked() const;

  std::string what_;
  std::FILE* out_;
  bool shown_ = false, open_ = false;
  mutable std::mutex lock_;
  std::size_t total_ = 0, done_before_ = 0, done_ = 0, failed_ = 0;
  std::string slowest_;
  double slowest_seconds_ = -1.0;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

// "0:42", "12:03", "1:02:03".
[[nodiscard]] std::string clock_text(double seconds);

}  // namespace tb
