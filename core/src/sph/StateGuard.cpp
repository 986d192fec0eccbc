#include "landslide/sph/StateGuard.hpp"

#include <cmath>
#include <sstream>

#include "landslide/ParallelFor.hpp"
#include "landslide/sph/SphSolver.hpp"

namespace landslide {

void StateGuard::check(const ParticleSet& p, std::size_t step, double time, double dt) const {
  // The first particle that fails any rule, found in parallel (this runs every step: serially it was
  // the master thread's work while the other waited), then reported as the serial scan reported it.
  report(p, firstWhere(0, p.soilCount(), [&](std::size_t i) { return !particleOk(p, i); }), step, time, dt);
}

void StateGuard::report(const ParticleSet& p, std::size_t a, std::size_t step, double time, double dt) const {
  auto fail = [&](const std::string& what) {
    std::ostringstream msg;
    msg << what << " at particle " << p.id[a] << " (position " << p.position[a].transpose() << ", velocity "
        << p.velocity[a].transpose() << ") at step " << step << ", t = " << time << " s";
    throw NumericalFailure(msg.str());
  };
  if (a < p.soilCount()) {
    const Vec3& x = p.position[a];
    if (!finite(p, a)) fail("NaN or Inf in the particle state");
    if (x.x() < limits_.lower.x() || x.x() > limits_.upper.x() || x.y() < limits_.lower.y() ||
        x.y() > limits_.upper.y())
      fail("particle left the domain");
    const double rho = p.density[a];
    if (rho < limits_.min_density_ratio * limits_.reference_density ||
        rho > limits_.max_density_ratio * limits_.reference_density) {
      std::ostringstream what;
      what << "density " << rho << " kg/m^3 outside " << limits_.min_density_ratio << "-"
           << limits_.max_density_ratio << " times the initial density";
      fail(what.str());
    }
    std::ostringstream what;
    what << "speed " << p.velocity[a].norm() << " m/s above " << limits_.max_speed
         << " m/s, half the P-wave speed: the weakly compressible scheme has broken down (material too soft for its load, or time.cfl too large)";
    fail(what.str());
  }
  if (dt < limits_.min_time_step) {
    std::ostringstream msg;
    msg << "time step collapsed to " << dt << " s (below " << limits_.min_time_step << " s) at step " << step
        << ", t = " << time << " s";
    throw NumericalFailure(msg.str());
  }
}

}  // namespace landslide
