#include "DemSceneRunner.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <sstream>

#include "AtomicFile.hpp"
#include "Commands.hpp"
#include "DemScene.hpp"
#include "DemVtuWriter.hpp"
#include "MeshFile.hpp"
#include "pipeline/DemSetupPhases.hpp"
#include "pipeline/PhaseRunner.hpp"
#include "landslide/coupling/DepositMeasures.hpp"
#include "landslide/coupling/GrainFill.hpp"
#include "landslide/coupling/HeapMeasures.hpp"
#include "landslide/dem/ContactGeometry.hpp"
#include "landslide/io/Checkpoint.hpp"

namespace fs = std::filesystem;

namespace landslide::app {

void preflightDemScene(const Scene& scene, const fs::path& scene_file) {
  const DemSetupSettings ds = demSetupSettingsFrom(scene, scene_file);
  if (!ds.mesh.empty()) {
    try {
      (void)readMeshFile(ds.mesh);
    } catch (const dem::MeshError& e) {
      throw SceneError({"walls.mesh = '" + std::get<std::string>(scene.value("walls.mesh")) + "': " + e.what() +
                        "; allowed: an ASCII or binary STL file or VTK XML polydata (.vtp), relative to the scene file"});
    }
  }
}

namespace {

using dem::DemParticles;
using dem::DemSolver;

using coupling::depositFront;
using coupling::frontOf;
using coupling::topOf;


// Snapshots (VTU + PVD), history rows and checkpoints of a DEM run. Every snapshot writes
// checkpoint.h5 beside it, so the last snapshot and the checkpoint are always the same good state.
class DemRecorder {
 public:
  DemRecorder(fs::path dir, const DemSetupSettings& ds, VtuEncoding encoding, bool quiet, std::string scene_yaml,
              dem::DemRunProgress& progress)
      : dir_(std::move(dir)), ds_(ds), encoding_(encoding), quiet_(quiet), scene_yaml_(std::move(scene_yaml)),
        progress_(progress), pvd_(dir_ / "dem.pvd"), shapes_pvd_(dir_ / "dem_shapes.pvd") {
    fs::create_directories(dir_ / "dem");
    if (ds.write_shapes) fs::create_directories(dir_ / "dem_shapes");
  }

  void afterStep(const DemSolver& s) {
    if (s.time() + 1e-12 >= progress_.next_history) {
      history_ << s.time() << "," << progress_.phase << "," << s.kineticEnergy() << "," << meanSpeed(s) << ","
               << depositFront(s.particles(), ds_.particles.diameter, ds_.slice_thickness, ds_.front_thickness).x << ","
               << coupling::highestTop(s.particles()) << ","
               << s.diagnostics().pair_contacts << "," << s.diagnostics().wall_contacts << ","
               << s.diagnostics().max_overlap_ratio << "\n";
      progress_.next_history += ds_.history_interval;
    }
    if (s.time() + 1e-12 >= progress_.next_output) {
      // Advanced first: the checkpoint written with the snapshot must not ask for it again.
      progress_.next_output += ds_.output_interval;
      snapshot(s);
    }
    const auto now = std::chrono::steady_clock::now();
    if (!quiet_ && std::chrono::duration<double>(now - last_report_).count() > 5.0) {
      last_report_ = now;
      std::cerr << "landslide: DEM " << progress_.phase << " t = " << s.time() << " s, mean kinetic energy "
                << s.meanKineticEnergy() << " J/particle, " << s.diagnostics().pair_contacts << " contacts\n";
    }
  }

