#pragma once
// The whole landslide in one run: the phases a scene needs, in order, over one RunContext.
#include <filesystem>
#include <memory>
#include <vector>

#include "pipeline/Phase.hpp"

namespace landslide::app {

bool isLandslideScene(const Scene& scene);  // solver sph with runout.method dem or sph
// sph.gravity + sph.failure, then (only for a failed slope) transition, dem.runout, deposit.
// The phases of a landslide with runout.method `runout_method` (dem or sph).
std::vector<std::unique_ptr<Phase>> landslidePhases(const std::string& runout_method);
// Runs the phases into `dir` (checked by the caller) and writes summary.json with every phase.
RunOutcome runLandslide(const Scene& scene, const std::filesystem::path& dir, const RunSetup& setup);

}  // namespace landslide::app
