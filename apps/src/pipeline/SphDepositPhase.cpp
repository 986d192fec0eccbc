#include "pipeline/SphDepositPhase.hpp"

#include <chrono>

#include "pipeline/DepositPhase.hpp"

namespace landslide::app {

PhaseRecord SphDepositPhase::run(RunContext& c) {
  const auto wall0 = std::chrono::steady_clock::now();
  const TransitionArtifact& t = *c.transition;
  const ParticleSet& p = *c.sph->runout_particles;
  const double dx = c.sph->spacing;
  // The soil that was above the slip surface at the decision; SPH masses are per metre in plane strain,
  // as the transition's slice of 1 m takes them. Volumes at the reference density, as the SPH column's
  // front takes them (SceneRunner).
  const double rho0 = c.scene.number("material.density");
  std::vector<coupling::DepositBody> bodies;
  bodies.reserve(t.slip.mobilised.size());
  for (const std::size_t i : t.slip.mobilised) {
    const Vec3& x = p.position[i];
    bodies.push_back({x.x(), x.x() - 0.5 * dx, x.x() + 0.5 * dx, x.y() + 0.5 * dx, p.mass[i], p.mass[i] / rho0});
  }
  // Bins of two spacings: the profile's top is the highest particle's, as a grain's is for the DEM.
  const coupling::DepositMeasures m =
      coupling::measureDeposit(bodies, t.ground, t.slip.points.front(), t.slice_thickness, 2.0 * dx,
                               c.scene.number("runout.front_thickness"));
  const double duration = c.sph->runout_end_time - t.failure_time;
  recordDeposit(c, m,
                {{"front_speed_max_m_s", c.sph->runout_front_speed_max},
                 {"front_speed_initial_m_s", c.sph->runout_front_speed_initial},
                 {"time_to_rest_s", c.sph->runout_at_rest ? nlohmann::json(duration) : nlohmann::json(nullptr)},
                 {"at_rest", c.sph->runout_at_rest},
                 {"detached_particles", m.detached}});
  PhaseRecord r{"deposit", c.sph->runout_end_time, c.sph->runout_end_time, 0.0, bodies.size(), "completed"};
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace landslide::app
