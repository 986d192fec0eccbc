#pragma once
// Linear spring-dashpot: F = k d + 2 zeta sqrt(k m*) d', zeta calibrated to the restitution
// coefficient of the clamped law (ContactCalibration).
#include <algorithm>
#include <cmath>

#include "landslide/dem/NormalContactLaw.hpp"

namespace landslide::dem {

class LinearSpringDashpotLaw final : public NormalContactLaw {
 public:
  explicit LinearSpringDashpotLaw(const ContactParameters& c);
  std::string name() const override { return "linear"; }
  double force(double overlap, double overlap_rate, const PairProperties& p) const override;
  double stiffness(double, const PairProperties&) const override { return k_; }
  double elasticEnergy(double overlap, const PairProperties&) const override { return 0.5 * k_ * overlap * overlap; }
  // The three at once, inline for the DEM pair loop (ContactModel::withLaws); the same values.
  NormalResponse respond(double overlap, double overlap_rate, const PairProperties& p) const override {
    return {force(overlap, overlap_rate, p), stiffness(overlap, p), elasticEnergy(overlap, p), -1.0};
  }
  double collisionTime(const PairProperties& p, double impact_speed) const override;
  // An explicit dashpot is stable only while dt c / m* stays small: with restitution below 0.3 (the
  // clamped law's zeta 0.50 at e = 0.3, 1.24 at e = 0.1) a bed at the scene's step of 0.1 t_c never came
  // to rest (it boiled at ~5 mm/s). Beds settled with zeta dt/t_c up to 0.05-0.06 and boiled from 0.07
  // (e = 0.05-0.3, measured): dt <= 0.05 t_c / zeta.
  double largestStepFraction() const override {
    return zeta_ > 0.0 ? 0.05 / zeta_ : NormalContactLaw::largestStepFraction();
  }
  double dampingRatio() const { return zeta_; }

 private:
  double k_, zeta_;
};

inline double LinearSpringDashpotLaw::force(double d, double rate, const PairProperties& p) const {
  return std::max(0.0, k_ * d + 2.0 * zeta_ * std::sqrt(k_ * p.effective_mass) * rate);
}

}  // namespace landslide::dem
