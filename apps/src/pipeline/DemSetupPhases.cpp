#include "pipeline/DemSetupPhases.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "landslide/coupling/DepositMeasures.hpp"

namespace landslide::app {

namespace {

using Clock = std::chrono::steady_clock;

DemSetupRun& runOf(RunContext& c) { return *c.dem_setup; }

PhaseRecord started(const std::string& name, const DemSetupRun& r) {
  PhaseRecord p;
  p.name = name;
  p.start_time_s = p.end_time_s = r.solver.time();
  p.particles = r.solver.particles().size();
  return p;
}

PhaseRecord& ended(PhaseRecord& p, const DemSetupRun& r, Clock::time_point wall0, std::string status) {
  p.end_time_s = r.solver.time();
  p.wall_time_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  p.particles = r.solver.particles().size();
  p.status = std::move(status);
  return p;
}

}  // namespace

std::vector<std::unique_ptr<Phase>> demSetupPhases(const std::string& setup) {
  std::vector<std::unique_ptr<Phase>> p;
  if (setup == "incline") {
    p.push_back(std::make_unique<DemInclinePhase>());
    return p;
  }
  p.push_back(std::make_unique<DemSettlePhase>());
  if (setup == "column_collapse" || setup == "repose") p.push_back(std::make_unique<DemReleasePhase>());
  if (setup == "repose") p.push_back(std::make_unique<DemGateLiftPhase>());
  if (setup == "column_collapse" || setup == "repose") p.push_back(std::make_unique<DemSetupRunoutPhase>());
  return p;
}

std::string demSetupResumePhase(const std::string& progress_phase) {
  return progress_phase == "done" ? std::string("none") : "dem." + progress_phase;
}

PhaseRecord DemSettlePhase::run(RunContext& c) {
  DemSetupRun& r = runOf(c);
  const auto wall0 = Clock::now();
  PhaseRecord rec = started(name(), r);
  r.progress.settle_rest_reached = r.solver.continueUntilRest(r.scene.settle_time, r.after_step);
  r.progress.settle_end_time = r.solver.time();
  // The column set-ups release next (no snapshot in between: a checkpoint never holds "release");
  // a packing is done.
  const bool released = r.scene.setup == "column_collapse" || r.scene.setup == "repose";
  r.progress.phase = released ? "release" : "done";
  return ended(rec, r, wall0, r.progress.settle_rest_reached ? "at_rest" : "time_limit");
}

PhaseRecord DemReleasePhase::run(RunContext& c) {
  DemSetupRun& r = runOf(c);
  const auto wall0 = Clock::now();
  PhaseRecord rec = started(name(), r);
  dem::DemParticles& p = r.solver.mutableParticles();
  std::vector<bool> keep(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) keep[i] = coupling::topOf(p, i) <= r.scene.column_height;
  p.retain(keep);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.velocity[i].setZero();
    p.angular_momentum[i].setZero();
    p.angular_velocity[i].setZero();
    p.initial_position[i] = p.position[i];
  }
  r.progress.initial_height = coupling::highestTop(p);
  r.progress.release_time = r.solver.time();
  if (r.scene.setup == "repose") {
    r.progress.phase = "lift";
  } else {
    r.solver.setPlaneActive("gate", false);
    r.progress.phase = "runout";
  }
  r.snapshot(r.solver);
  return ended(rec, r, wall0, "completed");
}

PhaseRecord DemGateLiftPhase::run(RunContext& c) {
  DemSetupRun& r = runOf(c);
  const auto wall0 = Clock::now();
  PhaseRecord rec = started(name(), r);
  // The gate rises at gate_speed from the release, its place a function of time alone (so a restart
  // puts it back exactly), until its lower edge clears the column; then it is taken away.
  const DemSetupSettings& ds = r.scene;
  const Vec3 up(0.0, ds.gate_speed, 0.0);
  const double clear = r.progress.initial_height + 2.0 * ds.particles.diameter;
  const double end = std::max(r.progress.release_time, ds.end_time);
  auto lift = [&] { return (r.solver.time() - r.progress.release_time) * ds.gate_speed; };
  // The column drains under the gate long before the gate passes its first height: once the gate's
  // lower edge is two diameters above every grain at or behind it, no grain touches it again, and it
  // is taken away then (the forces are the same) instead of lifted on past a heap at rest (a 0.2 x
  // 0.4 m column: 5.8 s of lift, the heap at rest after about 4). Checked every 100 steps, by the
  // step count, so that a restart checks at the same steps.
  auto drained = [&] {
    const dem::DemParticles& p = r.solver.particles();
    double top = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.position[i].x() - p.shape[i].boundingRadius() < ds.column_width + ds.particles.diameter)
        top = std::max(top, coupling::topOf(p, i));
    return lift() > top + 2.0 * ds.particles.diameter;
  };
  bool clear_of_grains = false;
  while (lift() < clear && r.solver.time() < end) {
    if (r.solver.stepCount() % 100 == 0 && (clear_of_grains = drained())) break;
    r.solver.moveMesh("gate", lift() * Vec3::UnitY(), up);
    r.solver.step();
    r.after_step(r.solver);
  }
  if (lift() < clear && !clear_of_grains) {  // stopped by time.end: a restart with a later end goes on
    c.finished = true;
    return ended(rec, r, wall0, "time_limit");
  }
  r.solver.setMeshActive("gate", false);
  r.progress.phase = "runout";
  return ended(rec, r, wall0, "completed");
}

PhaseRecord DemSetupRunoutPhase::run(RunContext& c) {
  DemSetupRun& r = runOf(c);
  const auto wall0 = Clock::now();
  PhaseRecord rec = started(name(), r);
  // A heap's body comes to rest while a grain or two may roll on along the floor for seconds (an n = 3
  // super-quadric heap: 20 s); the rule against the peak since the release lets the deposit decide.
  r.solver.setRestPeakKineticEnergyFraction(r.scene.runout_rest_peak_fraction);
  r.progress.runout_rest_reached =
      r.solver.continueUntilRest(std::max(r.progress.release_time, r.scene.end_time), r.after_step);
  // Stopped by time.end before rest: a restart with a later end goes on.
  if (r.progress.runout_rest_reached) r.progress.phase = "done";
  return ended(rec, r, wall0, r.progress.runout_rest_reached ? "at_rest" : "time_limit");
}

PhaseRecord DemInclinePhase::run(RunContext& c) {
  DemSetupRun& r = runOf(c);
  const auto wall0 = Clock::now();
  PhaseRecord rec = started(name(), r);
  const DemSetupSettings& ds = r.scene;
  const Vec3 x0 = r.progress.incline_start, downhill = inclineDownhill(ds);
  const double end = std::min(ds.end_time, 1e30);
  auto travel = [&] { return (r.solver.particles().position[0] - x0).dot(downhill); };
  while (r.solver.time() < end && travel() < ds.incline_length) {
    r.solver.step();
    r.after_step(r.solver);
  }
  // Stopped by time.end short of the length: a restart with a later end goes on.
  const bool done = travel() >= ds.incline_length;
  if (done) r.progress.phase = "done";
  return ended(rec, r, wall0, done ? "completed" : "time_limit");
}

}  // namespace landslide::app
