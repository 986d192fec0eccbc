#include "landslide/dem/ContactModel.hpp"

namespace landslide::dem {

ContactModel::ContactModel(const std::string& normal, const std::string& tangential, const std::string& rolling,
                           const ContactParameters& c)
    : normal_(makeNormalContactLaw(normal, c)),
      tangential_(makeTangentialContactLaw(tangential, c)),
      rolling_(makeRollingResistanceLaw(rolling)) {}

ContactResult ContactModel::evaluate(const ContactGeometry& g, const BodyMotion& a, const BodyMotion& b,
                                     const PairProperties& p, double dt, ContactHistory& h) const {
  const Vec3& n = g.normal;
  const Vec3 ra = g.point - a.centre, rb = g.point - b.centre;
  const Vec3 v_rel = (a.velocity + a.angular_velocity.cross(ra)) - (b.velocity + b.angular_velocity.cross(rb));
  const double rate = v_rel.dot(n);  // > 0: approaching
  ContactResult r;
  const NormalResponse normal = normal_->respond(g.overlap, rate, p);
  r.normal_force = normal.force;
  const double kn = normal.stiffness;
  const Vec3 vt = v_rel - rate * n;
  const Vec3 ft = tangential_->force(vt, n, r.normal_force, g.overlap, kn, p, dt, h.tangential);
  r.force_on_a = -r.normal_force * n + ft;
  const Vec3 m_roll =
      rolling_->torque(a.angular_velocity - b.angular_velocity, n, r.normal_force, kn, p, dt, h.rolling);
  r.torque_on_a = ra.cross(r.force_on_a) + m_roll;
  r.torque_on_b = rb.cross(-r.force_on_a) - m_roll;
  r.elastic_energy = normal.elastic_energy;
  h.normal = n;
  return r;
}

}  // namespace landslide::dem
