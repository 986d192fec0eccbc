#pragma once
// The laboratory DEM set-ups as phase lists on the landslide's machinery (Phase, RunContext, one loop):
//   incline:          dem.incline
//   packing:          dem.settle
//   column_collapse:  dem.settle -> dem.release -> dem.runout
//   repose:           dem.settle -> dem.release -> dem.lift -> dem.runout
// Each phase has one job on the one DEM solver of the run; the checkpoint's DemRunProgress::phase
// ("settle", "lift", "runout", "incline", "done") names the phase a restart enters.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "DemScene.hpp"
#include "pipeline/Phase.hpp"

namespace landslide::app {

// What the set-up phases share: the resolved scene, the solver, the run's progress (checkpointed with
// the state) and the recorder's hooks.
struct DemSetupRun {
  const DemSetupSettings& scene;
  dem::DemSolver& solver;
  dem::DemRunProgress& progress;
  std::function<void(const dem::DemSolver&)> after_step;  // history, snapshots, progress
  std::function<void(const dem::DemSolver&)> snapshot;    // a snapshot with its checkpoint
};

std::vector<std::unique_ptr<Phase>> demSetupPhases(const std::string& setup);
// The phase a restart enters for a checkpoint's progress phase ("none", which names no phase, once the
// run was done).
std::string demSetupResumePhase(const std::string& progress_phase);

// The grains fall from their lattice and settle under gravity until at rest or dem.settle_time.
class DemSettlePhase final : public Phase {
 public:
  std::string name() const override { return "dem.settle"; }
  PhaseRecord run(RunContext& c) override;
};

// The settled column is trimmed to column.height and released: the gate removed (column collapse)
// or set to rise (repose).
class DemReleasePhase final : public Phase {
 public:
  std::string name() const override { return "dem.release"; }
  PhaseRecord run(RunContext& c) override;
};

// The repose gate rises at its speed until its lower edge clears the column.
class DemGateLiftPhase final : public Phase {
 public:
  std::string name() const override { return "dem.lift"; }
  PhaseRecord run(RunContext& c) override;
};

// The released grains run out until at rest or time.end.
class DemSetupRunoutPhase final : public Phase {
 public:
  std::string name() const override { return "dem.runout"; }
  PhaseRecord run(RunContext& c) override;
};

// One grain rolls or slides down the incline for incline.length or until time.end.
class DemInclinePhase final : public Phase {
 public:
  std::string name() const override { return "dem.incline"; }
  PhaseRecord run(RunContext& c) override;
};

}  // namespace landslide::app
