#pragma once
// Hertz: F = K d^(3/2) + c sqrt(K m*) d^(1/4) d', K = 4/3 E* sqrt(R*) (Tsuji-type damping, so the
// restitution coefficient does not depend on the impact speed; c calibrated by ContactCalibration).
#include <algorithm>
#include <cmath>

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
  // Defined here, inline: the DEM pair loop calls it on the concrete law (ContactModel::withLaws).
  NormalResponse respond(double overlap, double overlap_rate, const PairProperties& p) const override;
  double dampingCoefficient() const { return c_; }

 private:
  double c_;
};

// F = K d^(3/2) + c sqrt(K m*) d^(1/4) d', k = dF/dd = 3/2 K d^(1/2), E = 2/5 K d^(5/2), with sqrt(R*)
// (in K), sqrt(d) and d^(1/4) taken once: every contact of a step comes here, four square roots where
// the three quantities apart took eight.
inline NormalResponse HertzLaw::respond(double d, double rate, const PairProperties& p) const {
  const double K = 4.0 / 3.0 * p.effective_modulus * std::sqrt(p.effective_radius);
  const double s = std::sqrt(d);
  const double d4 = std::sqrt(s);
  return {std::max(0.0, K * d * d4 * d4 + c_ * std::sqrt(K * p.effective_mass) * d4 * rate), 1.5 * K * s,
          0.4 * K * d * d * s};
}

}  // namespace landslide::dem
