#pragma once
// The deposit (method step 6's result): run-out distance, front speed, travel angle, time to rest,
// thickness profile, volume and the fraction left on the failed slip plane, from core/coupling's
// DepositMeasures on the DEM grains at rest; DIR/analysis/deposit_profile.csv for `landslide compare`.
#include "pipeline/Phase.hpp"

namespace landslide::app {

class DepositPhase final : public Phase {
 public:
  std::string name() const override { return "deposit"; }
  PhaseRecord run(RunContext& context) override;
};

// The deposit's figures into summary.json (`runout` with `runout_extra` added, `deposit`) and
// DIR/analysis/deposit_profile.csv + deposit.json, for the DEM and the SPH run-out alike.
void recordDeposit(RunContext& c, const coupling::DepositMeasures& m, const nlohmann::json& runout_extra);

}  // namespace landslide::app
