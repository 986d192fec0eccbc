#pragma once
// Checks the particle state after every step and stops the run, saying what went wrong, where and
// when, before corrupted state is integrated further or written: NaN/Inf in any field, particles that
// left the domain, density collapse or blow-up, speeds near the P-wave speed (the weakly compressible
// scheme has broken down), and a collapsing time step.
#include <cmath>
#include <cstddef>

#include "landslide/Domain.hpp"
#include "landslide/sph/ParticleSet.hpp"

namespace landslide {

struct GuardLimits {
  Vec3 lower = Vec3::Constant(-1e30), upper = Vec3::Constant(1e30);  // the domain box (x, y; z unchecked)
  // rho / rho0: wide, since detached particles of a failing slope legitimately spread (c = 1.5 kPa reached 0.5).
  double min_density_ratio = 0.2, max_density_ratio = 5.0;
  double max_speed = 1e30;                                           // m/s
  double min_time_step = 0.0;                                        // s
  double reference_density = 1.0;
};

class StateGuard {
 public:
  explicit StateGuard(const GuardLimits& limits) : limits_(limits) {}
  // The rules in two parts, for the solver's sweep that checks each particle as it updates it: whether
  // particle a passes them, and then the failure to throw: NumericalFailure naming particle `failed`
  // (id, position), the step and the time, when it is a soil particle (the first the sweep found
  // failing; soilCount() for none), else when dt collapsed.
  bool particleOk(const ParticleSet& p, std::size_t a) const {
    return finite(p, a) && insideBox(p.position[a]) && densityOk(p.density[a]) && speedOk(p.velocity[a]);
  }
  void report(const ParticleSet& p, std::size_t failed, std::size_t step, double time, double dt) const;
  const GuardLimits& limits() const { return limits_; }

 private:
  static bool finite(const ParticleSet& p, std::size_t a) {
    return p.position[a].allFinite() && p.velocity[a].allFinite() && p.stress[a].allFinite() &&
           std::isfinite(p.density[a]) && std::isfinite(p.plastic_strain[a]);
  }
  bool insideBox(const Vec3& x) const {
    return !(x.x() < limits_.lower.x() || x.x() > limits_.upper.x() || x.y() < limits_.lower.y() ||
             x.y() > limits_.upper.y());
  }
  bool densityOk(double rho) const {
    return !(rho < limits_.min_density_ratio * limits_.reference_density ||
             rho > limits_.max_density_ratio * limits_.reference_density);
  }
  bool speedOk(const Vec3& v) const { return !(v.squaredNorm() > limits_.max_speed * limits_.max_speed); }
  GuardLimits limits_;
};

}  // namespace landslide
