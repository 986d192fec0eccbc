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
  // The contact radius a = sqrt(R* d), and respond() given it: the DEM pair loop takes the roots of a
  // chunk of contacts in a pass of its own (each contact's chain of two dependent roots held up the
  // laws: a sixth of the pair loop's samples).
  static double contactRadius(double overlap, double effective_radius) { return std::sqrt(effective_radius * overlap); }
  NormalResponse respondAt(double overlap, double overlap_rate, const PairProperties& p, double contact_radius) const;
  double dampingCoefficient() const { return c_; }

 private:
  double c_;
};

// F = K d^(3/2) + c sqrt(K m*) d^(1/4) d', k = dF/dd = 3/2 K d^(1/2), E = 2/5 K d^(5/2), written with
// the contact radius a = sqrt(R* d): K d^(3/2) = 4/3 E* a d, k = 2 E* a, E = 8/15 E* a d^2 and
// sqrt(K m*) d^(1/4) = sqrt(4/3 E* a m*). Every contact of a step comes here: two square roots (a and
// the dashpot's) where K, sqrt(d) and d^(1/4) took four, and a is the Mindlin law's too.
inline NormalResponse HertzLaw::respond(double d, double rate, const PairProperties& p) const {
  return respondAt(d, rate, p, contactRadius(d, p.effective_radius));
}

inline NormalResponse HertzLaw::respondAt(double d, double rate, const PairProperties& p, double a) const {
  const double Ea = p.effective_modulus * a;
  const double elastic = 4.0 / 3.0 * Ea * d;
  return {std::max(0.0, elastic + c_ * std::sqrt(4.0 / 3.0 * Ea * p.effective_mass) * rate), 2.0 * Ea,
          0.4 * elastic * d, a};
}

}  // namespace landslide::dem
