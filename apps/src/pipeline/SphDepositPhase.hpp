#pragma once
// The deposit of an SPH run-out (runout.method sph): the soil that was above the slip surface at the
// failure decision, where it came to rest, measured by the same core/coupling DepositMeasures as the
// DEM grains (each particle spanning its spacing), so that the two run-outs compare with `landslide
// compare`; DIR/analysis/deposit_profile.csv and deposit.json as the DEM deposit writes them.
#include "pipeline/Phase.hpp"

namespace landslide::app {

class SphDepositPhase final : public Phase {
 public:
  std::string name() const override { return "deposit"; }
  PhaseRecord run(RunContext& context) override;
};

}  // namespace landslide::app
