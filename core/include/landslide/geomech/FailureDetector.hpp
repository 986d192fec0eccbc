#pragma once
// Failure detection of the paper ("Failure detection and slip surface estimation"): after the cohesion
// drop, the critical point is where the mean acceleration dV/dt of the slope is close to zero; the slope
// has failed if its mean displacement, normalised by the slope height, then exceeds a threshold.
#include <deque>
#include <string>
#include <vector>

namespace landslide {

struct FailureSettings {
  double displacement_threshold = 0.001;  // normalised by slope height (paper: 0.1%)
  double acceleration_tolerance = 0.005;  // |dV/dt| below this (m/s^2) is "close to zero"
  double min_time = 0.5;                  // s after the cohesion drop before a decision may be taken
  double window = 0.5;                    // s over which dV/dt is fitted (averages out elastic ringing)
  double slope_height = 10.0;             // m
  // A critical point is read as "stable" only if the displacement, extrapolated this far (s) at its
  // current rate, stays below the threshold: at the speed peak of a slow slide dV/dt is zero too.
  double projection_time = 1.0;
};

struct FailureDecision {
  bool decided = false;
  bool failed = false;
  double time = 0.0;                     // s, absolute simulation time of the decision
  double normalised_displacement = 0.0;  // mean displacement since the drop / slope height
  double mean_acceleration = 0.0;        // dV/dt at the decision (m/s^2)
  std::string reason;                    // "critical_point" or "end_time"
};

class FailureDetector {
 public:
  explicit FailureDetector(const FailureSettings& s) : settings_(s) {}

  // Starts watching at the cohesion drop.
  void start(double time);
  // Feeds one sample: mass-weighted mean speed (m/s) and mean displacement since the drop (m).
  // Returns true when this sample took the decision: failed once a critical point has been reached and
  // the normalised displacement exceeds the threshold; stable at a critical point where the displacement,
  // projected over projection_time, stays below it.
  bool sample(double time, double mean_speed, double mean_displacement);
  // Forces a decision from the current displacement (end of the allowed time).
  void decideNow(double time, double mean_displacement);

  double meanAcceleration() const { return acceleration_; }
  double normalisedDisplacement(double mean_displacement) const {
    return mean_displacement / settings_.slope_height;
  }
  const FailureDecision& decision() const { return decision_; }
  double startTime() const { return start_; }
  // The samples of the current window, for checkpoints; restore() resumes from them.
  void samples(std::vector<double>& times, std::vector<double>& speeds, std::vector<double>& displacements,
               bool& critical_seen) const;
  void restore(double start, const std::vector<double>& times, const std::vector<double>& speeds,
               const std::vector<double>& displacements, bool critical_seen);
  const FailureSettings& settings() const { return settings_; }

 private:
  struct Sample {
    double t, v, d;  // time, mean speed, mean displacement since the drop
  };
  static double slope(const std::deque<Sample>& s, double Sample::*field);
  FailureSettings settings_;
  double start_ = 0.0;
  bool critical_seen_ = false;
  double displacement_rate_ = 0.0;
  std::deque<Sample> samples_;
  double acceleration_ = 0.0;
  FailureDecision decision_;
};

}  // namespace landslide
