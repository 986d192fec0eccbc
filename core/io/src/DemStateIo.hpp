#pragma once
// A DEM state (grains, contact histories, clock, walls, driver progress) as datasets under one HDF5
// location: a group of a checkpoint, or the root of the DEM runs' earlier own format (private to
// landslide_io).
#include <hdf5.h>

#include <filesystem>

#include "landslide/dem/DemState.hpp"

namespace landslide::io::detail {

void writeDemState(hid_t loc, const dem::DemState& state);
dem::DemState readDemState(hid_t loc, const std::filesystem::path& path);

}  // namespace landslide::io::detail
