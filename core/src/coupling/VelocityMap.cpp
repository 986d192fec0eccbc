#include "landslide/coupling/VelocityMap.hpp"

#include <cmath>
#include <limits>

#include "landslide/ParallelFor.hpp"

namespace landslide::coupling {

std::vector<Vec3> interpolateVelocity(const ParticleCloud& cloud, const std::vector<Vec3>& velocity,
                                      const std::vector<std::size_t>& subset, double radius,
                                      const std::vector<Vec3>& points) {
  std::vector<Vec3> out(points.size(), Vec3::Zero());
  parallelFor(0, points.size(), [&](std::size_t k) {
    double sw = 0.0, nearest = std::numeric_limits<double>::infinity();
    Vec3 sv = Vec3::Zero(), v_near = Vec3::Zero();
    for (const std::size_t i : subset) {
      const double r = std::hypot(cloud.x[i] - points[k].x(), cloud.y[i] - points[k].y());
      if (r < nearest) nearest = r, v_near = velocity[i];
      const double q = r / radius;
      if (q >= 1.0) continue;
      const double w = cloud.volume[i] * std::pow(1.0 - q, 4) * (1.0 + 4.0 * q);
      sw += w;
      sv += w * velocity[i];
    }
    out[k] = sw > 0.0 ? Vec3(sv / sw) : v_near;
  });
  return out;
}

}  // namespace landslide::coupling
