#pragma once
// Progress of a long run on stderr: phase, simulated time / end time, steps per second, ETA.
// On a terminal the line is refreshed in place; otherwise one line every few seconds; nothing when quiet.
#include <chrono>
#include <string>

#include "landslide/sph/SphSolver.hpp"

namespace landslide::app {

class ProgressReporter {
 public:
  explicit ProgressReporter(bool quiet);
  void report(const ProgressInfo& info);
  void message(const std::string& line);  // a line that must not be overwritten
  void finish();

 private:
  bool quiet_;
  bool tty_;
  bool dirty_ = false;
  std::chrono::steady_clock::time_point last_;
  double interval_s_;
  ProgressInfo last_info_{};
  bool have_unprinted_ = false;
  bool printed_any_ = false;
  void print(const ProgressInfo& info);
};

}  // namespace landslide::app
