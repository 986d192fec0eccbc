#include "landslide/sph/StateGuard.hpp"

#include <cmath>
#include <sstream>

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
  for (std::size_t a = 0; a < p.soilCount(); ++a) {
    const Vec3& x = p.position[a];
    if (!x.allFinite() || !p.velocity[a].allFinite() || !p.stress[a].allFinite() || !std::isfinite(p.density[a]) ||
        !std::isfinite(p.plastic_strain[a]))
      fail(a, "NaN or Inf in the particle state");
    if (x.x() < limits_.lower.x() || x.x() > limits_.upper.x() || x.y() < limits_.lower.y() ||
        x.y() > limits_.upper.y())
      fail(a, "particle left the domain");
    if (p.density[a] < rho_lo || p.density[a] > rho_hi) {
      std::ostringstream what;
      what << "density " << p.density[a] << " kg/m^3 outside " << limits_.min_density_ratio << "-"
           << limits_.max_density_ratio << " times the initial density";
      fail(a, what.str());
    }
    if (p.velocity[a].squaredNorm() > vmax2) {
      std::ostringstream what;
      what << "speed " << p.velocity[a].norm() << " m/s above " << limits_.max_speed
           << " m/s, half the P-wave speed: the weakly compressible scheme has broken down (material too soft for its load, or time.cfl too large)";
      fail(a, what.str());
    }
  }
  if (dt < limits_.min_time_step) {
    std::ostringstream msg;
    msg << "time step collapsed to " << dt << " s (below " << limits_.min_time_step << " s) at step " << step
        << ", t = " << time << " s";
    throw NumericalFailure(msg.str());
  }
}

}  // namespace landslide
