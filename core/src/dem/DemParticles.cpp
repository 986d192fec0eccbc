#include "landslide/dem/DemParticles.hpp"

#include <algorithm>

namespace landslide::dem {

std::size_t DemParticles::add(const SuperQuadric& s, double density, const Vec3& x, const Quat& q) {
  const std::size_t i = size();
  id.push_back(static_cast<std::int64_t>(i));
  shape.push_back(s);
  position.push_back(x);
  initial_position.push_back(x);
  velocity.push_back(Vec3::Zero());
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  orientation.push_back(q.normalized());
  angular_momentum.push_back(Vec3::Zero());
  angular_velocity.push_back(Vec3::Zero());
  const double m = density * s.volume();
  mass.push_back(m);
  inertia.push_back(m * s.inertiaPerMass());
  all_spheres_ = all_spheres_ && s.isSphere();
  return i;
}

void DemParticles::retain(const std::vector<bool>& keep) {
  auto filter = [&](auto& v) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (keep[i]) v[k++] = v[i];
    v.resize(k);
  };
  filter(id);
  filter(shape);
  filter(position);
  filter(initial_position);
  filter(velocity);
  filter(force);
  filter(torque);
  filter(orientation);
  filter(angular_momentum);
  filter(angular_velocity);
  filter(mass);
  filter(inertia);
}

double DemParticles::maxBoundingRadius() const {
  double r = 0.0;
  for (const auto& s : shape) r = std::max(r, s.boundingRadius());
  return r;
}

Mat3 DemParticles::inverseInertiaWorld(std::size_t i) const {
  const Mat3 R = orientation[i].toRotationMatrix();
  return R * inertia[i].cwiseInverse().asDiagonal() * R.transpose();
}

}  // namespace landslide::dem
