// Progress of long work on stderr: on a terminal one line rewritten in
// place (at most 10 times a second), otherwise a plain line every tenth of
// the work; nothing when quiet.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace rbfnav::app {

class Progress {
 public:
  Progress(long total, bool quiet) : total_(total), quiet_(quiet), tty_(::isatty(2) == 1) {}

  /// After item `done` (1-based) of the total: `what` describes the state so far.
  void update(long done, const std::string& what) {
    if (quiet_) return;
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double left = done > 0 ? elapsed * static_cast<double>(total_ - done) / static_cast<double>(done) : 0.0;
    if (tty_) {
      if (done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
      last_ = now;
      std::fprintf(stderr, "\r\033[K%ld/%ld %s, %.0f s left", done, total_, what.c_str(), left);
      if (done == total_) std::fputc('\n', stderr);
      std::fflush(stderr);
    } else {
      const long every = total_ >= 20 ? total_ / 10 : 1;
      if (done % every == 0 || done == total_)
        std::fprintf(stderr, "%ld/%ld %s, %.1f s elapsed, %.1f s left\n", done, total_, what.c_str(), elapsed, left);
    }
  }

 private:
  using Clock = std::chrono::steady_clock;
  long total_;
  bool quiet_;
  bool tty_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_{};
};

}  // namespace rbfnav::app
