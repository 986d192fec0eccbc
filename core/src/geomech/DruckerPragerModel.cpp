#include "landslide/geomech/DruckerPragerModel.hpp"

#include <cmath>

namespace landslide {

namespace {
// Pressure and the second invariant of the deviatoric stress S = sigma + P I, from the components:
// a copy of sigma as S, adjusted on its diagonal, was loaded back in pairs across the single-component
// stores (store-forwarding stalls, half the return's samples in a profile of the column collapse).
struct Invariants {
  double P;    // pressure, positive in compression (eq. 5)
  double tau;  // sqrt(S:S / 2)
};
// The stress is symmetric: S:S counts each off-diagonal component twice.
Invariants invariantsOf(const Mat3& stress) {
  const double P = -(stress(0, 0) + stress(1, 1) + stress(2, 2)) * (1.0 / 3.0);
  const double s00 = stress(0, 0) + P, s11 = stress(1, 1) + P, s22 = stress(2, 2) + P;
  const double off = stress(0, 1) * stress(0, 1) + stress(0, 2) * stress(0, 2) + stress(1, 2) * stress(1, 2);
  const double diag = s00 * s00 + s11 * s11 + s22 * s22;
  return {P, std::sqrt(0.5 * diag + off)};
}
}  // namespace

DruckerPragerModel::DruckerPragerModel(const MaterialParameters& m)
    : ConstitutiveModel(m), dp_(planeStrainDruckerPrager(m)), G_(m.shearModulus()), K_(m.bulkModulus()) {}

void DruckerPragerModel::setCohesion(double cohesion) {
  ConstitutiveModel::setCohesion(cohesion);
  dp_ = planeStrainDruckerPrager(material_);
}

double DruckerPragerModel::yieldFunction(const Mat3& stress, double plastic_strain) const {
  const Invariants s = invariantsOf(stress);
  return s.tau - dp_.alpha * s.P - (dp_.k + material_.hardening * plastic_strain);
}

PlasticIncrement DruckerPragerModel::returnMap(Mat3& stress, double plastic_strain) const {
  const Invariants e = invariantsOf(stress);  // trial (elastic predictor) state
  const double k = dp_.k + material_.hardening * plastic_strain;
  const double f = e.tau - dp_.alpha * e.P - k;  // eq. 7
  if (f <= 0.0) return {};
  const double dl = f / (G_ + dp_.alpha * dp_.beta * K_ + material_.hardening);  // eq. 15
  const double scale = e.tau > 0.0 ? 1.0 - dl * G_ / e.tau : 0.0;
  if (scale > 0.0) {  // smooth part of the cone (eq. 14)
    // stress = scale S - P I, component by component in place (S's off-diagonal is the trial's).
    const double P = e.P + K_ * dp_.beta * dl;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) stress(i, j) = i == j ? scale * (stress(i, i) + e.P) - P : scale * stress(i, j);
    return {dl, dl / std::sqrt(3.0)};
  }
  // Apex (eq. 16): deviatoric stress released, pressure returned to the apex tau = 0 = alpha P + k
  // by a volumetric correction only. With alpha = 0 the cone is a cylinder and has no apex.
  const double P = dp_.alpha > 0.0 ? -k / dp_.alpha : e.P;
  stress = -P * Mat3::Identity();
  const double shear = e.tau / G_;
  return {shear, shear / std::sqrt(3.0)};
}

PlasticIncrement DruckerPragerModel::update(Mat3& stress, const Mat3& L, double dt, double plastic_strain) const {
  stress = jaumannElasticPredictor(stress, L, dt, G_, K_);
  return returnMap(stress, plastic_strain);
}

}  // namespace landslide
