#include "landslide/dem/HertzLaw.hpp"

#include <algorithm>
#include <cmath>

#include "landslide/dem/ContactCalibration.hpp"

namespace landslide::dem {

namespace {
double hertzK(const PairProperties& p) { return 4.0 / 3.0 * p.effective_modulus * std::sqrt(p.effective_radius); }
}  // namespace

HertzLaw::HertzLaw(const ContactParameters& c) : c_(hertzDampingCoefficient(c.restitution)) {}

double HertzLaw::force(double d, double rate, const PairProperties& p) const {
  const double K = hertzK(p);
  const double d4 = std::sqrt(std::sqrt(d));
  return std::max(0.0, K * d * d4 * d4 + c_ * std::sqrt(K * p.effective_mass) * d4 * rate);
}

double HertzLaw::stiffness(double d, const PairProperties& p) const { return 1.5 * hertzK(p) * std::sqrt(d); }

double HertzLaw::elasticEnergy(double d, const PairProperties& p) const {
  return 0.4 * hertzK(p) * d * d * std::sqrt(d);  // d^2.5 without pow: this runs for every contact
}

NormalResponse HertzLaw::respond(double d, double rate, const PairProperties& p) const {
  // The three calls' expressions with sqrt(R*), sqrt(d) and d^(1/4) taken once: four square roots a
  // contact instead of eight (every contact of a step comes here), and the same values.
  const double K = hertzK(p);
  const double s = std::sqrt(d);
  const double d4 = std::sqrt(s);
  return {std::max(0.0, K * d * d4 * d4 + c_ * std::sqrt(K * p.effective_mass) * d4 * rate), 1.5 * K * s,
          0.4 * K * d * d * s};
}

double HertzLaw::collisionTime(const PairProperties& p, double v) const {
  return hertzImpact(p.effective_modulus, p.effective_radius, p.effective_mass, v).contact_time;
}

}  // namespace landslide::dem
