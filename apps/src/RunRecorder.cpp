#include "RunRecorder.hpp"

#include <chrono>
#include <cstdio>
#include <sstream>

#include "AtomicFile.hpp"
#include "Commands.hpp"
#include "landslide/io/Checkpoint.hpp"

namespace landslide::app {

RunRecorder::RunRecorder(std::filesystem::path out_dir, ProgressReporter& progress, VtuEncoding encoding,
                         std::string scene_yaml)
    : dir_(std::move(out_dir)), progress_(progress), pvd_(dir_ / "sph.pvd"), encoding_(encoding),
      scene_yaml_(std::move(scene_yaml)) {
  std::filesystem::create_directories(dir_ / "sph");
}

void RunRecorder::snapshot(const SphSolver& solver) {
  if (solver.stepCount() == last_step_) return;
  last_step_ = solver.stepCount();
  const SnapshotInfo info{solver.time(), solver.smoothingLength(), solver.settings().discretisation.spacing,
                          solver.domain().dimension};
  if (!boundary_written_) {
    writeParticlesVtu(solver.particles(), ParticleSelection::Boundary, dir_ / "boundary.vtu", info, encoding_);
    boundary_written_ = true;
  }
  char name[64];
  std::snprintf(name, sizeof name, "sph_%06zu.vtu", snapshots_);
  writeParticlesVtu(solver.particles(), ParticleSelection::Soil, dir_ / "sph" / name, info, encoding_);
  pvd_.add(solver.time(), std::string("sph/") + name);
  ++snapshots_;
  writeHistory();
  // The checkpoint follows the snapshots, so a crash leaves the last good state beside the last VTU.
  writeCheckpoint(solver, dir_ / "checkpoint.h5");
}

void RunRecorder::writeCheckpoint(const SphSolver& solver, const std::filesystem::path& path) const {
  io::Checkpoint c;
  c.sph = solver.state();
  c.scene_yaml = scene_yaml_;
  c.software_version = versionString();
  io::writeCheckpoint(path, c);
}

void RunRecorder::stageCompleted(const SphSolver& solver, Stage s) {
  if (s == Stage::Gravity) writeCheckpoint(solver, dir_ / "checkpoint_gravity.h5");
}

void RunRecorder::history(const HistoryRecord& r) { records_.push_back(r); }

void RunRecorder::stageStarted(const SphSolver& solver, Stage s) {
  stage_starts_[toString(s)] = solver.time();
  stage_wall_starts_[toString(s)] = std::chrono::duration<double>(std::chrono::steady_clock::now() - created_).count();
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
