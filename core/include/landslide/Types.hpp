#pragma once
// Basic vector/tensor types shared by every part of the core.
#include <Eigen/Core>
#include <cstdint>

namespace landslide {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// What a particle is. Boundary particles never move; their stress and velocity are
// extrapolated from the soil each step (WallBoundary).
enum class ParticleKind : std::uint8_t {
  Soil,        // the continuum being simulated
  FixedWall,   // no-slip base
  RollerWall,  // no normal motion, free tangential (slope ends)
  // No normal motion; along it Coulomb friction on the wall's own push: a tangential traction at most
  // mu times the normal one, sticking below it (a rough tank floor under a granular flow).
  FrictionWall,
};

}  // namespace landslide
