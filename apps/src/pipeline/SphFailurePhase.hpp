#pragma once
// The SPH phases: damped gravity loading to equilibrium with a large cohesion (sph.gravity), then the
// physical cohesion, undamped, to the failure decision (sph.failure). One SphSolver run does both
// (its two stages); this phase reports them as the two phases they are and hands the live particles on.
#include "pipeline/Phase.hpp"

namespace landslide::app {

class SphFailurePhase final : public Phase {
 public:
  std::string name() const override { return "sph.failure"; }
  PhaseRecord run(RunContext& context) override;
};

}  // namespace landslide::app
