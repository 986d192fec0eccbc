#pragma once
// Normal contact laws, selected by name ("linear", "hertz"). The force is repulsive and never pulls:
// it is clamped at zero when the damping term would make it attractive.
#include <memory>
#include <string>
#include <vector>

#include "landslide/dem/ContactProperties.hpp"

namespace landslide::dem {

// What a contact needs of the normal law at one overlap, from one call.
struct NormalResponse {
  double force = 0.0;
  double stiffness = 0.0;
  double elastic_energy = 0.0;
  // The Hertzian contact radius sqrt(R* d) where the law takes it anyway (Hertz), for the Mindlin
  // tangential law to reuse; < 0 where the law has none.
  double contact_radius = -1.0;
};

class NormalContactLaw {
 public:
  virtual ~NormalContactLaw() = default;
  virtual std::string name() const = 0;
  // Normal force magnitude for overlap d > 0 and overlap rate d' (> 0 approaching).
  virtual double force(double overlap, double overlap_rate, const PairProperties& p) const = 0;
  // Elastic tangent stiffness dF/dd, used by the tangential and rolling laws.
  virtual double stiffness(double overlap, const PairProperties& p) const = 0;
  // Elastic energy stored at overlap d (for energy balances).
  virtual double elasticEnergy(double overlap, const PairProperties& p) const = 0;
  // force, stiffness and elasticEnergy at once: a law overrides it where the three share their costly
  // parts (Hertz: the square roots), with the same values as the three calls.
  virtual NormalResponse respond(double overlap, double overlap_rate, const PairProperties& p) const {
    return {force(overlap, overlap_rate, p), stiffness(overlap, p), elasticEnergy(overlap, p), -1.0};
  }
  // Duration of an undamped collision at impact speed v (for the time step).
  virtual double collisionTime(const PairProperties& p, double impact_speed) const = 0;
  // The largest time step, as a fraction of collisionTime, at which the law's dashpot stays stable
  // in a dense bed (no limit unless the law says so; the step is the smaller of it and the scene's).
  virtual double largestStepFraction() const;
};

std::unique_ptr<NormalContactLaw> makeNormalContactLaw(const std::string& name, const ContactParameters& c);
std::vector<std::string> normalContactLawNames();

}  // namespace landslide::dem
