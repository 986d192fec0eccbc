#include "landslide/dem/RollingResistanceLaw.hpp"

#include <stdexcept>

namespace landslide::dem {

std::vector<std::string> rollingResistanceLawNames() { return {"none", "elastic_plastic"}; }

std::unique_ptr<RollingResistanceLaw> makeRollingResistanceLaw(const std::string& name) {
  if (name == "none") return std::make_unique<NoRollingResistance>();
  if (name == "elastic_plastic") return std::make_unique<ElasticPlasticRollingLaw>();
  throw std::invalid_argument("unknown rolling-resistance law '" + name + "'; allowed: none, elastic_plastic");
}

}  // namespace landslide::dem
