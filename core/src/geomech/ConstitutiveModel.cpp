#include "landslide/geomech/ConstitutiveModel.hpp"

#include <stdexcept>

#include "landslide/geomech/DruckerPragerModel.hpp"
#include "landslide/geomech/LinearElasticModel.hpp"

namespace landslide {

Mat3 jaumannElasticPredictor(const Mat3& stress, const Mat3& L, double dt, double G, double K) {
  const Mat3 D = 0.5 * (L + L.transpose());
  const Mat3 W = 0.5 * (L - L.transpose());  // spin Omega
  const double trD = D.trace();
  const Mat3 Ddev = D - trD / 3.0 * Mat3::Identity();
  // eq. 6: S' = 2G D - S Omega + Omega S and P' = -K tr D; the spin terms act on the whole
  // stress since the isotropic part commutes with Omega.
  const Mat3 rate = 2.0 * G * Ddev + K * trD * Mat3::Identity() + W * stress - stress * W;
  return stress + dt * rate;
}

std::vector<std::string> constitutiveStyles() { return {"drucker_prager", "linear_elastic"}; }

std::unique_ptr<ConstitutiveModel> makeConstitutiveModel(const std::string& name, const MaterialParameters& m) {
  if (name == "drucker_prager") return std::make_unique<DruckerPragerModel>(m);
  if (name == "linear_elastic") return std::make_unique<LinearElasticModel>(m);
  throw std::invalid_argument("unknown constitutive model '" + name + "' (allowed: drucker_prager, linear_elastic)");
}

}  // namespace landslide
