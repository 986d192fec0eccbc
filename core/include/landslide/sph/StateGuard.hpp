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
  // Throws NumericalFailure naming the first offending particle (id, position), the step and the time.
  void check(const ParticleSet& p, std::size_t step, double time, double dt) const;
  // The same rules split for a sweep that checks each particle as it updates it: whether particle a
  // passes, and the failure (the particle's, found by the sweep, or else the time step's) to throw.
  bool particleOk(const ParticleSet& p, std::size_t a) const {
    const Vec3& x = p.position[a];
    const double rho = p.density[a];
    return finite(p, a) && !(x.x() < limits_.lower.x() || x.x() > limits_.upper.x() || x.y() < limits_.lower.y() ||
                             x.y() > limits_.upper.y()) &&
           !(rho < limits_.min_density_ratio * limits_.reference_density ||
             rho > limits_.max_density_ratio * limits_.reference_density) &&
           !(p.velocity[a].squaredNorm() > limits_.max_speed * limits_.max_speed);
  }
  // Throws for particle `failed` when it is a particle (< soil count), then for a collapsed dt.
  void report(const ParticleSet& p, std::size_t failed, std::size_t step, double time, double dt) const;
  const GuardLimits& limits() const { return limits_; }

 private:
  static bool finite(const ParticleSet& p, std::size_t a) {
    return p.position[a].allFinite() && p.velocity[a].allFinite() && p.stress[a].allFinite() &&
           std::isfinite(p.density[a]) && std::isfinite(p.plastic_strain[a]);
  }
  GuardLimits limits_;
};

}  // namespace landslide
