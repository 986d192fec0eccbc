#pragma once
// Hertz: F = K d^(3/2) + c sqrt(K m*) d^(1/4) d', K = 4/3 E* sqrt(R*) (Tsuji-type damping, so the
// restitution coefficient does not depend on the impact speed; c calibrated by ContactCalibration).
#include "landslide/dem/NormalContactLaw.hpp"

namespace landslide::dem {

class HertzLaw final : public NormalContactLaw {
 public:
  explicit HertzLaw(const ContactParameters& c);
  std::string name() const override { return "hertz"; }
  double force(double overlap, double overlap_rate, const PairProperties& p) const override;
  double stiffness(double overlap, const PairProperties& p) const override;
  double elasticEnergy(double overlap, const PairProperties& p) const override;
  double collisionTime(const PairProperties& p, double impact_speed) const override;
  NormalResponse respond(double overlap, double overlap_rate, const PairProperties& p) const override;
  double dampingCoefficient() const { return c_; }

 private:
  double c_;
};

}  // namespace landslide::dem
