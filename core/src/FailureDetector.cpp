#include "landslide/FailureDetector.hpp"

#include <cmath>

namespace landslide {

void FailureDetector::start(double time) {
  start_ = time;
  samples_.clear();
  acceleration_ = 0.0;
  decision_ = {};
}

bool FailureDetector::sample(double time, double mean_speed, double mean_displacement) {
  if (decision_.decided) return false;
  samples_.push_back({time, mean_speed});
  while (samples_.size() > 2 && samples_.front().t <= time - settings_.window) samples_.pop_front();
  if (time - samples_.front().t < 0.9 * settings_.window) return false;  // not yet a full window
  // dV/dt as the least-squares slope of V over the window: a two-point difference would pick up the
  // elastic ringing of the slope and see "zero" at every turning point.
  double st = 0.0, sv = 0.0;
  for (const Sample& s : samples_) st += s.t, sv += s.v;
  const double n = static_cast<double>(samples_.size());
  const double tm = st / n, vm = sv / n;
  double stt = 0.0, stv = 0.0;
  for (const Sample& s : samples_) stt += (s.t - tm) * (s.t - tm), stv += (s.t - tm) * (s.v - vm);
  acceleration_ = stt > 0.0 ? stv / stt : 0.0;
  if (time - start_ < settings_.min_time) return false;
  if (std::abs(acceleration_) >= settings_.acceleration_tolerance) return false;
  decideNow(time, mean_displacement);
  decision_.reason = "critical_point";
  return true;
}

void FailureDetector::samples(std::vector<double>& times, std::vector<double>& speeds) const {
  times.clear();
  speeds.clear();
  for (const Sample& s : samples_) times.push_back(s.t), speeds.push_back(s.v);
}

void FailureDetector::restore(double start, const std::vector<double>& times, const std::vector<double>& speeds) {
  start_ = start;
  decision_ = {};
  acceleration_ = 0.0;
  samples_.clear();
  for (std::size_t i = 0; i < times.size() && i < speeds.size(); ++i) samples_.push_back({times[i], speeds[i]});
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
