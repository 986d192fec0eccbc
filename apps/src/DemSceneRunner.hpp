#pragma once
// Runs a DEM scene (solver: dem) into an output directory: DIR/dem.pvd + DIR/dem/*.vtu,
// DIR/history.csv, DIR/summary.json (run-out and deposit for a column collapse).
#include <filesystem>

#include "SceneRunner.hpp"

namespace landslide::app {

// Checks what the scene keys cannot (the mesh file reads); throws SceneError before anything is written.
void preflightDemScene(const Scene& scene, const std::filesystem::path& scene_file);
RunOutcome runDemScene(const Scene& scene, const std::filesystem::path& dir, const RunSetup& setup);

}  // namespace landslide::app
