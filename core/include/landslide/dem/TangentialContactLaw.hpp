#pragma once
// Tangential contact laws, selected by name ("linear", "mindlin"): an elastic spring on the tangential
// displacement since the contact began (the contact's history), a dashpot, and the Coulomb limit
// |F_t| <= mu F_n, where the spring slips back to the limit.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "landslide/Types.hpp"
#include "landslide/dem/ContactProperties.hpp"
#include "landslide/dem/NormalContactLaw.hpp"

namespace landslide::dem {

class TangentialContactLaw {
 public:
  virtual ~TangentialContactLaw() = default;
  virtual std::string name() const = 0;
  // Tangential force on the first body, given its tangential velocity relative to the second at the
  // contact point and the normal law's response at this overlap. `spring` is the stored tangential
  // displacement, already turned onto the tangent plane of `normal` (turnedOntoTangentPlane), and is
  // updated here.
  virtual Vec3 force(const Vec3& tangential_velocity, const Vec3& normal, const NormalResponse& normal_response,
                     double overlap, const PairProperties& p, double dt, Vec3& spring) const = 0;
  // The stored displacement turned onto the tangent plane of the current normal n, its length kept
  // (Cundall-Strack). Apart from the laws, so that the DEM pair loop turns the springs of a chunk of
  // contacts in a pass of its own: a division and a square root whose latency held up each contact's
  // chain of the laws (a sixth of the pair loop's samples sat on them).
  static Vec3 turnedOntoTangentPlane(const Vec3& spring, const Vec3& n);

 protected:
  // The shared spring-dashpot with Coulomb slip (Cundall-Strack) on the turned spring: add v_t dt,
  // limit.
  static Vec3 coulombSpring(double kt, double damping, double mu, double normal_force, const Vec3& vt, double dt,
                            Vec3& spring);
};

std::unique_ptr<TangentialContactLaw> makeTangentialContactLaw(const std::string& name, const ContactParameters& c);
std::vector<std::string> tangentialContactLawNames();

// k_t = ratio k_n, damping ratio as the normal linear law.
class LinearTangentialLaw final : public TangentialContactLaw {
 public:
  explicit LinearTangentialLaw(const ContactParameters& c);
  std::string name() const override { return "linear"; }
  Vec3 force(const Vec3& vt, const Vec3& n, const NormalResponse& normal, double overlap, const PairProperties& p,
             double dt, Vec3& spring) const override;

 private:
  double ratio_, zeta_;
};

// Mindlin: k_t = 8 G* sqrt(R* d), damping 2 sqrt(5/6) beta sqrt(k_t m*), beta from e.
class MindlinTangentialLaw final : public TangentialContactLaw {
 public:
  explicit MindlinTangentialLaw(const ContactParameters& c);
  std::string name() const override { return "mindlin"; }
  Vec3 force(const Vec3& vt, const Vec3& n, const NormalResponse& normal, double overlap, const PairProperties& p,
             double dt, Vec3& spring) const override;

 private:
  double beta_;
};

// Inline, as the laws' force below: the DEM pair loop calls them on the concrete law
// (ContactModel::withLaws).
[[gnu::always_inline]] inline Vec3 TangentialContactLaw::coulombSpring(double kt, double damping, double mu, double fn,
                                                                       const Vec3& vt, double dt, Vec3& spring) {
  // The spring is worked on as a local copy and stored once: through the reference (which might alias
  // vt or n) every step was a store and a reload.
  Vec3 s = spring;
  s += vt * dt;
  Vec3 ft = -kt * s - damping * vt;
  const double limit = mu * fn;
  const double f2 = ft.squaredNorm();
  if (f2 > limit * limit) {
    const double f = std::sqrt(f2);
    ft *= f > 0.0 ? limit / f : 0.0;
    // The spring slips so that its elastic part alone is at the limit.
    s = kt > 0.0 ? Vec3(-(ft + damping * vt) / kt) : Vec3::Zero();
    const double elastic = s.norm() * kt;
    if (kt > 0.0 && elastic > limit) s *= limit / elastic;
  }
  spring = s;
  return ft;
}

[[gnu::always_inline]] inline Vec3 TangentialContactLaw::turnedOntoTangentPlane(const Vec3& spring, const Vec3& n) {
  // Squared lengths, and one square root where there were three: this runs for every contact of a
  // step, and the roots' latency was a fifth of a dense bed's step (perf).
  Vec3 s = spring;
  const double len2 = s.squaredNorm();
  if (len2 > 0.0) {
    s -= s.dot(n) * n;
    const double l2 = s.squaredNorm();
    s = l2 > 0.0 ? Vec3(s * std::sqrt(len2 / l2)) : Vec3::Zero();
  }
  return s;
}

// Always inline, as Mindlin's below: out of line it was a call through the PLT per contact (the
// executable's copy of it, which interposes the library's), 16% of a column collapse's samples.
[[gnu::always_inline]] inline Vec3 LinearTangentialLaw::force(const Vec3& vt, const Vec3&,
                                                             const NormalResponse& normal, double,
                                                             const PairProperties& p, double dt,
                                                             Vec3& spring) const {
  const double kt = ratio_ * normal.stiffness;
  return coulombSpring(kt, 2.0 * zeta_ * std::sqrt(kt * p.effective_mass), p.friction, normal.force, vt, dt, spring);
}

// Always inline: GCC kept it out of line, a call per contact (a fifth of a dense bed's samples).
[[gnu::always_inline]] inline Vec3 MindlinTangentialLaw::force(const Vec3& vt, const Vec3&,
                                                              const NormalResponse& normal, double overlap,
                                                              const PairProperties& p, double dt, Vec3& spring) const {
  // The contact radius sqrt(R* d) from the normal law where it has it (Hertz), one square root less.
  const double a = normal.contact_radius >= 0.0 ? normal.contact_radius : std::sqrt(p.effective_radius * overlap);
  const double kt = 8.0 * p.effective_shear_modulus * a;
  const double damping = 2.0 * std::sqrt(5.0 / 6.0) * beta_ * std::sqrt(kt * p.effective_mass);
  return coulombSpring(kt, damping, p.friction, normal.force, vt, dt, spring);
}

}  // namespace landslide::dem
