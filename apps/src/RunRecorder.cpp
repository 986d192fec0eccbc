#include "RunRecorder.hpp"

#include <cstdio>
#include <sstream>

#include "AtomicFile.hpp"

namespace landslide::app {

RunRecorder::RunRecorder(std::filesystem::path out_dir, ProgressReporter& progress, VtuEncoding encoding)
    : dir_(std::move(out_dir)), progress_(progress), pvd_(dir_ / "sph.pvd"), encoding_(encoding) {
  std::filesystem::create_directories(dir_ / "sph");
}

void RunRecorder::snapshot(const SphSolver& solver) {
  if (solver.stepCount() == last_step_) return;
  last_step_ = solver.stepCount();
  if (!boundary_written_) {
    writeParticlesVtu(solver.particles(), ParticleSelection::Boundary, dir_ / "boundary.vtu", encoding_);
    boundary_written_ = true;
  }
  char name[64];
  std::snprintf(name, sizeof name, "sph_%06zu.vtu", snapshots_);
  writeParticlesVtu(solver.particles(), ParticleSelection::Soil, dir_ / "sph" / name, encoding_);
  pvd_.add(solver.time(), std::string("sph/") + name);
  ++snapshots_;
  writeHistory();
}

void RunRecorder::history(const HistoryRecord& r) { records_.push_back(r); }

void RunRecorder::stageStarted(const SphSolver& solver, Stage s) {
  stage_starts_[toString(s)] = solver.time();
  progress_.message("landslide: stage '" + toString(s) + "' starts at t = " + std::to_string(solver.time()) + " s");
}

void RunRecorder::writeHistory() const {
  std::ostringstream csv;
  csv << "time_s,stage,mean_displacement_m,stage_displacement_m,normalised_displacement,mean_speed_m_s,"
         "max_speed_m_s,mean_acceleration_m_s2,kinetic_energy_j,max_plastic_strain,dt_s\n";
  csv.precision(9);
  for (const auto& r : records_)
    csv << r.time << ',' << toString(r.stage) << ',' << r.mean_displacement << ',' << r.stage_displacement << ','
        << r.normalised_displacement << ',' << r.mean_speed << ',' << r.max_speed << ',' << r.mean_acceleration
        << ',' << r.kinetic_energy << ',' << r.max_plastic_strain << ',' << r.dt << '\n';
  writeFileAtomically(dir_ / "history.csv", csv.str());
}

}  // namespace landslide::app