  void snapshot(const DemSolver& s) {
    char name[32];
    std::snprintf(name, sizeof name, "%06zu.vtu", count_);
    writeDemParticlesVtu(s.particles(), dir_ / "dem" / name, s.time(), encoding_, ds_.slice_thickness,
                         ds_.particles.diameter);
    pvd_.add(s.time(), std::string("dem/") + name);
    if (ds_.write_shapes) {
      writeDemShapesVtu(s.particles(), dir_ / "dem_shapes" / name, s.time(), encoding_);
      shapes_pvd_.add(s.time(), std::string("dem_shapes/") + name);
    }
    ++count_;
    // The one checkpoint format: a DEM set-up's is its phase's DEM state, without an SPH state.
    io::Checkpoint c;
    c.pipeline.emplace();
    c.pipeline->dem = s.state();
    c.pipeline->dem.progress = progress_;
    c.pipeline->phase = progress_.phase;
    c.scene_yaml = scene_yaml_;
    c.software_version = versionString();
    io::writeCheckpoint(dir_ / "checkpoint.h5", c);
    last_good_ = std::move(c.pipeline->dem);
  }
  void writeHistory() const {
    writeFileAtomically(dir_ / "history.csv",
                        "time_s,phase,kinetic_energy_J,mean_speed_m_s,front_m,height_m,pair_contacts,wall_contacts,"
                        "max_overlap_ratio\n" + history_.str());
  }
  std::size_t count() const { return count_; }
  // The state of the last snapshot and checkpoint (empty before the first).
  const std::optional<dem::DemState>& lastGood() const { return last_good_; }

