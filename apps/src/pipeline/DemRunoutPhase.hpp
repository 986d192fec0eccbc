#pragma once
// The DEM run-out (method step 6): the grains of the transition, non-cohesive, slide down the failed
// slip plane under gravity until they come to rest (or runout.max_time). Snapshots go to DIR/dem.pvd on
// the run's one time axis (DEM times continue from the failure time); the front is tracked for its speed.
#include "pipeline/Phase.hpp"

namespace landslide::app {

class DemRunoutPhase final : public Phase {
 public:
  std::string name() const override { return "dem.runout"; }
  PhaseRecord run(RunContext& context) override;
};

}  // namespace landslide::app
