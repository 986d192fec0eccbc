#include <omp.h>
#include <unistd.h>

#include <optional>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "AtomicFile.hpp"
#include "Commands.hpp"
#include "ProgressReporter.hpp"
#include "RunRecorder.hpp"
#include "Scene.hpp"
#include "landslide/SphSolver.hpp"

namespace fs = std::filesystem;

namespace landslide::app {

namespace {

// Refuses an output directory that exists (unless forced) or cannot be created; touches nothing.
std::string checkOutputDirectory(const fs::path& dir, bool force) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) return "--out " + dir.string() + " exists and is not a directory";
    if (!force)
      return "--out " + dir.string() + " already exists; choose another directory or pass --force to overwrite it";
    if (::access(dir.c_str(), W_OK) != 0) return "--out " + dir.string() + " is not writable";
    return "";
  }
  fs::path parent = fs::absolute(dir, ec).parent_path();
  while (!parent.empty() && !fs::exists(parent, ec)) parent = parent.parent_path();
  if (parent.empty() || ::access(parent.c_str(), W_OK) != 0)
    return "--out " + dir.string() + " cannot be created (" + parent.string() + " is not writable)";
  return "";
}

// With --force, only the files a run writes are removed, never anything else in the directory.
void clearPreviousRun(const fs::path& dir) {
  std::error_code ec;
  for (const char* f : {"sph.pvd", "boundary.vtu", "history.csv", "summary.json", "scene.yaml"})
    fs::remove(dir / f, ec);
  fs::remove_all(dir / "sph", ec);
}

nlohmann::json failureJson(const SphSolver& solver) {
  const FailureDecision& d = solver.failureDetector().decision();
  return {{"detected", d.failed},
          {"decided", d.decided},
          {"time_s", d.decided ? nlohmann::json(d.time) : nlohmann::json(nullptr)},
          {"normalised_displacement", d.normalised_displacement},
          {"mean_acceleration_m_s2", d.mean_acceleration},
          {"decided_by", d.reason},
          {"displacement_threshold", solver.settings().failure.displacement_threshold},
          {"slope_height_m", solver.settings().failure.slope_height}};
}

}  // namespace

int runCommand(const RunOptions& o) {
  std::optional<Scene> scene;
  try {
    scene = Scene::load(o.scene, o.sets);
  } catch (const SceneError& e) {
    printSceneErrors(e.messages());
    return kExitBadInput;
  }
  if (o.threads < 0) {
    std::cerr << "error: --threads " << o.threads << " is not allowed; allowed: an integer >= 1\n";
    return kExitBadInput;
  }
  const fs::path dir = o.out;
  if (const std::string problem = checkOutputDirectory(dir, o.force); !problem.empty()) {
    std::cerr << "error: " << problem << "\nlandslide: nothing was written\n";
    return kExitBadInput;
  }
  if (o.threads > 0) omp_set_num_threads(o.threads);

  const SolverSettings settings = scene->solverSettings();
  SphSolver solver(settings);
  ProgressReporter progress(o.quiet);
  progress.message("landslide " + versionString() + ": " + std::to_string(solver.particles().soilCount()) +
                   " soil + " + std::to_string(solver.particles().boundaryCount()) + " boundary particles, " +
                   std::to_string(omp_get_max_threads()) + " threads, dt = " + std::to_string(solver.timeStep()) +
                   " s");

  if (fs::exists(dir)) clearPreviousRun(dir);
  fs::create_directories(dir);
  writeFileAtomically(dir / "scene.yaml", scene->toYaml());
  const VtuEncoding encoding = std::get<std::string>(scene->value("output.vtu_encoding")) == "appended_raw"
                                   ? VtuEncoding::AppendedRaw
                                   : VtuEncoding::InlineBase64;
  RunRecorder recorder(dir, progress, encoding);

  std::string status = "completed";
  std::string error;
  try {
    solver.run(recorder);
  } catch (const NumericalFailure& e) {
    status = "numerical_failure";
    error = e.what();
  }
  progress.finish();
  recorder.writeHistory();

  const auto& p = solver.particles();
  const double wall = solver.wallSeconds();
  nlohmann::json summary = {
      {"version", versionString()},
      {"status", status},
      {"scene_file", o.scene},
      {"scene", scene->toJson()},
      {"particles", {{"soil", p.soilCount()}, {"boundary", p.boundaryCount()}, {"total", p.size()}}},
      {"steps", solver.stepCount()},
      {"simulated_time_s", solver.time()},
      {"wall_time_s", wall},
      {"threads", omp_get_max_threads()},
      {"particle_steps_per_second", wall > 0 ? p.soilCount() * solver.stepCount() / wall : 0.0},
      {"total_particle_steps_per_second", wall > 0 ? p.size() * solver.stepCount() / wall : 0.0},
      {"smoothing_length_m", solver.smoothingLength()},
      {"snapshots", recorder.snapshotCount()},
      {"stages", recorder.stageStartTimes()},
  };
  if (solver.equilibriumTime()) summary["equilibrium_time_s"] = *solver.equilibriumTime();
  else summary["equilibrium_time_s"] = nullptr;
  if (settings.loading.mode == LoadingMode::TwoStage) summary["failure"] = failureJson(solver);
  if (!error.empty()) summary["error"] = error;
  writeFileAtomically(dir / "summary.json", summary.dump(2) + "\n");

  if (!error.empty()) {
    std::cerr << "error: " << error << "\nlandslide: the run stopped; the last good snapshot and history are in "
              << dir.string() << "\n";
    return kExitRunFailed;
  }
  if (!o.quiet) {
    std::cerr << "landslide: done in " << wall << " s (" << solver.stepCount() << " steps, "
              << summary["particle_steps_per_second"].get<double>() << " particle-steps/s)\n";
    if (summary.contains("failure")) {
      const auto& f = summary["failure"];
      std::cerr << "landslide: slope " << (f["detected"].get<bool>() ? "FAILED" : "is stable")
                << " (normalised displacement " << f["normalised_displacement"].get<double>() << ", decided by "
                << f["decided_by"].get<std::string>() << ")\n";
    }
  }
  std::cout << "Results: " << fs::absolute(dir).string() << "\n"
            << "  summary:  " << (dir / "summary.json").string() << "\n"
            << "  history:  " << (dir / "history.csv").string() << "\n"
            << "  open in ParaView:  paraview " << (dir / "sph.pvd").string() << "\n";
  return kExitOk;
}

}  // namespace landslide::app
