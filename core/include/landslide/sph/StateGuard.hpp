#pragma once
// Checks the particle state after every step and stops the run, saying what went wrong, where and
// when, before corrupted state is integrated further or written: NaN/Inf in any field, particles that
// left the domain, density collapse or blow-up, speeds near the P-wave speed (the weakly compressible
// scheme has broken down), and a collapsing time step.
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
  const GuardLimits& limits() const { return limits_; }

 private:
  GuardLimits limits_;
};

}  // namespace landslide
