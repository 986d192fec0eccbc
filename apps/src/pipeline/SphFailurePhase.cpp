#include "pipeline/SphFailurePhase.hpp"

#include "pipeline/LandslidePipeline.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

namespace landslide::app {

PhaseRecord SphFailurePhase::run(RunContext& c) {
  const auto wall0 = std::chrono::steady_clock::now();
  RunOutcome out = runSphScene(c.scene, c.dir, c.setup);
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  c.summary = out.summary;
  if (!out.ok) {  // the run reports the solver's error, whichever record it ends
    c.ok = false;
    c.error = out.error;
  }
  const nlohmann::json& s = out.summary;
  const std::size_t soil = s["particles"]["soil"].get<std::size_t>();
  // The gravity stage as its own record (it ran inside the same solver run).
  if (s.contains("stages") && s["stages"].contains("gravity")) {
    const double t0 = s["stages"]["gravity"].get<double>();
    const double t1 = s["stages"].contains("failure") ? s["stages"]["failure"].get<double>() : out.end_time;
    // Stage 1 ends at equilibrium, or at loading.gravity_max_time without it; in a two-stage run that
    // never reached the failure stage it was stopped. Stage 1 alone (loading.mode gravity) is the
    // whole run: it ends, or the run failed.
    const bool ended = mode_ == "gravity" ? out.ok : s["stages"].contains("failure");
    const char* status = !ended ? (mode_ == "gravity" ? "numerical_failure" : "stopped")
                         : s["equilibrium_time_s"].is_null() ? "max_time"
                                                             : "equilibrium";
    // Its wall time: the solver's clock from the gravity stage's start to the failure stage's.
    double gravity_wall = 0.0;
    if (s.contains("stage_wall_start_s") && s["stage_wall_start_s"].contains("gravity")) {
      const auto& w = s["stage_wall_start_s"];
      const double w1 = w.contains("failure") ? w["failure"].get<double>() : s["wall_time_s"].get<double>();
      gravity_wall = std::max(0.0, w1 - w["gravity"].get<double>());
    }
    if (mode_ == "gravity") {  // the whole run
      c.finished = true;
      c.sph = std::move(out);
      return {"sph.gravity", t0, t1, wall, soil, status};
    }
    c.phases.push_back({"sph.gravity", t0, t1, gravity_wall, soil, status});
    wall = std::max(0.0, wall - gravity_wall);
  }
  if (mode_ == "dynamic") {  // single-stage loading: one record, to rest or to time.end
    PhaseRecord r{name(), 0.0, out.end_time, wall, soil, "time_limit"};
    if (!out.ok) r.status = "numerical_failure";
    else if (s.contains("rest") && s["rest"]["reached"].get<bool>()) r.status = "at_rest";
    c.finished = true;
    c.sph = std::move(out);
    return r;
  }
  // runout.method sph: the run-out stage after the decision, in the same solver run, as its own record.
  std::optional<PhaseRecord> runout;
  if (out.runout_particles && s.contains("stage_wall_start_s") && s["stage_wall_start_s"].contains("runout")) {
    const double w0 = s["stage_wall_start_s"]["runout"].get<double>();
    const double runout_wall = std::max(0.0, s["wall_time_s"].get<double>() - w0);
    runout = PhaseRecord{"sph.runout", out.end_time, out.runout_end_time, runout_wall, soil,
                         out.runout_at_rest ? "at_rest" : "time_limit"};
    wall = std::max(0.0, wall - runout_wall);
  }
  PhaseRecord r{"sph.failure", s["stages"].contains("failure") ? s["stages"]["failure"].get<double>() : 0.0,
                out.end_time, wall, soil, "undecided"};
  if (!out.ok) {
    r.status = "numerical_failure";
  } else if (s.contains("failure") && s["failure"]["decided"].get<bool>()) {
    r.status = s["failure"]["detected"].get<bool>() ? "failed" : "stable";
  }
  // A landslide's status is the slope's (stable or failed); a plain run keeps its solver run's
  // (completed, numerical_failure), as its summary.json always said.
  if (isLandslideScene(c.scene))
    c.summary["status"] = r.status == "failed" ? "failed" : (r.status == "stable" ? "stable" : s["status"]);
  if (r.status != "failed") c.finished = true;  // nothing to hand over: a stable slope ends here
  c.sph = std::move(out);
  if (runout) {
    // The phase list reads in time order: sph.failure, then its run-out (the transition that follows
    // in the list measures the slope at the decision).
    c.phases.push_back(r);
    if (!c.ok) runout->status = "numerical_failure";
    return *runout;
  }
  return r;
}

}  // namespace landslide::app
