#pragma once
#include "landslide/geomech/ConstitutiveModel.hpp"

namespace landslide {

// Non-associative Drucker-Prager plasticity as in the paper: yield tau - alpha P - k (eq. 7) with the
// plane-strain calibration (eq. 8), potential g = tau - beta P (eq. 12), closed-form return mapping
// with linear hardening of k (eqs. 14-15), return to the apex when 1 - dl G / tau_e <= 0 (eq. 16).
class DruckerPragerModel final : public ConstitutiveModel {
 public:
  explicit DruckerPragerModel(const MaterialParameters& m);
  std::string name() const override { return "drucker_prager"; }
  PlasticIncrement update(Mat3& stress, const Mat3& L, double dt, double plastic_strain) const override;
  void setCohesion(double cohesion) override;

  // Corrects a trial stress in place onto the yield surface; the particle has accumulated
  // `plastic_strain` (hardening state). Public so single-point tests can drive it.
  PlasticIncrement returnMap(Mat3& stress, double plastic_strain) const;

  // tau - alpha P - k at the given hardening state (negative inside the elastic domain).
  double yieldFunction(const Mat3& stress, double plastic_strain) const;
  const DruckerPragerCoefficients& coefficients() const { return dp_; }

 private:
  DruckerPragerCoefficients dp_;
  double G_, K_;
};

}  // namespace landslide
