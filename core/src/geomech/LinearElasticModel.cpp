#include "landslide/geomech/LinearElasticModel.hpp"

namespace landslide {

PlasticIncrement LinearElasticModel::update(Mat3& stress, const Mat3& L, double dt, double) const {
  stress = jaumannElasticPredictor(stress, L, dt, material_.shearModulus(), material_.bulkModulus());
  return {};
}

}  // namespace landslide
