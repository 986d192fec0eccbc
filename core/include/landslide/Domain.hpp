#pragma once
// Spatial dimension and the periodic transverse direction of a 3D slice.
#include <cmath>
#include <vector>

#include "landslide/Types.hpp"

namespace landslide {

struct Domain {
  int dimension = 2;     // 2: plane strain in x-y; 3: slice of width `width` in z
  bool periodic_z = false;
  double width = 0.0;    // period in z when periodic_z

  // x_a - x_b under the minimum-image convention in z.
  Vec3 separation(const Vec3& xa, const Vec3& xb) const {
    Vec3 r = xa - xb;
    // Most pairs lie well within half a period of each other: they skip the division and the call to
    // round() (a tenth of the DEM pair loop's time); the rest take the minimum image as before.
    if (periodic_z && !(std::abs(r.z()) < 0.5 * width)) r.z() -= width * std::round(r.z() / width);
    return r;
  }
  // A Verlet list's rebuild test: true when the two position sets differ in length or some point
  // moved further than `distance` from `then` (minimum image in z).
  bool anyMovedFurtherThan(const std::vector<Vec3>& now, const std::vector<Vec3>& then, double distance) const {
    if (now.size() != then.size()) return true;
    const double limit2 = distance * distance;
    const long long n = static_cast<long long>(now.size());
    bool moved = false;
    // Every step, over every particle: in parallel (a serial pass was a few % of a DEM step).
#pragma omp parallel for schedule(static) reduction(|| : moved)
    for (long long i = 0; i < n; ++i)
      if (movedFurtherThan(now[i], then[i], limit2)) moved = true;
    return moved;
  }
  // One point's part of that test (squared_distance: the distance squared), for a pass that moves the
  // points and tests them at once (the DEM's drift).
  bool movedFurtherThan(const Vec3& now, const Vec3& then, double squared_distance) const {
    return separation(now, then).squaredNorm() > squared_distance;
  }
  // Maps a position back into [0, width) in z.
  void wrap(Vec3& x) const {
    // Only a point that left the period pays the division and floor() (every particle, every step).
    if (periodic_z && !(x.z() >= 0.0 && x.z() < width)) x.z() -= width * std::floor(x.z() / width);
  }
};

}  // namespace landslide
