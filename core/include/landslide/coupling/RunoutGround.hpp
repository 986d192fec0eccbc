#pragma once
// The surface the failed mass runs out on (paper: "the surface on which the DEM particles can slide
// upon" is the failed slip plane): the stable ground behind the upper exit, the slip surface, and the
// ground and floor beyond the lower exit, extended flat to `floor_end` so the run-out has room.
#include <vector>

#include "landslide/coupling/ParticleCloud.hpp"
#include "landslide/coupling/SlipSurface.hpp"

namespace landslide::coupling {

struct RunoutGround {
  std::vector<Point2> profile;  // x increasing
  double upper_exit_x = 0.0, lower_exit_x = 0.0;  // where the slip surface leaves the ground
  double floor_end_x = 0.0;
  double heightAt(double x) const;
};

RunoutGround runoutGround(const SlipSurface& slip, const HeightField& ground, double base, double floor_end);

}  // namespace landslide::coupling
