#include "landslide/dem/DemState.hpp"

#include <stdexcept>
#include <string>

#include "landslide/dem/DemParticles.hpp"

namespace landslide::dem {

void storeParticles(const DemParticles& p, DemState& s) {
  s.id = p.id;
  s.semi_axes.clear();
  s.blockiness.clear();
  s.semi_axes.reserve(p.size());
  s.blockiness.reserve(p.size());
  for (const auto& q : p.shape) {
    s.semi_axes.push_back(q.semiAxes());
    s.blockiness.push_back(q.blockiness());
  }
  s.mass = p.mass;
  s.inertia = p.inertia;
  s.position = p.position;
  s.initial_position = p.initial_position;
  s.velocity = p.velocity;
  s.force = p.force;
  s.torque = p.torque;
  s.angular_momentum = p.angular_momentum;
  s.angular_velocity = p.angular_velocity;
  s.orientation.clear();
  s.orientation.reserve(p.size());
  for (const auto& q : p.orientation) s.orientation.emplace_back(q.w(), q.x(), q.y(), q.z());
}

DemParticles particlesOf(const DemState& s) {
  const std::size_t n = s.position.size();
  for (std::size_t size : {s.id.size(), s.semi_axes.size(), s.blockiness.size(), s.mass.size(), s.inertia.size(),
                           s.initial_position.size(), s.velocity.size(), s.force.size(), s.torque.size(),
                           s.angular_momentum.size(), s.angular_velocity.size(), s.orientation.size()})
    if (size != n) throw std::invalid_argument("the DEM state's particle fields differ in length");
  for (std::size_t i = 0; i < n; ++i)
    if (!(s.blockiness[i] >= 2.0) || !(s.semi_axes[i].minCoeff() > 0.0) || !(s.mass[i] > 0.0))
      throw std::invalid_argument("the DEM state's particle " + std::to_string(i) + " has no valid shape or mass");
  DemParticles p;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector4d& q = s.orientation[i];
    p.add(SuperQuadric(s.semi_axes[i], s.blockiness[i]), 1.0, s.position[i], Quat(q[0], q[1], q[2], q[3]));
  }
  // Stored, not recomputed: the quaternion was normalised when added, and mass and inertia are what
  // the run had, bit for bit.
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector4d& q = s.orientation[i];
    p.orientation[i] = Quat(q[0], q[1], q[2], q[3]);
  }
  p.id = s.id;
  p.mass = s.mass;
  p.inertia = s.inertia;
  p.initial_position = s.initial_position;
  p.velocity = s.velocity;
  p.force = s.force;
  p.torque = s.torque;
  p.angular_momentum = s.angular_momentum;
  p.angular_velocity = s.angular_velocity;
  return p;
}

}  // namespace landslide::dem
