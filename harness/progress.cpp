#include "harness/progress.hpp"

#include <cmath>
#include <fmt/format.h>
#include <unistd.h>

#include "core/format.hpp"

namespace tb {

using Clock = std::chrono::steady_clock;

std::string clock_text(double seconds) {
  const auto s = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

Progress::Progress(std::string what, ProgressMode mode, std::FILE* out) : what_(std::move(what)), out_(out) {
  shown_ = mode == ProgressMode::On || (mode == ProgressMode::Auto && ::isatty(::fileno(out)) == 1);
  start_ = last_draw_ = Clock::now();
}

Progress::~Progress() { finish(); }

void Progress::start(std::size_t total, std::size_t done_before, std::string what) {
  finish();
  const std::lock_guard guard(lock_);
  if (!what.empty()) what_ = std::move(what);
  total_ = total;
  done_before_ = done_before;
  done_ = failed_ = 0;
  slowest_.clear();
  slowest_seconds_ = -1.0;
  start_ = Clock::now();
  last_draw_ = start_ - std::chrono::seconds(1);
  draw(true);
}

void Progress::unit_done(bool failed, const std::string& label, double seconds) {
  const std::lock_guard guard(lock_);
  ++done_;
  failed_ += failed;
  if (seconds > slowest_seconds_) {
    slowest_seconds_ = seconds;
    slowest_ = label;
  }
  draw(done_before_ + done_ >= total_);
}

void Progress::finish() {
  const std::lock_guard guard(lock_);
  if (!open_) return;
  draw(true);
  std::fputc('\n', out_);
  std::fflush(out_);
  open_ = false;
}

std::string Progress::line() const {
  const std::lock_guard guard(lock_);
  return line_locked();
}

std::string Progress::line_locked() const {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const std::size_t done = done_before_ + done_;
  std::string s = fmt::format("{}: {}/{} units, {} failed, {} elapsed", what_, done, total_, failed_,
                              clock_text(elapsed));
  if (done_ > 0 && done < total_)
    s += fmt::format(", ~{} left", clock_text(elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done)));
  if (slowest_seconds_ >= 0.0 && !slowest_.empty())
    s += fmt::format(", slowest {} {} s", slowest_, format_fixed(slowest_seconds_, 1));
  return s;
}

void Progress::draw(bool force) {
  if (!shown_) return;
  const auto now = Clock::now();
  if (!force && now - last_draw_ < std::chrono::milliseconds(200)) return;
  last_draw_ = now;
  // \33[K clears what a longer earlier line left.
  std::fprintf(out_, "\r%s\33[K", line_locked().c_str());
  std::fflush(out_);
  open_ = true;
}

}  // namespace tb
