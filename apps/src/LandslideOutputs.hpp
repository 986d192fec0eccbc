#pragma once
// What a landslide run writes beside the SPH and DEM snapshots: the transition's walls and region as
// VTK polydata, the paper's Figure 6 as DIR/landslide.png (matplotlib, from DIR/analysis/figure6.csv),
// and DIR/landslide.py, a ParaView script that opens the whole run on one time axis.
#include <filesystem>

#include "pipeline/Phase.hpp"

namespace landslide::app {

// The run-out ground (slip plane + stable ground + floor) extruded across the slice, as triangles.
void writeWallsVtp(const coupling::RunoutGround& ground, double slice, const std::filesystem::path& path);
// The mobilised region (its outline across the slice) and the slip surface line.
void writeRegionVtp(const coupling::Polygon2& region, const coupling::SlipSurface& slip, double slice,
                    const std::filesystem::path& path);
// figure6.csv, plot_landslide.py and landslide.png; returns false (with a warning) when no plot was made.
bool writeLandslideFigure(const RunContext& context);
void writeParaviewScript(const RunContext& context);

}  // namespace landslide::app
