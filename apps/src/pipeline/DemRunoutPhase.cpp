#include "pipeline/DemRunoutPhase.hpp"

#include <omp.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "AtomicFile.hpp"
#include "Commands.hpp"
#include "landslide/io/Checkpoint.hpp"
#include "DemVtuWriter.hpp"
#include "landslide/coupling/GrainFill.hpp"
#include "pipeline/TransitionPhase.hpp"

namespace fs = std::filesystem;

namespace landslide::app {

namespace {
double meanSpeed(const dem::DemParticles& p) {
  double m = 0.0, mv = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) m += p.mass[i], mv += p.mass[i] * p.velocity[i].norm();
  return m > 0 ? mv / m : 0.0;
}
// The front material's speed (core/coupling's rule) over the leading 5% of the grains.
double frontSpeed(const dem::DemParticles& p) {
  return coupling::frontMaterialSpeed(p.position, p.velocity, p.mass, p.size(), p.size() / 20);
}

double resumeTime(const io::PipelineCheckpoint* resume) { return resume ? resume->dem.time : 0.0; }

// What the run-out has counted so far, kept in the landslide checkpoint with the DEM state so that a
// restart goes on exactly where the run was.
struct RunoutCounters {
  std::size_t snapshots = 0;
  double next_output = 0.0, next_history = 0.0;
  bool have_4s = false;
  std::string history;  // dem_history.csv rows so far
  double front_speed_max = 0.0, front_speed_initial = 0.0, mean_speed_at_4s = 0.0;
  double pair_contact_steps = 0.0, narrow_iterations = 0.0, pair_list_rebuilds = 0.0;

  nlohmann::json toJson() const {
    return {{"snapshots", snapshots},           {"next_output", next_output},
            {"next_history", next_history},     {"have_4s", have_4s},
            {"history", history},               {"front_speed_max", front_speed_max},
            {"front_speed_initial", front_speed_initial}, {"mean_speed_at_4s", mean_speed_at_4s},
            {"pair_contact_steps", pair_contact_steps},   {"narrow_iterations", narrow_iterations},
            {"pair_list_rebuilds", pair_list_rebuilds}};
  }
  static RunoutCounters fromJson(const nlohmann::json& j) {
    RunoutCounters k;
    k.snapshots = j.at("snapshots").get<std::size_t>();
    k.next_output = j.at("next_output").get<double>();
    k.next_history = j.at("next_history").get<double>();
    k.have_4s = j.at("have_4s").get<bool>();
    k.history = j.at("history").get<std::string>();
    k.front_speed_max = j.at("front_speed_max").get<double>();
    k.front_speed_initial = j.at("front_speed_initial").get<double>();
    k.mean_speed_at_4s = j.at("mean_speed_at_4s").get<double>();
    k.pair_contact_steps = j.at("pair_contact_steps").get<double>();
    k.narrow_iterations = j.at("narrow_iterations").get<double>();
    k.pair_list_rebuilds = j.at("pair_list_rebuilds").get<double>();
    return k;
  }
};

dem::DemState keptState(double time, double time_step, const dem::DemParticles& p) {
  dem::DemState s;
  s.time = time;
  s.time_step = time_step;
  dem::storeParticles(p, s);
  return s;
}

}  // namespace

