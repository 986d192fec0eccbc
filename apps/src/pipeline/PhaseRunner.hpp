#pragma once
// The one loop over a run's phases, for the landslide and the DEM set-ups alike.
#include <memory>
#include <string>
#include <vector>

#include "pipeline/Phase.hpp"

namespace landslide::app {

// Runs `phases` in order, from the one named `resume_at` (empty: from the first; a name that is none
// of them: none), until a phase finishes the run or fails; each phase's record goes to context.phases.
// `tell` (when not quiet) names each phase as it starts.
void runPhases(const std::vector<std::unique_ptr<Phase>>& phases, RunContext& context, std::string resume_at,
               const std::string& tell);

}  // namespace landslide::app
