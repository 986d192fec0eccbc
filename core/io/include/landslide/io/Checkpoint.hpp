#pragma once
// HDF5 checkpoints of a solver state, with the resolved scene that produced it.
// Kept apart from the physics: the core knows SolverState, only this part knows HDF5.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "landslide/sph/SolverState.hpp"
#include "landslide/dem/DemState.hpp"

namespace landslide::io {

inline constexpr int kCheckpointFormatVersion = 1;
inline constexpr const char* kDemCheckpointFormatName = "landslide-dem-checkpoint";

// A run of phases (the landslide) past its SPH phases: the phase to resume, what the phases before it
// recorded, and that phase's DEM state. Written into the same file as the SPH state at the end of the
// SPH phases, so that one checkpoint spans all phases.
struct PipelineCheckpoint {
  std::string phase;   // the phase to resume, e.g. "dem.runout"
  std::string record;  // the phases' record so far, as the application wrote it (JSON text)
  dem::DemState dem;   // the DEM state of that phase, contact histories included
  std::vector<dem::DemState> kept;  // grain sets the phase keeps for its outputs (particles only)
};

struct Checkpoint {
  SolverState state;  // the SPH state (at the last SPH snapshot; for a pipeline, at the end of its SPH phases)
  std::optional<PipelineCheckpoint> pipeline;
  std::string scene_yaml;        // the resolved scene of the run that wrote it
  std::string software_version;  // landslide version that wrote it
  int format_version = kCheckpointFormatVersion;
};

// A file that is missing, not HDF5, truncated, of another format version, or lacks a field.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes atomically (temporary file, then rename): an existing checkpoint is replaced only by a
// complete one.
void writeCheckpoint(const std::filesystem::path& path, const Checkpoint& c);
Checkpoint readCheckpoint(const std::filesystem::path& path);

// Which solver wrote a checkpoint (SPH: this file's Checkpoint; DEM: DemCheckpoint.hpp); throws
// CheckpointError for anything that is not a landslide checkpoint.
enum class CheckpointKind { Sph, Dem };
CheckpointKind checkpointKind(const std::filesystem::path& path);

}  // namespace landslide::io
