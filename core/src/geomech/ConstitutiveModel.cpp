#include "landslide/geomech/ConstitutiveModel.hpp"

#include <stdexcept>

#include "landslide/geomech/DruckerPragerModel.hpp"
#include "landslide/geomech/LinearElasticModel.hpp"

namespace landslide {

std::vector<std::string> constitutiveStyles() { return {"drucker_prager", "linear_elastic"}; }

std::unique_ptr<ConstitutiveModel> makeConstitutiveModel(const std::string& name, const MaterialParameters& m) {
  if (name == "drucker_prager") return std::make_unique<DruckerPragerModel>(m);
  if (name == "linear_elastic") return std::make_unique<LinearElasticModel>(m);
  throw std::invalid_argument("unknown constitutive model '" + name + "' (allowed: drucker_prager, linear_elastic)");
}

}  // namespace landslide
