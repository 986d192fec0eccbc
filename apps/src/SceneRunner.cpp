#include "SceneRunner.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "AtomicFile.hpp"
#include "Commands.hpp"
#include "DemScene.hpp"
#include "DemSceneRunner.hpp"
#include "ProgressReporter.hpp"
#include "RunAnalysis.hpp"
#include "RunRecorder.hpp"
#include "pipeline/LandslidePipeline.hpp"
#include "landslide/coupling/DepositMeasures.hpp"
#include "landslide/coupling/HeapMeasures.hpp"
#include "landslide/sph/SphSolver.hpp"
#include "landslide/io/Checkpoint.hpp"

namespace fs = std::filesystem;

namespace landslide::app {

namespace {

// With --force, only the files a run writes are removed, never anything else in the directory.
void clearPreviousRun(const fs::path& dir) {
  std::error_code ec;
  for (const char* f : {"sph.pvd", "boundary.vtu", "history.csv", "summary.json", "scene.yaml", "checkpoint.h5",
                        "checkpoint_gravity.h5"})
    fs::remove(dir / f, ec);
  fs::remove_all(dir / "sph", ec);
  fs::remove_all(dir / "analysis", ec);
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

// A dynamic run (a column collapse, a released slope): the soil mass's extent from the back wall
// (x of the surface's first point) and its height above the base, at the start and now, by the same
// deposit-front rule as the DEM's (core/coupling), each particle spanning its spacing.
nlohmann::json dynamicRunoutJson(const SphSolver& solver, double front_thickness) {
  const ParticleSet& p = solver.particles();
  const SolverSettings& st = solver.settings();
  const double dx = st.discretisation.spacing;
  const double x0 = st.geometry.xMin(), base = st.geometry.base;
  struct Extent {
    double length, height;
    std::size_t detached;
    double front_thickness;
  };
  auto extent = [&](const std::vector<Vec3>& x) {
    std::vector<coupling::FrontBody> bodies(p.soilCount());
    double top = base;
    for (std::size_t a = 0; a < p.soilCount(); ++a) {
      bodies[a] = {x[a].x() - 0.5 * dx, x[a].x() + 0.5 * dx, p.mass[a] / st.material.density};
      top = std::max(top, x[a].y() + 0.5 * dx);
    }
    // Masses are per metre in plane strain, per slice in 3D.
    const double slice = solver.domain().dimension == 3 ? solver.domain().width : 1.0;
    const coupling::DepositFront f = coupling::depositFront(std::move(bodies), dx, slice, front_thickness);
    return Extent{f.x - x0, top - base, f.detached, f.thickness};
  };
  const Extent start = extent(p.initial_position), now = extent(p.position);
  const double L0 = start.length, H0 = start.height, L = now.length, H = now.height;
  const std::size_t detached = now.detached;
  const double a = L0 > 0 ? H0 / L0 : 0.0;
  auto orNull = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  return {{"runout",
           {{"initial_length_m", L0},
            {"final_length_m", L},
            {"normalised", L0 > 0 ? (L - L0) / L0 : 0.0},
            {"front_thickness_m", now.front_thickness}}},
          {"deposit",
           {{"final_height_m", H}, {"initial_height_m", H0}, {"aspect_ratio", a}, {"detached_particles", detached}}},
          {"references",
           {{"lube_2005_normalised_runout", coupling::lubeRunout(a)},
            {"lajeunesse_2005_normalised_runout", orNull(coupling::lajeunesseRunout(a))},
            {"nguyen_runout_ratio", orNull(coupling::nguyenRunoutRatio(a))},
            {"nguyen_height_ratio", orNull(coupling::nguyenHeightRatio(a))}}}};
}

// The SPH run-out's front speed by the DEM run-out's rule (coupling::frontMaterialSpeed) over as many
// leading particles as 5% of the mobilised mass holds, at every history sample; everything else goes on
// to the run's recorder.
class FrontSpeedTracker final : public SolverObserver {
 public:
  FrontSpeedTracker(SolverObserver& next, const SphSolver& solver, std::size_t leading)
      : next_(next), solver_(solver), leading_(leading), start_(solver.time()) {}
  void snapshot(const SphSolver& s) override { next_.snapshot(s); }
  void history(const HistoryRecord& r) override {
    next_.history(r);
    const ParticleSet& p = solver_.particles();
    const double v = coupling::frontMaterialSpeed(p.position, p.velocity, p.mass, p.soilCount(), leading_);
    max_ = std::max(max_, v);
    if (r.time - start_ <= 1.0) initial_ = std::max(initial_, v);
  }
  void stageStarted(const SphSolver& s, Stage st) override { next_.stageStarted(s, st); }
  void stageCompleted(const SphSolver& s, Stage st) override { next_.stageCompleted(s, st); }
  void progress(const ProgressInfo& i) override { next_.progress(i); }
  double maxSpeed() const { return max_; }
  double initialSpeed() const { return initial_; }

 private:
  SolverObserver& next_;
  const SphSolver& solver_;
  std::size_t leading_;
  double start_, max_ = 0.0, initial_ = 0.0;
};

// The filters on the run so far (DIR/analysis): the summary's slip surface and mobilised mass.
nlohmann::json analyse(const fs::path& dir) {
  try {
    const auto a = analyzeRun(dir, dir / "analysis");
    return {{"slip_surface", a["slip_surface"]},
            {"mobilised_volume_m3", a["mobilised_volume_m3"]},
            {"analysis", (dir / "analysis" / "analysis.json").string()}};
  } catch (const std::exception& e) {
    return {{"analysis_error", e.what()}};
  }
}

}  // namespace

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
  if (parent.empty() || !fs::is_directory(parent, ec) || ::access(parent.c_str(), W_OK) != 0)
    return "--out " + dir.string() + " cannot be created (" + parent.string() + " is not a writable directory)";
  return "";
}

bool refuseOutputDirectory(const fs::path& dir, bool force) {
  const std::string problem = checkOutputDirectory(dir, force);
  if (problem.empty()) return false;
  std::cerr << "error: " << problem << "\nlandslide: nothing was written\n";
  return true;
}

RestartInput loadRestart(const std::string& checkpoint, const std::vector<std::string>& sets) {
  io::Checkpoint c = io::readCheckpoint(checkpoint);
  if (!c.sph) {  // a DEM run's: its phase's DEM state only
    RestartInput in{Scene::parse(c.scene_yaml, checkpoint + " (scene)", sets), std::nullopt,
                    std::move(c.pipeline->dem), std::nullopt};
    if (!isDemScene(in.scene))
      throw io::CheckpointError(checkpoint + ": a DEM checkpoint, but the scene (with --set) is not solver: dem");
    return in;
  }
  if (c.sph->stage == "runout")
    throw io::CheckpointError(checkpoint + ": written in the SPH run-out stage (runout.method: sph), which cannot be "
                              "resumed yet; restart from the run's checkpoint_gravity.h5, or run again");
  RestartInput in{Scene::parse(c.scene_yaml, checkpoint + " (scene)", sets), std::move(c.sph), std::nullopt,
                  std::move(c.pipeline)};
  if (isDemScene(in.scene))
    throw io::CheckpointError(checkpoint + ": an SPH checkpoint, but the scene (with --set) is solver: dem");
  if (in.pipeline && !(std::get<std::string>(in.scene.value("solver")) == "sph" &&
                       std::get<std::string>(in.scene.value("runout.method")) == "dem"))  // DEM phases only
    throw io::CheckpointError(checkpoint + ": a landslide checkpoint in its phase '" + in.pipeline->phase +
                              "', but the scene (with --set) is no longer a landslide (runout.method: dem)");
  return in;
}

RunOutcome runScene(const Scene& scene, const fs::path& dir, const RunSetup& setup) {
  return isDemScene(scene) ? runDemScene(scene, dir, setup) : runSphPipeline(scene, dir, setup);
}

RunOutcome runSphScene(const Scene& scene, const fs::path& dir, const RunSetup& setup) {
  const SolverSettings settings = scene.solverSettings();
  SphSolver solver(settings);
  if (setup.restart) solver.restore(*setup.restart);  // throws before anything is written
  const std::size_t first_step = solver.stepCount();

  ProgressReporter progress(setup.quiet);
  progress.message("landslide " + versionString() + ": " + std::to_string(solver.particles().soilCount()) +
                   " soil + " + std::to_string(solver.particles().boundaryCount()) + " boundary particles, " +
                   std::to_string(omp_get_max_threads()) + " threads, dt = " + std::to_string(solver.timeStep()) +
                   " s" + (setup.restart ? ", restarted at t = " + std::to_string(solver.time()) + " s" : ""));

  if (fs::exists(dir)) clearPreviousRun(dir);
  fs::create_directories(dir);
  const std::string scene_yaml = scene.toYaml();
  writeFileAtomically(dir / "scene.yaml", scene_yaml);
  const VtuEncoding encoding = std::get<std::string>(scene.value("output.vtu_encoding")) == "appended_raw"
                                   ? VtuEncoding::AppendedRaw
                                   : VtuEncoding::InlineBase64;
  RunRecorder recorder(dir, progress, encoding, scene_yaml);

  RunOutcome out;
  out.ok = true;
  // runout.method sph: a failed slope's run goes on with the residual cohesion until the mass is at rest.
  const bool sph_runout = std::get<std::string>(scene.value("runout.method")) == "sph";
  std::optional<nlohmann::json> failure_analysis;
  try {
    solver.run(recorder);
    const FailureDecision& d = solver.failureDetector().decision();
    if (sph_runout && d.decided && d.failed) {
      // The hand-over sees the slope at the decision, as the DEM run-out's transition does; the
      // snapshot at the decision is the last on disk, so the analysis runs now.
      out.sph_particles = std::make_shared<const ParticleSet>(solver.particles());
      out.end_time = solver.time();
      if (std::get<bool>(scene.value("output.analyze_failure"))) failure_analysis = analyse(dir);
      solver.continueAsRunout(scene.number("runout.residual_cohesion"), scene.number("runout.max_time"),
                              scene.number("runout.rest_speed"), scene.number("time.rest_window"));
      // 5% of the mobilised particles (the analysis's mobilised volume over a particle's), as the DEM
      // takes 5% of its grains; all soil when the analysis is off.
      const double dx = settings.discretisation.spacing;
      const double particle_volume = settings.domain.dimension == 3 ? dx * dx * dx : dx * dx;
      double mobilised = static_cast<double>(solver.particles().soilCount());
      if (failure_analysis && failure_analysis->contains("mobilised_volume_m3") &&
          (*failure_analysis)["mobilised_volume_m3"].is_number())
        mobilised = (*failure_analysis)["mobilised_volume_m3"].get<double>() / particle_volume;
      FrontSpeedTracker tracker(recorder, solver, static_cast<std::size_t>(std::lround(0.05 * mobilised)));
      solver.run(tracker);
      out.runout_front_speed_max = tracker.maxSpeed();
      out.runout_front_speed_initial = tracker.initialSpeed();
      out.runout_particles = std::make_shared<const ParticleSet>(solver.particles());
      out.runout_end_time = solver.time();
      out.runout_at_rest = solver.restTime().has_value();
    }
  } catch (const NumericalFailure& e) {
    out.ok = false;
    out.error = e.what();
    // Never write the corrupted state: go back to the last state that passed the guard and save that.
    solver.restore(solver.lastGoodState());
    recorder.snapshot(solver);
    out.error += "; the last good state (t = " + std::to_string(solver.time()) + " s) is saved as the last snapshot "
                 "and checkpoint.h5";
  }
  progress.finish();
  recorder.writeHistory();

  const auto& p = solver.particles();
  const double wall = solver.wallSeconds();
  const double steps = static_cast<double>(solver.stepCount() - first_step);
  nlohmann::json summary = {
      {"version", versionString()},
      {"status", out.ok ? "completed" : "numerical_failure"},
      {"scene_file", setup.scene_file},
      {"scene", scene.toJson()},
      {"particles", {{"soil", p.soilCount()}, {"boundary", p.boundaryCount()}, {"total", p.size()}}},
      {"steps", solver.stepCount() - first_step},
      {"simulated_time_s", solver.time()},
      {"wall_time_s", wall},
      {"threads", omp_get_max_threads()},
      {"particle_steps_per_second", wall > 0 ? p.soilCount() * steps / wall : 0.0},
      {"total_particle_steps_per_second", wall > 0 ? p.size() * steps / wall : 0.0},
      {"smoothing_length_m", solver.smoothingLength()},
      {"snapshots", recorder.snapshotCount()},
      {"stages", recorder.stageStartTimes()},
      {"stage_wall_start_s", recorder.stageWallStarts()},
      {"checkpoint", (dir / "checkpoint.h5").string()},
  };
  if (setup.restart) summary["restarted_from"] = {{"file", setup.restart_file}, {"time_s", setup.restart->time}};
  if (solver.equilibriumTime()) summary["equilibrium_time_s"] = *solver.equilibriumTime();
  else summary["equilibrium_time_s"] = nullptr;
  if (fs::exists(dir / "checkpoint_gravity.h5")) summary["gravity_checkpoint"] = (dir / "checkpoint_gravity.h5").string();
  if (settings.loading.mode == LoadingMode::TwoStage) summary["failure"] = failureJson(solver);
  if (settings.loading.mode == LoadingMode::Dynamic) {
    summary.update(dynamicRunoutJson(solver, scene.number("runout.front_thickness")));
    summary["rest"] = {{"reached", solver.restTime().has_value()},
                       {"time_s", solver.restTime() ? nlohmann::json(*solver.restTime()) : nlohmann::json(nullptr)}};
  }
  if (!out.ok) summary["error"] = out.error;
  // The coupling step: a failed slope gets its slip surface and mobilised mass right away.
  if (!failure_analysis && out.ok && summary.contains("failure") && summary["failure"]["detected"].get<bool>() &&
      std::get<bool>(scene.value("output.analyze_failure")))
    failure_analysis = analyse(dir);
  if (failure_analysis) summary.update(*failure_analysis);
  writeFileAtomically(dir / "summary.json", summary.dump(2) + "\n");
  out.summary = std::move(summary);
  if (!out.sph_particles) {
    out.sph_particles = std::make_shared<const ParticleSet>(solver.particles());
    out.end_time = solver.time();
  }
  out.smoothing_length = solver.smoothingLength();
  out.spacing = settings.discretisation.spacing;
  return out;
}

}  // namespace landslide::app
