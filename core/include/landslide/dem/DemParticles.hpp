#pragma once
// DEM particles as structure-of-arrays: one vector per field. Orientation is a unit quaternion taking
// body-frame vectors to the world frame; angular momentum is kept in the world frame.
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "landslide/Types.hpp"
#include "landslide/dem/SuperQuadric.hpp"

namespace landslide::dem {

using Quat = Eigen::Quaterniond;

class DemParticles {
 public:
  // Adds a particle at rest; returns its index.
  std::size_t add(const SuperQuadric& shape, double density, const Vec3& position,
                  const Quat& orientation = Quat::Identity());
  // Keeps the particles for which keep[i] is true, in order.
  void retain(const std::vector<bool>& keep);

  std::size_t size() const { return position.size(); }
  bool allSpheres() const { return all_spheres_; }
  double maxBoundingRadius() const;

  // World-frame inverse inertia tensor of particle i.
  Mat3 inverseInertiaWorld(std::size_t i) const;
  // Angular velocity from the angular momentum (world frame). Inline, with kineticEnergy: every grain
  // calls them twice a step.
  Vec3 angularVelocityFromMomentum(std::size_t i) const {
    if (shape[i].isSphere()) return angular_momentum[i] / inertia[i].x();
    return inverseInertiaWorld(i) * angular_momentum[i];
  }

  double kineticEnergy(std::size_t i) const {
    return 0.5 * mass[i] * velocity[i].squaredNorm() + 0.5 * angular_velocity[i].dot(angular_momentum[i]);
  }

  std::vector<std::int64_t> id;
  std::vector<SuperQuadric> shape;
  std::vector<Vec3> position, velocity, force, torque;
  std::vector<Quat> orientation;
  std::vector<Vec3> angular_momentum, angular_velocity;
  std::vector<double> mass;
  std::vector<Vec3> inertia;  // principal moments (body frame)
  std::vector<Vec3> initial_position;

 private:
  bool all_spheres_ = true;
};

}  // namespace landslide::dem