 private:
  static double meanSpeed(const DemSolver& s) {
    double v = 0.0;
    for (const auto& u : s.particles().velocity) v += u.norm();
    return s.particles().size() ? v / s.particles().size() : 0.0;
  }
  fs::path dir_;
  const DemSetupSettings& ds_;
  VtuEncoding encoding_;
  bool quiet_;
  std::string scene_yaml_;
  dem::DemRunProgress& progress_;
  PvdCollection pvd_, shapes_pvd_;
  std::ostringstream history_;
  std::size_t count_ = 0;
  std::optional<dem::DemState> last_good_;
  std::chrono::steady_clock::time_point last_report_ = std::chrono::steady_clock::now();
};

void clearPreviousDemRun(const fs::path& dir) {
  std::error_code ec;
  for (const char* f : {"dem.pvd", "dem_shapes.pvd", "history.csv", "summary.json", "scene.yaml", "checkpoint.h5"})
    fs::remove(dir / f, ec);
  fs::remove_all(dir / "dem", ec);
  fs::remove_all(dir / "dem_shapes", ec);
}

// The repose set-up's heap (core/coupling's measureHeap) as summary.json reports it.
nlohmann::json reposeMeasure(const DemParticles& p, const DemSetupSettings& ds) {
  const coupling::HeapMeasures m = coupling::measureHeap(p, ds.particles.diameter, ds.slice_thickness);
  nlohmann::json j = {{"front_m", m.front}, {"apex_height_m", m.apex_height}, {"fit_columns", m.fit_columns},
                      {"gate_speed_m_s", ds.gate_speed}};
  if (!m.angle_deg) {
    j["angle_deg"] = nullptr;
    j["solid_fraction"] = nullptr;
    j["warning"] = "fewer than three surface columns to fit: the heap is too small for its grains";
    return j;
  }
  j["angle_deg"] = *m.angle_deg;
  j["fit_rms_m"] = *m.fit_rms;
  j["toe_m"] = *m.toe;
  j["solid_fraction"] = m.solid_fraction ? nlohmann::json(*m.solid_fraction) : nlohmann::json(nullptr);
  j["reached_end_wall"] = reachesEndWall(m.front, ds);
  if (j["reached_end_wall"].get<bool>())
    j["warning"] = "the heap reached the end wall: its angle is not that of a free heap; lengthen column.floor_length";
  return j;
}

// The grains and walls of a scene at its start.
DemSolver buildSolver(const DemSetupSettings& ds) {
  std::mt19937 rng(ds.seed);
  DemParticles particles;
  const double L0 = ds.column_width, H0 = ds.column_height, W = ds.slice_thickness;
  const Vec3 incline_normal = inclineNormal(ds);
  if (ds.setup == "incline") {
    dem::ParticleDistribution one = ds.particles;
    one.size_spread = 0.0;
    const dem::SuperQuadric shape = one.shapeOf(one.diameter);
    const dem::BodyPose pose{&shape, Vec3::Zero(), Mat3::Identity()};
    const double lift = -dem::supportWorld(pose, -incline_normal).dot(incline_normal);
    particles.add(shape, one.density, lift * incline_normal);
  } else {
    // Enough particles to overfill the column at a loose packing; the surplus above H0 is trimmed.
    const double solid_fraction = 0.62;
    const std::size_t target =
        static_cast<std::size_t>(std::ceil(1.15 * solid_fraction * L0 * H0 * W / ds.particles.meanVolume()));
    dem::fillLattice(particles, ds.particles, Vec3(0, 0, 0), Vec3(L0, 1e9, W), target, rng);
  }
  DemSolver solver(ds.settings, std::move(particles));
  if (ds.setup == "incline") {
    // With walls.mesh the mesh is the incline (through the origin at incline.angle) instead of the plane.
    if (ds.mesh.empty()) solver.addPlane({"incline", Vec3::Zero(), incline_normal, true});
  } else {
    solver.addPlane({"floor", Vec3::Zero(), Vec3::UnitY(), true});
    solver.addPlane({"back", Vec3::Zero(), Vec3::UnitX(), true});
    if (ds.setup == "repose") {
      // A gate that can be lifted: a plate at x = L0, far taller than the column, moved up by the driver.
      const std::vector<coupling::Point2> plate{{L0, 0.0}, {L0, 50.0 * H0}};
      solver.addMesh({"gate", coupling::extrudeRing(plate, false, -W, 2.0 * W), true});
    } else {
      solver.addPlane({"gate", Vec3(L0, 0, 0), -Vec3::UnitX(), true});
    }
    if (ds.setup == "column_collapse" || ds.setup == "repose")
      solver.addPlane({"end", Vec3(ds.floor_length, 0, 0), -Vec3::UnitX(), true});
    if (ds.side_walls) {  // a channel's sides, with their own friction
      const dem::WallInteraction side{ds.side_wall_friction, ds.settings.wall_rolling_friction};
      solver.addPlane({"side_front", Vec3::Zero(), Vec3::UnitZ(), true, side});
      solver.addPlane({"side_back", Vec3(0, 0, W), -Vec3::UnitZ(), true, side});
    }
  }
  if (!ds.mesh.empty()) solver.addMesh({"mesh", readMeshFile(ds.mesh), true});
  return solver;
}

// The resolved scene as a checkpoint keeps it: a relative walls.mesh made absolute, so a restart
// finds the mesh wherever the checkpoint is.
std::string checkpointSceneYaml(const Scene& scene, const DemSetupSettings& ds) {
  if (ds.mesh.empty() || fs::path(std::get<std::string>(scene.value("walls.mesh"))).is_absolute())
    return scene.toYaml();
  std::string quoted = "\"";
  for (const char c : fs::absolute(ds.mesh).string()) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  quoted += '"';
  return Scene::parse(scene.toYaml(), "resolved scene", {"walls.mesh=" + quoted}).toYaml();
}

}  // namespace

RunOutcome runDemScene(const Scene& scene, const fs::path& dir, const RunSetup& setup) {
  const DemSetupSettings ds = demSetupSettingsFrom(scene, setup.scene_file);
  DemSolver solver = buildSolver(ds);
  const double L0 = ds.column_width, W = ds.slice_thickness;
  const Vec3 downhill = inclineDownhill(ds);
  dem::DemRunProgress progress;
  if (setup.dem_restart) {
    solver.restore(*setup.dem_restart);  // throws std::invalid_argument before anything is written
    progress = setup.dem_restart->progress;
    const std::vector<std::string> phases = ds.setup == "incline"   ? std::vector<std::string>{"incline", "done"}
                                            : ds.setup == "packing" ? std::vector<std::string>{"settle", "done"}
                                            : ds.setup == "repose"  ? std::vector<std::string>{"settle", "lift", "runout", "done"}
                                                                    : std::vector<std::string>{"settle", "runout", "done"};
    if (std::find(phases.begin(), phases.end(), progress.phase) == phases.end())
      throw std::invalid_argument("the checkpoint's phase '" + progress.phase + "' is not one of dem.setup '" +
                                  ds.setup + "'");
  } else {
    progress.phase = ds.setup == "incline" ? "incline" : "settle";
    progress.next_output = ds.output_interval;  // the first snapshot is the start itself
    if (ds.setup == "incline") progress.incline_start = solver.particles().position[0];
  }

  if (!setup.quiet)
    std::cerr << "landslide " << versionString() << ": DEM " << ds.setup << ", " << solver.particles().size()
              << (ds.particles.spheres ? " spheres" : " super-quadrics") << ", " << omp_get_max_threads()
              << " threads, dt = " << solver.timeStep() << " s"
              << (setup.dem_restart ? ", restarted at t = " + std::to_string(solver.time()) + " s in phase '" +
                                          progress.phase + "'"
                                    : "")
              << "\n";
  const std::string checkpoint_yaml = checkpointSceneYaml(scene, ds);
  if (fs::exists(dir)) clearPreviousDemRun(dir);
  fs::create_directories(dir);
  writeFileAtomically(dir / "scene.yaml", scene.toYaml());
  const VtuEncoding encoding = std::get<std::string>(scene.value("output.vtu_encoding")) == "appended_raw"
                                   ? VtuEncoding::AppendedRaw
                                   : VtuEncoding::InlineBase64;
  DemRecorder recorder(dir, ds, encoding, setup.quiet, checkpoint_yaml, progress);

  RunOutcome out;
  out.ok = true;
  std::string failure_status = "numerical_failure";
  nlohmann::json summary = {{"version", versionString()},
                            {"solver", "dem"},
                            {"setup", ds.setup},
                            {"scene_file", setup.scene_file},
                            {"scene", scene.toJson()},
                            {"threads", omp_get_max_threads()},
                            {"time_step_s", solver.timeStep()},
                            {"collision_time_s", solver.collisionTime()},
                            {"normal_stiffness_N_m", ds.settings.contact.normal_stiffness}};
  if (setup.dem_restart)
    summary["restarted_from"] = {{"file", setup.restart_file}, {"time_s", setup.dem_restart->time},
                                 {"phase", setup.dem_restart->progress.phase}};
  const auto wall0 = std::chrono::steady_clock::now();
  const std::uint64_t first_step = solver.stepCount();
  nlohmann::json phase_records = nlohmann::json::array();
  std::uint64_t particle_steps = 0;
  auto after_step = [&](const DemSolver& s) {
    particle_steps += s.particles().size();
    recorder.afterStep(s);
  };
  try {
    recorder.snapshot(solver);
    // The phases of the set-up, in order (pipeline/DemSetupPhases.hpp); a restart enters at the
    // checkpoint's phase.
    DemSetupRun run{ds, solver, progress, after_step, [&](const DemSolver& s) { recorder.snapshot(s); }};
    RunContext context{dir, scene, setup, {}, {}, false, true, "", std::nullopt, std::nullopt, std::nullopt, &run};
    runPhases(demSetupPhases(ds.setup), context,
              setup.dem_restart ? demSetupResumePhase(progress.phase) : std::string(), "landslide: DEM ");
    for (const auto& r : context.phases) phase_records.push_back(toJson(r));
    recorder.snapshot(solver);
  } catch (const NumericalFailure& e) {
    out.ok = false;
    out.error = e.what();
    // Never keep the corrupted state: the summary reports the last snapshot's, which checkpoint.h5 holds.
    if (recorder.lastGood()) {
      solver.restore(*recorder.lastGood());
      progress = recorder.lastGood()->progress;
      out.error += "; the last good state (t = " + std::to_string(solver.time()) +
                   " s) is the last snapshot and checkpoint.h5";
    }
  } catch (const std::runtime_error& e) {  // output could not be written (disk full, permissions)
    out.ok = false;
    out.error = e.what();
    failure_status = "output_failure";
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const auto& p = solver.particles();
  summary["status"] = out.ok ? "completed" : failure_status;
  summary["particles"] = {{"count", p.size()}, {"shape", ds.particles.spheres ? "sphere" : "superquadric"}};
  summary["steps"] = solver.stepCount() - first_step;
  summary["simulated_time_s"] = solver.time();
  summary["wall_time_s"] = wall;
  summary["particle_steps_per_second"] = wall > 0 ? particle_steps / wall : 0.0;
  summary["snapshots"] = recorder.count();
  summary["phases"] = phase_records;
  summary["checkpoint"] = (dir / "checkpoint.h5").string();
  if (ds.setup == "incline" && out.ok) {
    const double t = solver.time(), s = (p.position[0] - progress.incline_start).dot(downhill);
    const double g = ds.gravity, mu = ds.settings.wall_friction, th = ds.incline_angle_deg * M_PI / 180.0;
    const bool rolls = std::tan(th) < 3.5 * mu;
    summary["incline"] = {{"angle_deg", ds.incline_angle_deg},
                          {"travel_m", s},
                          {"time_s", t},
                          {"mean_acceleration_m_s2", 2.0 * s / (t * t)},
                          {"sphere_rolling_acceleration_m_s2", 5.0 / 7.0 * g * std::sin(th)},
                          {"sphere_sliding_acceleration_m_s2", g * (std::sin(th) - mu * std::cos(th))},
                          {"sphere_expected_regime", rolls ? "rolling" : "sliding"}};
  }
  if (ds.setup != "incline" && progress.phase != "settle")
    summary["settle"] = {{"rest_reached", progress.settle_rest_reached}, {"time_s", progress.settle_end_time}};
  if (ds.setup == "packing" && out.ok) {
    summary["packing"] = {{"bed_height_m", coupling::highestTop(p)}, {"solid_fraction", coupling::bedSolidFraction(p, L0, W)},
                          {"particles", p.size()}};
  }
  if (ds.setup == "column_collapse" && out.ok) {
    const coupling::DepositFront f = depositFront(p, ds.particles.diameter, ds.slice_thickness, ds.front_thickness);
    const double a = progress.initial_height / L0;
    summary["runout"] = columnRunout(f, ds);
    // A deposit at the end wall was stopped by it: its run-out is only a lower bound.
    const bool at_end = summary["runout"]["reached_end_wall"].get<bool>();
    summary["deposit"] = {{"final_height_m", coupling::highestTop(p)},
                          {"initial_height_m", progress.initial_height},
                          {"aspect_ratio", a},
                          {"detached_particles", f.detached}};
    const std::optional<double> laj = coupling::lajeunesseRunout(a);
    summary["references"] = {{"lube_2005_normalised_runout", coupling::lubeRunout(a)},
                             {"lajeunesse_2005_normalised_runout", laj ? nlohmann::json(*laj) : nlohmann::json(nullptr)}};
    summary["release"] = {{"time_s", progress.release_time},
                          {"rest_reached", progress.runout_rest_reached},
                          {"duration_s", solver.time() - progress.release_time}};
    if (at_end) {
      summary["warning"] = "the deposit reached the end wall at column.floor_length = " + std::to_string(ds.floor_length) +
                           " m: the run-out is only a lower bound; lengthen column.floor_length";
      std::cerr << "warning: " << summary["warning"].get<std::string>() << "\n";
    }
  }
  if (ds.setup == "repose" && out.ok && progress.phase == "done") {
    summary["repose"] = reposeMeasure(p, ds);
    if (summary["repose"].contains("warning"))
      std::cerr << "warning: " << summary["repose"]["warning"].get<std::string>() << "\n";
  }
  if (!out.ok) summary["error"] = out.error;
  try {
    recorder.writeHistory();
    writeFileAtomically(dir / "summary.json", summary.dump(2) + "\n");
  } catch (const std::exception& e) {
    if (out.ok) out.error = e.what();
    out.ok = false;
  }
  out.summary = std::move(summary);
  return out;
}

}  // namespace landslide::app
