#include "landslide/sph/StateGuard.hpp"

#include <cmath>
#include <sstream>

#include "landslide/ParallelFor.hpp"
#include "landslide/sph/SphSolver.hpp"

namespace landslide {

void StateGuard::check(const ParticleSet& p, std::size_t step, double time, double dt) const {
  auto fail = [&](std::size_t a, const std::string& what) {
    std::ostringstream msg;
    msg << what << " at particle " << p.id[a] << " (position " << p.position[a].transpose() << ", velocity "
        << p.velocity[a].transpose() << ") at step " << step << ", t = " << time << " s";
    throw NumericalFailure(msg.str());
  };
  const double vmax2 = limits_.max_speed * limits_.max_speed;
  const double rho_lo = limits_.min_density_ratio * limits_.reference_density;
  const double rho_hi = limits_.max_density_ratio * limits_.reference_density;
  auto finite = [&](std::size_t a) {
    return p.position[a].allFinite() && p.velocity[a].allFinite() && p.stress[a].allFinite() &&
           std::isfinite(p.density[a]) && std::isfinite(p.plastic_strain[a]);
  };
  auto inside = [&](std::size_t a) {
    const Vec3& x = p.position[a];
    return !(x.x() < limits_.lower.x() || x.x() > limits_.upper.x() || x.y() < limits_.lower.y() ||
             x.y() > limits_.upper.y());
  };
  auto densityOk = [&](std::size_t a) { return !(p.density[a] < rho_lo || p.density[a] > rho_hi); };
  auto speedOk = [&](std::size_t a) { return !(p.velocity[a].squaredNorm() > vmax2); };
  // The first particle that fails any rule, found in parallel (this runs every step: serially it was
  // the master thread's work while the other waited), then reported as the serial scan reported it.
  const std::size_t a =
      firstWhere(0, p.soilCount(), [&](std::size_t i) { return !(finite(i) && inside(i) && densityOk(i) && speedOk(i)); });
  if (a < p.soilCount()) {
    if (!finite(a)) fail(a, "NaN or Inf in the particle state");
    if (!inside(a)) fail(a, "particle left the domain");
    if (!densityOk(a)) {
      std::ostringstream what;
      what << "density " << p.density[a] << " kg/m^3 outside " << limits_.min_density_ratio << "-"
           << limits_.max_density_ratio << " times the initial density";
      fail(a, what.str());
    }
    std::ostringstream what;
    what << "speed " << p.velocity[a].norm() << " m/s above " << limits_.max_speed
         << " m/s, half the P-wave speed: the weakly compressible scheme has broken down (material too soft for its load, or time.cfl too large)";
    fail(a, what.str());
  }
  if (dt < limits_.min_time_step) {
    std::ostringstream msg;
    msg << "time step collapsed to " << dt << " s (below " << limits_.min_time_step << " s) at step " << step
        << ", t = " << time << " s";
    throw NumericalFailure(msg.str());
  }
}

}  // namespace landslide
