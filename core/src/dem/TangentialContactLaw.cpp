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

Vec3 TangentialContactLaw::coulombSpring(double kt, double damping, double mu, double fn, const Vec3& vt,
                                         const Vec3& n, double dt, Vec3& spring) {
  // Squared lengths, and one square root where three were: this runs for every contact of a step, and
  // the roots' latency was a fifth of a dense bed's step (perf). The spring keeps its length when it is
  // turned into the new tangent plane.
  const double len2 = spring.squaredNorm();
  if (len2 > 0.0) {
    spring -= spring.dot(n) * n;
    const double l2 = spring.squaredNorm();
    spring = l2 > 0.0 ? Vec3(spring * std::sqrt(len2 / l2)) : Vec3::Zero();
  }
  spring += vt * dt;
  Vec3 ft = -kt * spring - damping * vt;
  const double limit = mu * fn;
  const double f2 = ft.squaredNorm();
  if (f2 > limit * limit) {
    const double f = std::sqrt(f2);
    ft *= f > 0.0 ? limit / f : 0.0;
    // The spring slips so that its elastic part alone is at the limit.
    spring = kt > 0.0 ? Vec3(-(ft + damping * vt) / kt) : Vec3::Zero();
    const double elastic = spring.norm() * kt;
    if (kt > 0.0 && elastic > limit) spring *= limit / elastic;
  }
  return ft;
}

LinearTangentialLaw::LinearTangentialLaw(const ContactParameters& c)
    : ratio_(c.tangential_stiffness_ratio), zeta_(linearDampingRatio(c.restitution)) {}

Vec3 LinearTangentialLaw::force(const Vec3& vt, const Vec3& n, double fn, double, double kn, const PairProperties& p,
                                double dt, Vec3& spring) const {
  const double kt = ratio_ * kn;
  return coulombSpring(kt, 2.0 * zeta_ * std::sqrt(kt * p.effective_mass), p.friction, fn, vt, n, dt, spring);
}

MindlinTangentialLaw::MindlinTangentialLaw(const ContactParameters& c) {
  const double le = std::log(c.restitution);
  beta_ = -le / std::sqrt(le * le + M_PI * M_PI);
}

Vec3 MindlinTangentialLaw::force(const Vec3& vt, const Vec3& n, double fn, double overlap, double,
                                 const PairProperties& p, double dt, Vec3& spring) const {
  const double kt = 8.0 * p.effective_shear_modulus * std::sqrt(p.effective_radius * overlap);
  const double damping = 2.0 * std::sqrt(5.0 / 6.0) * beta_ * std::sqrt(kt * p.effective_mass);
  return coulombSpring(kt, damping, p.friction, fn, vt, n, dt, spring);
}

}  // namespace landslide::dem
