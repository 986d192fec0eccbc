#include "landslide/dem/TangentialContactLaw.hpp"

#include <cmath>
#include <stdexcept>

#include "landslide/dem/ContactCalibration.hpp"

namespace landslide::dem {

std::vector<std::string> tangentialContactLawNames() { return {"linear", "mindlin"}; }

std::unique_ptr<TangentialContactLaw> makeTangentialContactLaw(const std::string& name, const ContactParameters& c) {
  if (name == "linear") return std::make_unique<LinearTangentialLaw>(c);
  if (name == "mindlin") return std::make_unique<MindlinTangentialLaw>(c);
  throw std::invalid_argument("unknown tangential contact law '" + name + "'; allowed: linear, mindlin");
}

LinearTangentialLaw::LinearTangentialLaw(const ContactParameters& c)
    : ratio_(c.tangential_stiffness_ratio), zeta_(linearDampingRatio(c.restitution)) {}

MindlinTangentialLaw::MindlinTangentialLaw(const ContactParameters& c) {
  const double le = std::log(c.restitution);
  beta_ = -le / std::sqrt(le * le + M_PI * M_PI);
}

}  // namespace landslide::dem
