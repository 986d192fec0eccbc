#pragma once
#include "landslide/geomech/ConstitutiveModel.hpp"

namespace landslide {

// Hypoelastic solid with the Jaumann stress rate (eqs. 3-6), no yield.
class LinearElasticModel final : public ConstitutiveModel {
 public:
  using ConstitutiveModel::ConstitutiveModel;
  std::string name() const override { return "linear_elastic"; }
  PlasticIncrement update(Mat3& stress, const Mat3& L, double dt, double plastic_strain) const override;
};

}  // namespace landslide
