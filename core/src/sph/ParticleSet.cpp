#include "landslide/sph/ParticleSet.hpp"

#include <stdexcept>

namespace landslide {

void ParticleSet::add(ParticleKind k, const Vec3& x, double m, double rho, const Vec3& normal) {
  if (k == ParticleKind::Soil) {
    if (soil_count_ != size()) throw std::logic_error("ParticleSet: soil added after boundary particles");
    ++soil_count_;
  }
  has_friction_walls_ |= k == ParticleKind::FrictionWall;
  id.push_back(static_cast<std::int64_t>(size()));
  kind.push_back(k);
  position.push_back(x);
  initial_position.push_back(x);
  velocity.push_back(Vec3::Zero());
  acceleration.push_back(Vec3::Zero());
  wall_normal.push_back(normal);
  wall_push.push_back(Vec3::Zero());
  mass.push_back(m);
  density.push_back(rho);
  density_rate.push_back(0.0);
  stress.push_back(Mat3::Zero());
  velocity_gradient.push_back(Mat3::Zero());
  artificial_stress.push_back(Mat3::Zero());
  plastic_strain.push_back(0.0);
  plastic_strain_rate.push_back(0.0);
  von_mises_plastic_strain.push_back(0.0);
}

}  // namespace landslide
