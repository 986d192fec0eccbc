#include "landslide/dem/ContactModel.hpp"

namespace landslide::dem {

ContactModel::ContactModel(const std::string& normal, const std::string& tangential, const std::string& rolling,
                           const ContactParameters& c)
    : normal_(makeNormalContactLaw(normal, c)),
      tangential_(makeTangentialContactLaw(tangential, c)),
      rolling_(makeRollingResistanceLaw(rolling)) {}

ContactResult ContactModel::evaluate(const ContactGeometry& g, const BodyMotion& a, const BodyMotion& b,
                                     const PairProperties& p, double dt, ContactHistory& h) const {
  return evaluateContact(*normal_, *tangential_, *rolling_, g, a, b, p, dt, h);
}

}  // namespace landslide::dem
