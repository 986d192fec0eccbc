#include "landslide/geomech/FailureDetector.hpp"

#include <cmath>

namespace landslide {

void FailureDetector::start(double time) {
  start_ = time;
  critical_seen_ = false;
  displacement_rate_ = 0.0;
  samples_.clear();
  acceleration_ = 0.0;
  decision_ = {};
}

double FailureDetector::slope(const std::deque<Sample>& samples, double Sample::*field) {
  // Least-squares slope over the window: a two-point difference would pick up the elastic ringing
  // of the slope and see "zero" at every turning point.
  double st = 0.0, sy = 0.0;
  for (const Sample& s : samples) st += s.t, sy += s.*field;
  const double n = static_cast<double>(samples.size());
  const double tm = st / n, ym = sy / n;
  double stt = 0.0, sty = 0.0;
  for (const Sample& s : samples) stt += (s.t - tm) * (s.t - tm), sty += (s.t - tm) * (s.*field - ym);
  return stt > 0.0 ? sty / stt : 0.0;
}

bool FailureDetector::sample(double time, double mean_speed, double mean_displacement) {
  if (decision_.decided) return false;
  samples_.push_back({time, mean_speed, mean_displacement});
  while (samples_.size() > 2 && samples_.front().t <= time - settings_.window) samples_.pop_front();
  if (time - samples_.front().t < 0.9 * settings_.window) return false;  // not yet a full window
  acceleration_ = slope(samples_, &Sample::v);        // dV/dt
  displacement_rate_ = slope(samples_, &Sample::d);  // for the stability projection
  if (time - start_ < settings_.min_time) return false;
  const bool critical = std::abs(acceleration_) < settings_.acceleration_tolerance;
  critical_seen_ |= critical;
  const double nd = normalisedDisplacement(mean_displacement);
  const double projected = normalisedDisplacement(mean_displacement + std::max(0.0, displacement_rate_) *
                                                                          settings_.projection_time);
  const bool failed = critical_seen_ && nd > settings_.displacement_threshold;
  const bool stable = critical && projected <= settings_.displacement_threshold;
  if (!failed && !stable) return false;
  decideNow(time, mean_displacement);
  decision_.reason = "critical_point";
  return true;
}

void FailureDetector::samples(std::vector<double>& times, std::vector<double>& speeds,
                              std::vector<double>& displacements, bool& critical_seen) const {
  times.clear();
  speeds.clear();
  displacements.clear();
  for (const Sample& s : samples_) times.push_back(s.t), speeds.push_back(s.v), displacements.push_back(s.d);
  critical_seen = critical_seen_;
}

void FailureDetector::restore(double start, const std::vector<double>& times, const std::vector<double>& speeds,
                              const std::vector<double>& displacements, bool critical_seen) {
  start_ = start;
  decision_ = {};
  acceleration_ = 0.0;
  displacement_rate_ = 0.0;
  critical_seen_ = critical_seen;
  samples_.clear();
  for (std::size_t i = 0; i < times.size() && i < speeds.size() && i < displacements.size(); ++i)
    samples_.push_back({times[i], speeds[i], displacements[i]});
}

void FailureDetector::decideNow(double time, double mean_displacement) {
  decision_.decided = true;
  decision_.time = time;
  decision_.normalised_displacement = normalisedDisplacement(mean_displacement);
  decision_.failed = decision_.normalised_displacement > settings_.displacement_threshold;
  decision_.mean_acceleration = acceleration_;
  decision_.reason = "end_time";
}

}  // namespace landslide
