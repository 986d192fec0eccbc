#pragma once
// One contact model = a normal law + a tangential law + a rolling-resistance law, each chosen by name
// and each with its own history in ContactHistory (MercuryDPM style). evaluate() turns a contact's
// geometry and the bodies' motion into the force and torques on both bodies: equal and opposite
// forces by construction, so Newton's third law holds to round-off.
#include <memory>
#include <string>

#include "landslide/Types.hpp"
#include "landslide/dem/ContactGeometry.hpp"
#include "landslide/dem/HertzLaw.hpp"
#include "landslide/dem/LinearSpringDashpotLaw.hpp"
#include "landslide/dem/NormalContactLaw.hpp"
#include "landslide/dem/RollingResistanceLaw.hpp"
#include "landslide/dem/TangentialContactLaw.hpp"

namespace landslide::dem {

struct ContactHistory {
  Vec3 tangential = Vec3::Zero();  // stored tangential displacement
  Vec3 rolling = Vec3::Zero();     // stored rolling torque
  Vec3 normal = Vec3::Zero();      // last normal (warm start of the narrow phase)
};

struct BodyMotion {
  Vec3 centre, velocity, angular_velocity;
};

struct ContactResult {
  Vec3 force_on_a = Vec3::Zero();   // the second body gets -force_on_a
  Vec3 torque_on_a = Vec3::Zero();
  Vec3 torque_on_b = Vec3::Zero();
  double normal_force = 0.0;
  double elastic_energy = 0.0;
};

// A contact's forces from its three laws. One template serves both callers: evaluate() passes the laws
// as their base classes (virtual calls), the DEM pair loop as their concrete classes (ContactModel::
// withLaws), where the compiler inlines them: the same arithmetic, so the same values to the bit.
// Always inline: with the linear laws and rolling resistance GCC kept it out of line, a call per contact
// (17% of a column collapse's samples).
// This one takes h.tangential already turned onto the tangent plane of g.normal
// (TangentialContactLaw::turnedOntoTangentPlane), as the DEM pair loop does in a pass of its own;
// evaluateContact below turns it first. A normal law with a contact radius (Hertz) may have it given,
// contact_radius >= 0, from its contactRadius() (the pair loop's same pass); < 0: it takes it itself.
template <class Normal, class Tangential, class Rolling>
[[gnu::always_inline]] inline ContactResult evaluateTurnedContact(const Normal& normal_law,
                                                                  const Tangential& tangential_law,
                                                                  const Rolling& rolling_law, const ContactGeometry& g,
                                                                  const BodyMotion& a, const BodyMotion& b,
                                                                  const PairProperties& p, double dt,
                                                                  ContactHistory& h, double contact_radius = -1.0) {
  const Vec3& n = g.normal;
  const Vec3 ra = g.point - a.centre, rb = g.point - b.centre;
  const Vec3 v_rel = (a.velocity + a.angular_velocity.cross(ra)) - (b.velocity + b.angular_velocity.cross(rb));
  const double rate = v_rel.dot(n);  // > 0: approaching
  ContactResult r;
  NormalResponse normal;
  if constexpr (requires { normal_law.respondAt(g.overlap, rate, p, contact_radius); })
    normal = contact_radius >= 0.0 ? normal_law.respondAt(g.overlap, rate, p, contact_radius)
                                   : normal_law.respond(g.overlap, rate, p);
  else
    normal = normal_law.respond(g.overlap, rate, p);
  r.normal_force = normal.force;
  const double kn = normal.stiffness;
  const Vec3 vt = v_rel - rate * n;
  const Vec3 ft = tangential_law.force(vt, n, normal, g.overlap, p, dt, h.tangential);
  r.force_on_a = -r.normal_force * n + ft;
  const Vec3 m_roll =
      rolling_law.torque(a.angular_velocity - b.angular_velocity, n, r.normal_force, kn, p, dt, h.rolling);
  r.torque_on_a = ra.cross(r.force_on_a) + m_roll;
  r.torque_on_b = rb.cross(-r.force_on_a) - m_roll;
  r.elastic_energy = normal.elastic_energy;
  h.normal = n;
  return r;
}

template <class Normal, class Tangential, class Rolling>
[[gnu::always_inline]] inline ContactResult evaluateContact(const Normal& normal_law, const Tangential& tangential_law,
                                                            const Rolling& rolling_law, const ContactGeometry& g,
                                                            const BodyMotion& a, const BodyMotion& b,
                                                            const PairProperties& p, double dt, ContactHistory& h) {
  h.tangential = TangentialContactLaw::turnedOntoTangentPlane(h.tangential, g.normal);
  return evaluateTurnedContact(normal_law, tangential_law, rolling_law, g, a, b, p, dt, h);
}

class ContactModel {
 public:
  ContactModel(const std::string& normal, const std::string& tangential, const std::string& rolling,
               const ContactParameters& parameters);
  ContactResult evaluate(const ContactGeometry& g, const BodyMotion& a, const BodyMotion& b, const PairProperties& p,
                         double dt, ContactHistory& history) const;
  // Calls f(normal, tangential, rolling) with the three laws as their concrete classes, so that a loop
  // written in f inlines them (the DEM pair loop). Any law not listed here comes with
  // the other two as base classes, with the same values.
  template <class F>
  void withLaws(F&& f) const;
  const NormalContactLaw& normalLaw() const { return *normal_; }
  const TangentialContactLaw& tangentialLaw() const { return *tangential_; }
  const RollingResistanceLaw& rollingLaw() const { return *rolling_; }

 private:
  std::unique_ptr<NormalContactLaw> normal_;
  std::unique_ptr<TangentialContactLaw> tangential_;
  std::unique_ptr<RollingResistanceLaw> rolling_;
};

template <class F>
void ContactModel::withLaws(F&& f) const {
  const auto* hertz = dynamic_cast<const HertzLaw*>(normal_.get());
  const auto* linear = dynamic_cast<const LinearSpringDashpotLaw*>(normal_.get());
  const auto* mindlin = dynamic_cast<const MindlinTangentialLaw*>(tangential_.get());
  const auto* linear_t = dynamic_cast<const LinearTangentialLaw*>(tangential_.get());
  const auto* no_rolling = dynamic_cast<const NoRollingResistance*>(rolling_.get());
  const auto* rolling = dynamic_cast<const ElasticPlasticRollingLaw*>(rolling_.get());
  if (!(hertz || linear) || !(mindlin || linear_t) || !(no_rolling || rolling)) {
    f(*normal_, *tangential_, *rolling_);
    return;
  }
  auto withRolling = [&](const auto& n, const auto& t) {
    if (no_rolling) f(n, t, *no_rolling);
    else f(n, t, *rolling);
  };
  auto withTangential = [&](const auto& n) {
    if (mindlin) withRolling(n, *mindlin);
    else withRolling(n, *linear_t);
  };
  if (hertz) withTangential(*hertz);
  else withTangential(*linear);
}

}  // namespace landslide::dem