PhaseRecord DemRunoutPhase::run(RunContext& c) {
  const auto wall0 = std::chrono::steady_clock::now();
  const TransitionArtifact& t = *c.transition;
  const Scene& scene = c.scene;
  const double t0 = t.failure_time;
  // A restart in this phase: the checkpoint's grains, contacts, clock and counters.
  const io::PipelineCheckpoint* resume =
      c.setup.pipeline_restart && c.setup.pipeline_restart->phase == name() ? &*c.setup.pipeline_restart : nullptr;
  RunoutCounters k;
  RunoutArtifact a;
  if (resume) {
    const nlohmann::json record = nlohmann::json::parse(resume->record);
    k = RunoutCounters::fromJson(record.at("runout"));
    for (const auto& s : resume->kept) a.figure_states.push_back({s.time, dem::particlesOf(s)});
  }
  PhaseRecord r{"dem.runout", t0, t0, 0.0, resume ? resume->dem.position.size() : t.fill.grains.size(), "completed"};

  dem::DemSettings st = landslideDemSettings(c.grainScene(), grainShapes(scene), t.fill.solid_density);
  st.periodic_z = true;
  st.width = t.slice_thickness;
  st.rest_peak_kinetic_energy_fraction = scene.number("dem.rest_kinetic_energy_fraction");
  const auto& prof = t.ground.profile;
  double ytop = -1e300, ybot = 1e300;
  for (const auto& q : prof) ytop = std::max(ytop, q.y), ybot = std::min(ybot, q.y);
  st.box_lower = Vec3(prof.front().x - 5.0, ybot - 5.0, -1e30);
  st.box_upper = Vec3(prof.back().x + 5.0, ytop + 4.0 * t.slope_height + 10.0, 1e30);
  // Built on the grains it starts from (the time step comes from their masses, which a run keeps).
  dem::DemSolver solver(st, resume ? dem::particlesOf(resume->dem) : t.fill.grains);
  const double W = t.slice_thickness;
  // One mesh for the slip plane and the ground (its edge contacts counted once across the lower exit),
  // each part with its grain-wall friction: the failed slip plane's differs from the intact ground's.
  dem::MeshWall ground{"slip_plane_and_ground", coupling::extrudeRing(prof, false, -W, 2.0 * W), true};
  const dem::WallInteraction on_slip{scene.number("contact.slip_surface_friction"), st.wall_rolling_friction},
      on_ground{st.wall_friction, st.wall_rolling_friction};
  for (const dem::Triangle& tri : ground.mesh.triangles()) {
    const double x = (tri.v0.x() + tri.v1.x() + tri.v2.x()) / 3.0;
    ground.triangle_interaction.push_back(x > t.ground.upper_exit_x && x < t.ground.lower_exit_x ? on_slip : on_ground);
  }
  solver.addMesh(std::move(ground));
  solver.addPlane({"back", Vec3(prof.front().x, 0, 0), Vec3::UnitX(), true});
  solver.addPlane({"end", Vec3(prof.back().x, 0, 0), -Vec3::UnitX(), true});
  if (resume) solver.restore(resume->dem);
  const std::uint64_t first_step = solver.stepCount();
  const double rebuilds0 = double(solver.pairListRebuilds());

  // The one checkpoint of the run: the SPH state at the end of the SPH phases (the file the SPH phase
  // left, or the state this restart read), with this phase's DEM state and counters beside it.
  std::optional<io::Checkpoint> checkpoint;
  try {
    if (resume) {
      checkpoint.emplace();
      checkpoint->sph = *c.setup.restart;
    } else {
      checkpoint = io::readCheckpoint(c.dir / "checkpoint.h5");
    }
    checkpoint->scene_yaml = scene.toYaml();
    checkpoint->software_version = versionString();
  } catch (const io::CheckpointError& e) {
    std::cerr << "warning: dem.runout: no SPH checkpoint to extend (" << e.what()
              << "); the DEM phase writes no checkpoint\n";
    checkpoint.reset();
  }
  const nlohmann::json record_base = pipelineRecord(c);
  auto writeCheckpoint = [&](const dem::DemSolver& s, const RunoutCounters& counters) {
    if (!checkpoint) return;
    io::PipelineCheckpoint p;
    p.phase = name();
    nlohmann::json record = record_base;
    record["runout"] = counters.toJson();
    p.record = record.dump();
    p.dem = s.state();
    for (const auto& [time, g] : a.figure_states) p.kept.push_back(keptState(time, s.timeStep(), g));
    checkpoint->pipeline = std::move(p);
    io::writeCheckpoint(c.dir / "checkpoint.h5", *checkpoint);
  };

  fs::create_directories(c.dir / "dem");
  PvdCollection pvd(c.dir / "dem.pvd");
  const VtuEncoding encoding = std::get<std::string>(scene.value("output.vtu_encoding")) == "appended_raw"
                                   ? VtuEncoding::AppendedRaw
                                   : VtuEncoding::InlineBase64;
  const double d_mean = grainShapes(scene).meanEquivalentDiameter();
  auto snapshot = [&](const dem::DemSolver& s) {
    char name[32];
    std::snprintf(name, sizeof name, "%06zu.vtu", k.snapshots++);
    writeDemParticlesVtu(s.particles(), c.dir / "dem" / name, t0 + s.time(), encoding, W, d_mean);
    pvd.add(t0 + s.time(), std::string("dem/") + name);
  };
  const double out_dt = scene.number("runout.output_interval");
  const double hist_dt = 0.05;
  if (!resume) k.next_output = out_dt;
  std::ostringstream history;
  history << k.history;
  // The counters as a checkpoint holds them: with the history so far and this run's rebuilds added.
  auto countersNow = [&](const dem::DemSolver& s) {
    RunoutCounters now = k;
    now.history = history.str();
    now.pair_list_rebuilds += double(s.pairListRebuilds()) - rebuilds0;
    return now;
  };
  auto wall_last = std::chrono::steady_clock::now();
  const double max_time = scene.number("runout.max_time");
  const double front_thickness = scene.number("runout.front_thickness");
  auto after = [&](const dem::DemSolver& s) {
    k.pair_contact_steps += double(s.diagnostics().pair_contacts);
    k.narrow_iterations += double(s.diagnostics().narrow_phase_iterations);
    if (s.time() + 1e-12 >= k.next_history) {
      const double fx = coupling::depositFront(s.particles(), d_mean, W, front_thickness).x;
      const double v = meanSpeed(s.particles());
      const double vf = frontSpeed(s.particles());
      k.front_speed_max = std::max(k.front_speed_max, vf);
      if (s.time() <= 1.0) k.front_speed_initial = std::max(k.front_speed_initial, vf);
      history << t0 + s.time() << "," << s.time() << "," << s.kineticEnergy() << "," << v << "," << fx << "," << vf
              << ","
              << s.diagnostics().pair_contacts << "," << s.diagnostics().wall_contacts << ","
              << s.diagnostics().max_overlap_ratio << "\n";
      if (!k.have_4s && s.time() >= 4.0) {
        k.have_4s = true;
        k.mean_speed_at_4s = v;
        a.figure_states.push_back({t0 + s.time(), s.particles()});
      }
      k.next_history += hist_dt;
    }
    if (s.time() + 1e-12 >= k.next_output) {
      k.next_output += out_dt;
      snapshot(s);
      // The checkpoint follows the snapshot, as in the SPH phases: a crash leaves the last good state.
      writeCheckpoint(s, countersNow(s));
    }
    const auto now = std::chrono::steady_clock::now();
    if (!c.setup.quiet && std::chrono::duration<double>(now - wall_last).count() > 5.0) {
      wall_last = now;
      const double el = std::chrono::duration<double>(now - wall0).count();
      const double done = std::max(1e-9, s.time() - resumeTime(resume));
      std::cerr << "landslide: dem.runout t = " << t0 + s.time() << " s (" << s.time() << " s after failure), "
                << "mean speed " << meanSpeed(s.particles()) << " m/s, " << s.diagnostics().pair_contacts
                << " contacts, ETA <= " << el / done * (max_time - s.time()) << " s\n";
    }
  };
  if (!c.setup.quiet)
    std::cerr << "landslide: dem.runout: " << solver.particles().size() << " super-quadric grains, "
              << omp_get_max_threads() << " threads, dt = " << solver.timeStep() << " s, k_n = "
              << st.contact.normal_stiffness << " N/m"
              << (resume ? ", restarted at " + std::to_string(solver.time()) + " s after failure" : std::string())
              << "\n";
  try {
    if (resume) {
      a.at_rest = solver.continueUntilRest(max_time, after);
    } else {
      snapshot(solver);
      a.figure_states.push_back({t0, solver.particles()});
      after(solver);
      a.at_rest = solver.runUntilRest(max_time, after);
    }
    // The last state as a snapshot and the checkpoint. The counters written are those before this
    // extra snapshot, so that a run continued from here (a later runout.max_time) numbers its
    // snapshots as the unbroken run does.
    const RunoutCounters last = countersNow(solver);
    snapshot(solver);
    writeCheckpoint(solver, last);
  } catch (const NumericalFailure& e) {
    c.ok = false;
    c.error = std::string("dem.runout: ") + e.what();
    r.status = "numerical_failure";
  }
  writeFileAtomically(c.dir / "dem_history.csv",
                      "time_s,time_after_failure_s,kinetic_energy_J,mean_speed_m_s,front_m,front_speed_m_s,pair_contacts,"
                      "wall_contacts,max_overlap_ratio\n" + history.str());
  a.front_speed_max = k.front_speed_max;
  a.front_speed_initial = k.front_speed_initial;
  a.mean_speed_at_4s = k.mean_speed_at_4s;
  a.grains = solver.particles();
  a.figure_states.push_back({t0 + solver.time(), solver.particles()});
  a.duration = solver.time();
  r.end_time_s = t0 + solver.time();
  if (c.ok) r.status = a.at_rest ? "at_rest" : "time_limit";
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double steps = double(solver.stepCount() - first_step);
  const double all_steps = double(solver.stepCount());
  const double rebuilds = k.pair_list_rebuilds + double(solver.pairListRebuilds()) - rebuilds0;
  c.summary["dem"] = {{"steps", solver.stepCount()},
                      {"time_step_s", solver.timeStep()},
                      {"normal_stiffness_N_m", st.contact.normal_stiffness},
                      // The grain-grain coefficients the run-out ran with (transition.calibrate's, where set).
                      {"grain_friction", st.contact.friction},
                      {"grain_rolling_friction", st.contact.rolling_friction},
                      {"particle_steps_per_second",
                       r.wall_time_s > 0 ? steps * double(solver.particles().size()) / r.wall_time_s : 0.0},
                      {"snapshots", k.snapshots},
                      // Cost figures: contacts per grain, Newton iterations per pair contact, steps per
                      // rebuild of the candidate pairs (the Verlet skin).
                      {"contacts_per_grain", all_steps > 0 && solver.particles().size() > 0
                                                 ? 2.0 * k.pair_contact_steps / (all_steps * double(solver.particles().size()))
                                                 : 0.0},
                      {"narrow_phase_iterations_per_contact", k.pair_contact_steps > 0 ? k.narrow_iterations / k.pair_contact_steps : 0.0},
                      {"steps_per_pair_list_rebuild", all_steps / std::max(1.0, rebuilds)}};
  if (resume)
    c.summary["restarted_from"] = {{"file", c.setup.restart_file}, {"time_s", t0 + resume->dem.time}, {"phase", name()}};
  c.runout = std::move(a);
  return r;
}

}  // namespace landslide::app
