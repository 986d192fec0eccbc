#include "pipeline/DemRunoutPhase.hpp"

#include <omp.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "AtomicFile.hpp"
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
// The speed of the front: the mass-weighted mean speed of the leading 5% of the grains (by x). The
// position of the gap-rule front jumps when a grain joins or leaves the continuous mass, so its time
// derivative is no speed; the front material's own speed is what the paper quotes (Figure 6a).
double frontSpeed(const dem::DemParticles& p) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const std::size_t k = std::max<std::size_t>(1, p.size() / 20);
  std::partial_sort(order.begin(), order.begin() + k, order.end(),
                    [&](std::size_t a, std::size_t b) { return p.position[a].x() > p.position[b].x(); });
  double m = 0.0, mv = 0.0;
  for (std::size_t j = 0; j < k; ++j) m += p.mass[order[j]], mv += p.mass[order[j]] * p.velocity[order[j]].norm();
  return m > 0 ? mv / m : 0.0;
}
}  // namespace

PhaseRecord DemRunoutPhase::run(RunContext& c) {
  const auto wall0 = std::chrono::steady_clock::now();
  const TransitionArtifact& t = *c.transition;
  const Scene& scene = c.scene;
  const double t0 = t.failure_time;
  PhaseRecord r{"dem.runout", t0, t0, 0.0, t.fill.grains.size(), "completed"};

  dem::DemSettings st = landslideDemSettings(scene, grainShapes(scene), t.fill.solid_density);
  st.periodic_z = true;
  st.width = t.slice_thickness;
  const auto& prof = t.ground.profile;
  double ytop = -1e300, ybot = 1e300;
  for (const auto& q : prof) ytop = std::max(ytop, q.y), ybot = std::min(ybot, q.y);
  st.box_lower = Vec3(prof.front().x - 5.0, ybot - 5.0, -1e30);
  st.box_upper = Vec3(prof.back().x + 5.0, ytop + 4.0 * t.slope_height + 10.0, 1e30);
  dem::DemSolver solver(st, t.fill.grains);
  const double W = t.slice_thickness;
  solver.addMesh({"slip_plane_and_ground", coupling::extrudeRing(prof, false, -W, 2.0 * W), true});
  solver.addPlane({"back", Vec3(prof.front().x, 0, 0), Vec3::UnitX(), true});
  solver.addPlane({"end", Vec3(prof.back().x, 0, 0), -Vec3::UnitX(), true});

  fs::create_directories(c.dir / "dem");
  PvdCollection pvd(c.dir / "dem.pvd");
  const VtuEncoding encoding = std::get<std::string>(scene.value("output.vtu_encoding")) == "appended_raw"
                                   ? VtuEncoding::AppendedRaw
                                   : VtuEncoding::InlineBase64;
  RunoutArtifact a;
  std::size_t count = 0;
  auto snapshot = [&](const dem::DemSolver& s) {
    char name[32];
    std::snprintf(name, sizeof name, "%06zu.vtu", count++);
    writeDemParticlesVtu(s.particles(), c.dir / "dem" / name, t0 + s.time(), encoding);
    pvd.add(t0 + s.time(), std::string("dem/") + name);
  };
  const double d_mean = grainShapes(scene).meanEquivalentDiameter();
  const double out_dt = scene.number("runout.output_interval");
  const double hist_dt = 0.05;
  double next_out = out_dt, next_hist = 0.0;
  bool have_4s = false;
  std::ostringstream history;
  auto wall_last = std::chrono::steady_clock::now();
  const double max_time = scene.number("runout.max_time");
  double pair_contact_steps = 0.0, narrow_iterations = 0.0, rebuilds0 = double(solver.pairListRebuilds());
  auto after = [&](const dem::DemSolver& s) {
    pair_contact_steps += double(s.diagnostics().pair_contacts);
    narrow_iterations += double(s.diagnostics().narrow_phase_iterations);
    if (s.time() + 1e-12 >= next_hist) {
      const double fx = coupling::depositFront(s.particles(), 2.0 * d_mean).x;
      const double v = meanSpeed(s.particles());
      const double vf = frontSpeed(s.particles());
      a.front_speed_max = std::max(a.front_speed_max, vf);
      if (s.time() <= 1.0) a.front_speed_initial = std::max(a.front_speed_initial, vf);
      history << t0 + s.time() << "," << s.time() << "," << s.kineticEnergy() << "," << v << "," << fx << "," << vf
              << ","
              << s.diagnostics().pair_contacts << "," << s.diagnostics().wall_contacts << ","
              << s.diagnostics().max_overlap_ratio << "\n";
      if (!have_4s && s.time() >= 4.0) {
        have_4s = true;
        a.mean_speed_at_4s = v;
        a.figure_states.push_back({t0 + s.time(), s.particles()});
      }
      next_hist += hist_dt;
    }
    if (s.time() + 1e-12 >= next_out) {
      next_out += out_dt;
      snapshot(s);
    }
    const auto now = std::chrono::steady_clock::now();
    if (!c.setup.quiet && std::chrono::duration<double>(now - wall_last).count() > 5.0) {
      wall_last = now;
      const double el = std::chrono::duration<double>(now - wall0).count();
      std::cerr << "landslide: dem.runout t = " << t0 + s.time() << " s (" << s.time() << " s after failure), "
                << "mean speed " << meanSpeed(s.particles()) << " m/s, " << s.diagnostics().pair_contacts
                << " contacts, ETA <= " << el / std::max(1e-9, s.time()) * (max_time - s.time()) << " s\n";
    }
  };
  if (!c.setup.quiet)
    std::cerr << "landslide: dem.runout: " << solver.particles().size() << " super-quadric grains, "
              << omp_get_max_threads() << " threads, dt = " << solver.timeStep() << " s, k_n = "
              << st.contact.normal_stiffness << " N/m\n";
  try {
    snapshot(solver);
    a.figure_states.push_back({t0, solver.particles()});
    after(solver);
    a.at_rest = solver.runUntilRest(max_time, after);
    snapshot(solver);
  } catch (const NumericalFailure& e) {
    c.ok = false;
    c.error = std::string("dem.runout: ") + e.what();
    r.status = "numerical_failure";
  }
  writeFileAtomically(c.dir / "dem_history.csv",
                      "time_s,time_after_failure_s,kinetic_energy_J,mean_speed_m_s,front_m,front_speed_m_s,pair_contacts,"
                      "wall_contacts,max_overlap_ratio\n" + history.str());
  a.grains = solver.particles();
  a.figure_states.push_back({t0 + solver.time(), solver.particles()});
  a.duration = solver.time();
  r.end_time_s = t0 + solver.time();
  if (c.ok) r.status = a.at_rest ? "at_rest" : "time_limit";
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  c.summary["dem"] = {{"steps", solver.stepCount()},
                      {"time_step_s", solver.timeStep()},
                      {"normal_stiffness_N_m", st.contact.normal_stiffness},
                      {"particle_steps_per_second",
                       r.wall_time_s > 0 ? solver.stepCount() * double(solver.particles().size()) / r.wall_time_s : 0.0},
                      {"snapshots", count},
                      // Cost figures: contacts per grain, Newton iterations per pair contact, steps per
                      // rebuild of the candidate pairs (the Verlet skin).
                      {"contacts_per_grain", solver.stepCount() > 0 && solver.particles().size() > 0
                                                 ? 2.0 * pair_contact_steps / (double(solver.stepCount()) * double(solver.particles().size()))
                                                 : 0.0},
                      {"narrow_phase_iterations_per_contact", pair_contact_steps > 0 ? narrow_iterations / pair_contact_steps : 0.0},
                      {"steps_per_pair_list_rebuild",
                       double(solver.stepCount()) / std::max(1.0, double(solver.pairListRebuilds()) - rebuilds0)}};
  c.runout = std::move(a);
  return r;
}

}  // namespace landslide::app
