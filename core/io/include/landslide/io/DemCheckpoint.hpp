#pragma once
// HDF5 checkpoints of a DEM run (grains, contact histories, clock, walls, the run's phase), with the
// resolved scene that produced it. A format of its own ("landslide-dem-checkpoint"), beside the SPH
// checkpoint of Checkpoint.hpp, whose errors it shares.
#include <filesystem>
#include <string>

#include "landslide/dem/DemState.hpp"
#include "landslide/io/Checkpoint.hpp"

namespace landslide::io {

inline constexpr int kDemCheckpointFormatVersion = 1;

struct DemCheckpoint {
  dem::DemState state;
  std::string scene_yaml;
  std::string software_version;
  int format_version = kDemCheckpointFormatVersion;
};

// Written atomically, as the SPH checkpoint.
void writeDemCheckpoint(const std::filesystem::path& path, const DemCheckpoint& c);
DemCheckpoint readDemCheckpoint(const std::filesystem::path& path);

}  // namespace landslide::io
