#pragma once
// The SPH velocity field at the DEM grain centres (paper: the grains start with the motion of the
// soil they replace): a Shepard interpolation, weights volume x Wendland C2 of the x-y distance
// (plane strain and the x-y projection of a slice), over the mobilised particles.
#include <cstddef>
#include <vector>

#include "landslide/Types.hpp"
#include "landslide/coupling/ParticleCloud.hpp"

namespace landslide::coupling {

// `radius` is the support (2h). A point no particle reaches takes its nearest particle's velocity.
std::vector<Vec3> interpolateVelocity(const ParticleCloud& cloud, const std::vector<Vec3>& velocity,
                                      const std::vector<std::size_t>& subset, double radius,
                                      const std::vector<Vec3>& points);

}  // namespace landslide::coupling
