#include "pipeline/DepositPhase.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "AtomicFile.hpp"
#include "LandslideOutputs.hpp"
#include "pipeline/TransitionPhase.hpp"

namespace landslide::app {

void recordDeposit(RunContext& c, const coupling::DepositMeasures& m, const nlohmann::json& runout_extra) {
  const TransitionArtifact& t = *c.transition;
  c.summary["runout"] = {{"distance_m", m.runout_distance},
                         {"front_x_m", m.front_x},
                         {"lower_exit_x_m", t.ground.lower_exit_x},
                         {"travel_angle_deg", m.travel_angle_deg},
                         {"front_thickness_m", m.front_thickness}};
  c.summary["runout"].update(runout_extra);
  c.summary["deposit"] = {{"fraction_on_slip_plane", m.fraction_on_slip_plane},
                          {"volume_m3", m.volume},
                          {"max_thickness_m", m.max_thickness},
                          {"profile", "analysis/deposit_profile.csv"}};
  std::ostringstream csv;
  csv << "x_m,thickness_m,ground_m\n";
  for (std::size_t i = 0; i < m.profile.thickness.size(); ++i) {
    const double x = m.profile.x0 + (i + 0.5) * m.profile.bin;
    csv << x << "," << m.profile.thickness[i] << "," << t.ground.heightAt(x) << "\n";
  }
  std::filesystem::create_directories(c.dir / "analysis");
  writeFileAtomically(c.dir / "analysis" / "deposit_profile.csv", csv.str());
  writeFileAtomically(c.dir / "analysis" / "deposit.json",
                      nlohmann::json{{"runout", c.summary["runout"]}, {"deposit", c.summary["deposit"]}}.dump(2) + "\n");
}

PhaseRecord DepositPhase::run(RunContext& c) {
  const auto wall0 = std::chrono::steady_clock::now();
  const TransitionArtifact& t = *c.transition;
  const RunoutArtifact& a = *c.runout;
  const double d_mean = grainShapes(c.scene).meanEquivalentDiameter();
  const coupling::DepositMeasures m =
      coupling::measureDeposit(a.grains, t.ground, t.slip.points.front(), t.slice_thickness, 2.0 * d_mean,
                               c.scene.number("runout.front_thickness"));
  PhaseRecord r{"deposit", t.failure_time + a.duration, t.failure_time + a.duration, 0.0, a.grains.size(),
                "completed"};
  recordDeposit(c, m,
                {{"front_speed_max_m_s", a.front_speed_max},
                 {"front_speed_initial_m_s", a.front_speed_initial},
                 {"mean_speed_4s_after_failure_m_s", a.mean_speed_at_4s},
                 {"time_to_rest_s", a.at_rest ? nlohmann::json(a.duration) : nlohmann::json(nullptr)},
                 {"at_rest", a.at_rest},
                 {"detached_grains", m.detached}});
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace landslide::app
