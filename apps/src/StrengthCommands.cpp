// `landslide critical-cohesion` and `landslide factor-of-safety`: searches over repeated failure-stage
// runs that all start from one gravity-stage checkpoint.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "AtomicFile.hpp"
#include "Commands.hpp"
#include "SceneRunner.hpp"
#include "DemScene.hpp"
#include "StrengthSearch.hpp"
#include "landslide/geomech/LimitEquilibrium.hpp"
#include "landslide/io/Checkpoint.hpp"

namespace fs = std::filesystem;

namespace landslide::app {

namespace {

// For names and messages (a trial's directory, the answer line); the trials' scene overrides carry every
// digit (sceneOverride).
std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// Shared driver: validates, runs or reuses stage 1, bisects, writes summary.json and the plot.
int strengthSearch(const SearchOptions& o, const std::string& kind) {
  const bool cohesion = kind == "critical-cohesion";
  std::optional<Scene> base;
  try {
    base = Scene::load(o.scene, o.sets);
    if (isDemScene(*base))
      throw SceneError({o.scene + ": solver = 'dem' has no cohesion or slope to search; allowed: solver: sph"});
  } catch (const SceneError& e) {
    printSceneErrors(e.messages());
    return kExitBadInput;
  }
  const double low = o.low ? *o.low : (cohesion ? 1000.0 : 0.5);
  const double high = o.high ? *o.high : (cohesion ? 10000.0 : 3.0);
  const double tol = o.tolerance ? *o.tolerance : (cohesion ? 250.0 : 0.02);
  if (!(low >= 0.0) || !(high > low) || !(tol > 0.0) || (!cohesion && !(low > 0.0))) {
    std::cerr << "error: --low " << low << " --high " << high << " --tolerance " << tol
              << " is not allowed; allowed: 0 " << (cohesion ? "<=" : "<") << " low < high and tolerance > 0\n";
    return kExitBadInput;
  }
  // A given stage-1 checkpoint is read before anything is written: a bad one leaves no directory.
  std::optional<SolverState> gravity;
  std::string gravity_file;
  if (!o.restart.empty()) {
    try {
      io::Checkpoint c = io::readCheckpoint(o.restart);
      if (!c.sph)
        throw io::CheckpointError(o.restart + ": a DEM checkpoint (no SPH state); a strength search restarts from "
                                  "an SPH run's checkpoint_gravity.h5");
      gravity = std::move(c.sph);
    } catch (const io::CheckpointError& e) {
      std::cerr << "error: --restart " << e.what() << "\nlandslide: nothing was written\n";
      return kExitBadInput;
    }
    gravity_file = o.restart;
  }
  const fs::path dir = o.out;
  if (refuseOutputDirectory(dir, o.force)) return kExitBadInput;
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const auto t0 = std::chrono::steady_clock::now();
  fs::create_directories(dir);

  // Stage 1, shared by every trial: run it here unless a checkpoint from an earlier search is given.
  if (!gravity) {
    std::vector<std::string> sets = o.sets;
    sets.push_back("loading.mode=gravity");
    const Scene g = Scene::load(o.scene, sets);
    std::cerr << "landslide " << kind << ": stage 1 (damped gravity, large cohesion) ...\n";
    RunOutcome r = runSphScene(g, dir / "gravity", {o.scene, std::nullopt, "", true, std::nullopt, std::nullopt});
    if (!r.ok) {
      std::cerr << "error: stage 1: " << r.error << "\n";
      return kExitRunFailed;
    }
    gravity_file = (dir / "gravity" / "checkpoint_gravity.h5").string();
    gravity = io::readCheckpoint(gravity_file).sph;
    std::cerr << "landslide " << kind << ": stage 1 reached equilibrium at t = "
              << r.summary["equilibrium_time_s"] << " s in " << r.summary["wall_time_s"].get<double>() << " s\n";
  }

  const MaterialParameters m = base->solverSettings().material;
  auto sceneFor = [&](double x, std::optional<double> cfl) {
    std::vector<std::string> sets = o.sets;
    if (cfl) sets.push_back(sceneOverride("time.cfl", *cfl));
    sets.push_back("loading.mode=two_stage");
    sets.push_back("output.analyze_failure=false");  // trials need the decision only
    if (cohesion) {
      sets.push_back(sceneOverride("material.cohesion", x));
    } else {  // strength reduction: c / F and tan(phi) / F together; psi never above the reduced phi
      const double phi = std::atan(std::tan(m.friction_angle * M_PI / 180.0) / x) * 180.0 / M_PI;
      sets.push_back(sceneOverride("material.cohesion", m.cohesion / x));
      sets.push_back(sceneOverride("material.friction_angle", phi));
      sets.push_back(sceneOverride("material.dilatancy_angle", std::min(m.dilatancy_angle, phi)));
    }
    return Scene::load(o.scene, sets);
  };
  auto trial = [&](double x) {
    const std::string name = (cohesion ? "c_" : "F_") + number(x);
    const std::string what = cohesion ? "c = " + number(x) + " Pa" : "F = " + number(x);
    fs::path run_dir = dir / "runs" / name;
    double cfl = sceneFor(x, std::nullopt).number("time.cfl");
    RunOutcome r = runSphScene(sceneFor(x, std::nullopt), run_dir, {o.scene, gravity, gravity_file, true, std::nullopt, std::nullopt});
    TrialRun t;
    t.parameter = x;
    t.wall_time_s = r.summary["wall_time_s"].get<double>();
    if (!r.ok) {
      // A numerical breakdown says nothing about the slope: once more at half the time step.
      std::cerr << "  " << what << ": broke down numerically (" << r.error << "); again at time.cfl = "
                << number(0.5 * cfl) << "\n";
      t.retried = true;
      cfl *= 0.5;
      run_dir = dir / "runs" / (name + "_cfl_" + number(cfl));
      r = runSphScene(sceneFor(x, cfl), run_dir, {o.scene, gravity, gravity_file, true, std::nullopt, std::nullopt});
      t.wall_time_s += r.summary["wall_time_s"].get<double>();
    }
    t.ok = r.ok;
    t.cfl = cfl;
    t.dir = run_dir.string();
    const auto& f = r.summary["failure"];
    if (!r.ok) {
      t.broke_down = true;
      t.error = r.error;
      t.decided_by = "numerical_failure";
      std::cerr << "  " << what << ": broke down again; the search stops here, undecided (" << t.wall_time_s
                << " s)\n";
      return t;
    }
    t.failed = f["detected"].get<bool>();
    t.decision_time_s = f["time_s"].is_null() ? 0.0 : f["time_s"].get<double>();
    t.normalised_displacement = f["normalised_displacement"].get<double>();
    t.decided_by = f["decided_by"].get<std::string>();
    std::cerr << "  " << what << ": " << (t.failed ? "FAILED" : "stable") << " (normalised displacement "
              << t.normalised_displacement << ", decided at t = " << t.decision_time_s << " s by " << t.decided_by
              << ", " << t.wall_time_s << " s)\n";
    return t;
  };
  const BisectionResult b = bisect(low, high, tol, cohesion, trial);

  // The classical answer beside the SPH one.
  const SolverSettings st = base->solverSettings();
  const SoilStrength strength{m.density * st.loading.gravity, m.cohesion, m.friction_angle};

  nlohmann::json runs = nlohmann::json::array();
  for (const TrialRun& t : b.runs) {
    auto j = toJson(t);
    j[cohesion ? "cohesion" : "factor"] = t.parameter;
    char label[32];
    std::snprintf(label, sizeof label, cohesion ? "%.3g kPa" : "F %.3g", cohesion ? t.parameter / 1000.0 : t.parameter);
    j["label"] = label;
    runs.push_back(j);
  }
  auto bound = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  nlohmann::json summary = {{"version", versionString()},
                            {"command", kind},
                            {"scene_file", o.scene},
                            {"scene", base->toJson()},
                            {"gravity_checkpoint", gravity_file},
                            {"search", {{"low", low}, {"high", high}, {"tolerance", tol}}},
                            {"runs", runs},
                            {"parameter_label", cohesion ? "cohesion" : "strength reduction factor"},
                            {"displacement_threshold", st.failure.displacement_threshold},
                            {"bracketed", b.bracketed()},
                            {"threads", omp_get_max_threads()}};
  nlohmann::json breakdowns = nlohmann::json::array();
  for (const TrialRun& t : b.runs)
    if (t.retried) breakdowns.push_back({{"parameter", t.parameter}, {"recovered", !t.broke_down}, {"cfl", t.cfl}});
  summary["breakdowns"] = breakdowns;
  summary["broke_down_at"] = b.broke_down_at ? nlohmann::json(*b.broke_down_at) : nlohmann::json(nullptr);
  std::string answer;
  if (cohesion) {
    const double estimate = b.bracketed() ? 0.5 * (*b.stable_bound + *b.failed_bound) : NAN;
    summary["critical_cohesion"] = {{"stable_min", bound(b.stable_bound)},
                                    {"failed_max", bound(b.failed_bound)},
                                    {"estimate", b.bracketed() ? nlohmann::json(estimate) : nlohmann::json(nullptr)}};
    summary["bishop_critical_cohesion"] = criticalCohesionLem(st.geometry, strength, 1.0);
    answer = b.bracketed() ? "critical cohesion " + number(estimate) + " Pa (stable at " + number(*b.stable_bound) +
                                 ", failed at " + number(*b.failed_bound) + " Pa); Bishop: " +
                                 number(summary["bishop_critical_cohesion"].get<double>()) + " Pa"
                           : "not bracketed: the slope " +
                                 std::string(b.failed_bound ? "fails at --high" : "stands at --low") +
                                 "; widen --low/--high";
  } else {
    const double estimate = b.bracketed() ? 0.5 * (*b.stable_bound + *b.failed_bound) : NAN;
    summary["factor_of_safety"] = {{"stable_max", bound(b.stable_bound)},
                                   {"failed_min", bound(b.failed_bound)},
                                   {"estimate", b.bracketed() ? nlohmann::json(estimate) : nlohmann::json(nullptr)}};
    summary["bishop_factor_of_safety"] = findCriticalCircle(st.geometry, strength).factor_of_safety;
    answer = b.bracketed() ? "factor of safety " + number(estimate) + " (stable at F = " + number(*b.stable_bound) +
                                 ", failed at F = " + number(*b.failed_bound) + "); Bishop: " +
                                 number(summary["bishop_factor_of_safety"].get<double>())
                           : "not bracketed: the slope " +
                                 std::string(b.failed_bound ? "fails at --low" : "stands at --high") +
                                 "; widen --low/--high";
  }
  if (b.broke_down_at)
    answer = "no answer: the trial at " + std::string(cohesion ? "c = " : "F = ") + number(*b.broke_down_at) +
             (cohesion ? " Pa" : "") + " broke down numerically, also at half the CFL, so it decided nothing (" +
             "see summary.json runs[].error); fix the cause (time.cfl, the material) and search again";
  summary["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeFileAtomically(dir / "summary.json", summary.dump(2) + "\n");
  plotDisplacement(dir, summary["parameter_label"]);
  std::cout << "landslide " << kind << ": " << answer << "\n"
            << "  summary: " << (dir / "summary.json").string() << "\n"
            << "  plot:    " << (dir / "displacement.png").string() << "\n";
  return b.bracketed() ? kExitOk : kExitRunFailed;
}

}  // namespace

int criticalCohesionCommand(const SearchOptions& o) { return strengthSearch(o, "critical-cohesion"); }
int factorOfSafetyCommand(const SearchOptions& o) { return strengthSearch(o, "factor-of-safety"); }

}  // namespace landslide::app
