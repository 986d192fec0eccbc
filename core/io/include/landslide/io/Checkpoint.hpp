#pragma once
// The one HDF5 checkpoint format of every run ("landslide-checkpoint"): an SPH state, a phase's DEM
// state, or both (the landslide past its SPH phases), with the resolved scene that produced it.
// Kept apart from the physics: the core knows SolverState and DemState, only this part knows HDF5.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "landslide/sph/SolverState.hpp"
#include "landslide/dem/DemState.hpp"

namespace landslide::io {

// Version 2: the SPH state became optional (a DEM run writes only its phase). Version 1 files (SPH
// runs and landslides) read as before, and so do the DEM runs' earlier files of their own format
// "landslide-dem-checkpoint" (format version 1).
inline constexpr int kCheckpointFormatVersion = 2;

// A run inside a phase that has a DEM state: the landslide past its SPH phases, or a DEM set-up.
// The phase to resume, what the phases before it recorded, and that phase's DEM state.
struct PipelineCheckpoint {
  std::string phase;   // the phase to resume, e.g. "dem.runout" (a DEM set-up: its driver's phase)
  std::string record;  // the phases' record so far, as the application wrote it (JSON text; may be empty)
  dem::DemState dem;   // the DEM state of that phase, contact histories included
  std::vector<dem::DemState> kept;  // grain sets the phase keeps for its outputs (particles only)
};

struct Checkpoint {
  // The SPH state (at the last SPH snapshot; for a landslide past its SPH phases, at their end);
  // absent for a DEM run.
  std::optional<SolverState> sph;
  std::optional<PipelineCheckpoint> pipeline;  // at least one of the two is present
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

}  // namespace landslide::io
