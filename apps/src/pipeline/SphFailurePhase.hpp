#pragma once
// The SPH phases: damped gravity loading to equilibrium with a large cohesion (sph.gravity), then the
// physical cohesion, undamped, to the failure decision (sph.failure). One SphSolver run does both
// (its two stages); this phase reports them as the two phases they are and hands the live particles on.
// The same phase runs the other loading modes of a plain SPH run: stage 1 alone (loading.mode gravity:
// sph.gravity) and single-stage loading to rest or to time.end (loading.mode dynamic: sph.dynamic).
#include <string>

#include "pipeline/Phase.hpp"

namespace landslide::app {

class SphFailurePhase final : public Phase {
 public:
  explicit SphFailurePhase(std::string loading_mode = "two_stage") : mode_(std::move(loading_mode)) {}
  std::string name() const override {
    return mode_ == "dynamic" ? "sph.dynamic" : mode_ == "gravity" ? "sph.gravity" : "sph.failure";
  }
  PhaseRecord run(RunContext& context) override;

 private:
  std::string mode_;
};

}  // namespace landslide::app
