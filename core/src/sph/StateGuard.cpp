#include "landslide/sph/StateGuard.hpp"

#include <cmath>
#include <sstream>

#include "landslide/sph/SphSolver.hpp"

namespace landslide {

void StateGuard::report(const ParticleSet& p, std::size_t a, std::size_t step, double time, double dt) const {
  auto fail = [&](const std::string& what) {
    std::ostringstream msg;
    msg << what << " at particle " << p.id[a] << " (position " << p.position[a].transpose() << ", velocity "
        << p.velocity[a].transpose() << ") at step " << step << ", t = " << time << " s";
    throw NumericalFailure(msg.str());
  };
  if (a < p.soilCount()) {
    if (!finite(p, a)) fail("NaN or Inf in the particle state");
    if (!insideBox(p.position[a])) fail("particle left the domain");
    if (!densityOk(p.density[a])) {
      std::ostringstream what;
      what << "density " << p.density[a] << " kg/m^3 outside " << limits_.min_density_ratio << "-"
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
