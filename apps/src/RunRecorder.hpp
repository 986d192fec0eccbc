#pragma once
// Writes a run's results as it goes: DIR/sph.pvd + DIR/sph/*.vtu, DIR/boundary.vtu, DIR/history.csv.
#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ProgressReporter.hpp"
#include "VtuWriter.hpp"
#include "landslide/sph/SphSolver.hpp"

namespace landslide::app {

class RunRecorder final : public SolverObserver {
 public:
  RunRecorder(std::filesystem::path out_dir, ProgressReporter& progress, VtuEncoding encoding,
              std::string scene_yaml);

  void snapshot(const SphSolver& solver) override;
  void history(const HistoryRecord& r) override;
  void stageStarted(const SphSolver& solver, Stage s) override;
  // The gravity stage's end state goes to DIR/checkpoint_gravity.h5, the start of every failure analysis.
  void stageCompleted(const SphSolver& solver, Stage s) override;
  void progress(const ProgressInfo& info) override { progress_.report(info); }

  void writeHistory() const;
  const std::vector<HistoryRecord>& records() const { return records_; }
  const std::map<std::string, double>& stageStartTimes() const { return stage_starts_; }
  // Wall-clock seconds since this recorder was made when each stage started (per-phase wall times).
  const std::map<std::string, double>& stageWallStarts() const { return stage_wall_starts_; }
  std::size_t snapshotCount() const { return snapshots_; }

 private:
  std::filesystem::path dir_;
  ProgressReporter& progress_;
  PvdCollection pvd_;
  std::vector<HistoryRecord> records_;
  std::map<std::string, double> stage_starts_, stage_wall_starts_;
  std::chrono::steady_clock::time_point created_ = std::chrono::steady_clock::now();
  std::size_t snapshots_ = 0;
  std::size_t last_step_ = static_cast<std::size_t>(-1);
  bool boundary_written_ = false;
  VtuEncoding encoding_;
  std::string scene_yaml_;
  void writeCheckpoint(const SphSolver& solver, const std::filesystem::path& path) const;
};

}  // namespace landslide::app
