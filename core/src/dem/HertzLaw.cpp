#include "landslide/dem/HertzLaw.hpp"

#include <algorithm>
#include <cmath>

#include "landslide/dem/ContactCalibration.hpp"

namespace landslide::dem {

namespace {
double hertzK(const PairProperties& p) { return 4.0 / 3.0 * p.effective_modulus * std::sqrt(p.effective_radius); }
}  // namespace

HertzLaw::HertzLaw(const ContactParameters& c) : c_(hertzDampingCoefficient(c.restitution)) {}

// F = K d^(3/2) + c sqrt(K m*) d^(1/4) d', k = dF/dd = 3/2 K d^(1/2), E = 2/5 K d^(5/2), with sqrt(R*)
// (in K), sqrt(d) and d^(1/4) taken once: every contact of a step comes here, four square roots where
// the three quantities apart took eight.
NormalResponse HertzLaw::respond(double d, double rate, const PairProperties& p) const {
  const double K = hertzK(p);
  const double s = std::sqrt(d);
  const double d4 = std::sqrt(s);
  return {std::max(0.0, K * d * d4 * d4 + c_ * std::sqrt(K * p.effective_mass) * d4 * rate), 1.5 * K * s,
          0.4 * K * d * d * s};
}

double HertzLaw::force(double d, double rate, const PairProperties& p) const { return respond(d, rate, p).force; }

double HertzLaw::stiffness(double d, const PairProperties& p) const { return respond(d, 0.0, p).stiffness; }

double HertzLaw::elasticEnergy(double d, const PairProperties& p) const { return respond(d, 0.0, p).elastic_energy; }

double HertzLaw::collisionTime(const PairProperties& p, double v) const {
  return hertzImpact(p.effective_modulus, p.effective_radius, p.effective_mass, v).contact_time;
}

}  // namespace landslide::dem
