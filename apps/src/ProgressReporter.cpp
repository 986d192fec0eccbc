#include "ProgressReporter.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace landslide::app {

ProgressReporter::ProgressReporter(bool quiet)
    : quiet_(quiet), tty_(::isatty(STDERR_FILENO) == 1), last_(std::chrono::steady_clock::now()),
      interval_s_(tty_ ? 0.5 : 3.0) {}

void ProgressReporter::report(const ProgressInfo& info) {
  if (quiet_) return;
  last_info_ = info;
  have_unprinted_ = true;
  const auto now = std::chrono::steady_clock::now();
  // The first line comes after a second, so short runs show one too.
  const double wait = printed_any_ ? interval_s_ : std::min(interval_s_, 1.0);
  if (std::chrono::duration<double>(now - last_).count() < wait) return;
  last_ = now;
  print(info);
}

void ProgressReporter::print(const ProgressInfo& info) {
  have_unprinted_ = false;
  printed_any_ = true;
  const long eta = std::isfinite(info.eta_seconds) ? std::lround(info.eta_seconds) : -1;
  char line[200];
  std::snprintf(line, sizeof line, "[%s] t = %.3f / %.3f s | step %zu | %.0f steps/s | ETA %02ld:%02ld:%02ld",
                toString(info.stage).c_str(), info.time, info.end_time, info.step, info.steps_per_second,
                eta / 3600, (eta / 60) % 60, eta % 60);
  if (tty_) {
    std::fprintf(stderr, "\r%-100s", line);
    dirty_ = true;
  } else {
    std::fprintf(stderr, "%s\n", line);
  }
  std::fflush(stderr);
}

void ProgressReporter::message(const std::string& text) {
  if (quiet_) return;
  if (dirty_) std::fprintf(stderr, "\n");
  dirty_ = false;
  std::fprintf(stderr, "%s\n", text.c_str());
}

void ProgressReporter::finish() {
  if (!quiet_ && !printed_any_ && have_unprinted_) print(last_info_);
  if (!quiet_ && dirty_) std::fprintf(stderr, "\n");
  dirty_ = false;
}

}  // namespace landslide::app
