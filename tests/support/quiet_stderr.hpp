// Silences stderr (file descriptor 2) for one scope: qhull, through PCL,
// prints its statistics there when asked for a hull's volume.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>

namespace tb::test {

class QuietStderr {
 public:
  QuietStderr() : saved_(dup(2)) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 2);
    close(null);
  }
  ~QuietStderr() {
    std::fflush(stderr);
    dup2(saved_, 2);
    close(saved_);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_;
};

}  // namespace tb::test
