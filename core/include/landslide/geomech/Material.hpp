#pragma once
// Soil parameters as a user gives them, and the moduli derived from them.
#include <cmath>

namespace landslide {

struct MaterialParameters {
  double density = 2038.0;           // kg/m^3
  double youngs_modulus = 200.0e6;   // Pa
  double poisson_ratio = 0.25;
  double cohesion = 3000.0;          // Pa
  double friction_angle = 20.0;      // degrees
  double dilatancy_angle = 20.0;     // degrees; enters beta through the same calibration as alpha (eq. 8)
  double hardening = 0.0;            // Pa per unit plastic shear strain, on k (eq. 15)

  double shearModulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  double bulkModulus() const { return youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio)); }
  // P-wave speed sqrt((K + 4G/3)/rho), the signal speed of the CFL condition.
  double pWaveSpeed() const { return std::sqrt((bulkModulus() + 4.0 * shearModulus() / 3.0) / density); }
};

// Drucker-Prager parameters matched to Mohr-Coulomb in plane strain (eq. 8):
// k = 3c / sqrt(9 + 12 tan^2 phi), alpha = 3 tan phi / sqrt(9 + 12 tan^2 phi).
struct DruckerPragerCoefficients {
  double alpha;  // friction coefficient
  double k;      // cohesive strength
  double beta;   // dilatancy coefficient of the plastic potential g = tau - beta P (eq. 12)
};

inline double planeStrainAlpha(double angle_deg) {
  const double t = std::tan(angle_deg * M_PI / 180.0);
  return 3.0 * t / std::sqrt(9.0 + 12.0 * t * t);
}
inline double planeStrainK(double cohesion, double friction_deg) {
  const double t = std::tan(friction_deg * M_PI / 180.0);
  return 3.0 * cohesion / std::sqrt(9.0 + 12.0 * t * t);
}
inline DruckerPragerCoefficients planeStrainDruckerPrager(const MaterialParameters& m) {
  return {planeStrainAlpha(m.friction_angle), planeStrainK(m.cohesion, m.friction_angle),
          planeStrainAlpha(m.dilatancy_angle)};
}

}  // namespace landslide
