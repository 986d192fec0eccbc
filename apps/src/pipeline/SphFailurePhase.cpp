#include "pipeline/SphFailurePhase.hpp"

#include <chrono>

namespace landslide::app {

PhaseRecord SphFailurePhase::run(RunContext& c) {
  const auto wall0 = std::chrono::steady_clock::now();
  RunOutcome out = runScene(c.scene, c.dir, c.setup);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  c.summary = out.summary;
  const nlohmann::json& s = out.summary;
  const std::size_t soil = s["particles"]["soil"].get<std::size_t>();
  // The gravity stage as its own record (it ran inside the same solver run).
  if (s.contains("stages") && s["stages"].contains("gravity")) {
    const double t0 = s["stages"]["gravity"].get<double>();
    const double t1 = s["stages"].contains("failure") ? s["stages"]["failure"].get<double>() : out.end_time;
    // Stage 1 ends at equilibrium, or at loading.gravity_max_time without it.
    const char* status = !s["stages"].contains("failure") ? "stopped"
                         : s["equilibrium_time_s"].is_null() ? "max_time"
                                                             : "equilibrium";
    c.phases.push_back({"sph.gravity", t0, t1, 0.0, soil, status});
  }
  PhaseRecord r{"sph.failure", s["stages"].contains("failure") ? s["stages"]["failure"].get<double>() : 0.0,
                out.end_time, wall, soil, "undecided"};
  if (!out.ok) {
    c.ok = false;
    c.error = out.error;
    r.status = "numerical_failure";
  } else if (s.contains("failure") && s["failure"]["decided"].get<bool>()) {
    r.status = s["failure"]["detected"].get<bool>() ? "failed" : "stable";
  }
  c.summary["status"] = r.status == "failed" ? "failed" : (r.status == "stable" ? "stable" : s["status"]);
  if (r.status != "failed") c.finished = true;  // nothing to hand over: a stable slope ends here
  c.sph = std::move(out);
  return r;
}

}  // namespace landslide::app
