#pragma once
// Runs one resolved scene into an output directory: the solver, its recorder, checkpoints and
// summary.json. Shared by `run`, `critical-cohesion` and `factor-of-safety`.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <memory>
#include <optional>
#include <string>

#include "Scene.hpp"
#include "landslide/sph/ParticleSet.hpp"
#include "landslide/sph/SolverState.hpp"
#include "landslide/dem/DemState.hpp"
#include "landslide/io/Checkpoint.hpp"

namespace landslide::app {

struct RunSetup {
  std::string scene_file;               // reported in summary.json
  std::optional<SolverState> restart;   // continue from this state instead of starting at rest
  std::string restart_file;
  bool quiet = false;
  std::optional<dem::DemState> dem_restart;  // the same for a DEM scene
  // A landslide checkpoint written past the SPH phases: the phase to resume and its state.
  std::optional<io::PipelineCheckpoint> pipeline_restart;
};

struct RunOutcome {
  bool ok = false;            // false: numerical failure (the last good state is kept)
  std::string error;
  nlohmann::json summary;     // as written to DIR/summary.json
  // The SPH state at the end of the run, handed in process to the next phase of a pipeline.
  // With runout.method sph, the state at the failure decision (end_time) and, apart, at the end of
  // the run-out.
  std::shared_ptr<const ParticleSet> sph_particles;
  double smoothing_length = 0.0, spacing = 0.0, end_time = 0.0;
  std::shared_ptr<const ParticleSet> runout_particles;  // runout.method sph only
  double runout_end_time = 0.0;
  bool runout_at_rest = false;
  double runout_front_speed_max = 0.0, runout_front_speed_initial = 0.0;  // m/s, the DEM's front rule
};

// Runs any scene as its list of phases (pipeline/Phase.hpp) and writes summary.json with them: a DEM
// scene its set-up's phases, an SPH scene sph.gravity + sph.failure (or sph.dynamic), with the
// landslide's transition, run-out and deposit after them when runout.method says so.
// `dir` must have been checked (checkOutputDirectory); it is created. Throws std::invalid_argument when
// the restart state does not fit the scene's particles.
RunOutcome runScene(const Scene& scene, const std::filesystem::path& dir, const RunSetup& setup);
// The SPH solver's run of an SPH scene (its loading stages, and the run-out stage of runout.method sph),
// with its recorder, checkpoints and summary.json: what the SPH phase runs, and each trial of a
// strength search.
RunOutcome runSphScene(const Scene& scene, const std::filesystem::path& dir, const RunSetup& setup);

// Refuses an output directory that exists (unless forced) or cannot be created; touches nothing.
// Returns the problem, or an empty string.
std::string checkOutputDirectory(const std::filesystem::path& dir, bool force);
// checkOutputDirectory for a command: prints the problem and "nothing was written"; true when refused.
bool refuseOutputDirectory(const std::filesystem::path& dir, bool force);

// Reads a checkpoint (SPH or DEM) and resolves its scene with `sets` applied; throws SceneError or
// CheckpointError (also when `sets` turn the scene into one of the other solver).
struct RestartInput {
  Scene scene;
  std::optional<SolverState> state;
  std::optional<dem::DemState> dem_state;
  std::optional<io::PipelineCheckpoint> pipeline;
};
RestartInput loadRestart(const std::string& checkpoint, const std::vector<std::string>& sets);

}  // namespace landslide::app
