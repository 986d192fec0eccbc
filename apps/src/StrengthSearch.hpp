#pragma once
// Bisection on a strength parameter (cohesion, or the strength-reduction factor), each trial a full
// failure-stage run restarted from one shared gravity-stage checkpoint.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "landslide/sph/SolverState.hpp"

namespace landslide::app {

struct TrialRun {
  double parameter = 0.0;
  bool failed = false;
  bool ok = true;  // false: numerical failure
  // A breakdown is no slope failure: the trial is run again at half the CFL; broke_down when that also
  // broke down (the trial then decides nothing and the search stops).
  bool retried = false, broke_down = false;
  double cfl = 0.0;   // of the run that decided (or of the last try)
  std::string error;  // the breakdown's message
  double decision_time_s = 0.0;
  double normalised_displacement = 0.0;
  std::string decided_by;
  std::string dir;
  double wall_time_s = 0.0;
};

struct BisectionResult {
  std::optional<double> stable_bound;  // the trial closest to failure that was stable
  std::optional<double> failed_bound;  // the trial closest to stability that failed
  std::vector<TrialRun> runs;
  std::optional<double> broke_down_at;  // the search stopped: this trial broke down numerically
  bool bracketed() const { return stable_bound && failed_bound && !broke_down_at; }
};

// `trial(x)` runs one value. The slope fails at low x when `fails_below` (cohesion), at high x otherwise
// (strength-reduction factor). Stops once the bracket is narrower than `tolerance`, or at the first
// trial that broke down (it decides neither way).
BisectionResult bisect(double low, double high, double tolerance, bool fails_below,
                       const std::function<TrialRun(double)>& trial);

nlohmann::json toJson(const TrialRun& r);

// Writes DIR/plot_displacement.py and runs it to make DIR/displacement.png (the paper's Figure 2):
// normalised displacement against time, stable runs grey, failed black. Returns false (with a
// warning on stderr) where Python or matplotlib is missing; the numbers are in summary.json anyway.
bool plotDisplacement(const std::filesystem::path& dir, const std::string& parameter_label);

}  // namespace landslide::app
